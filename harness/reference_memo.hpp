#pragma once
// Reference results kept across the cases one worker runs, looked up by their inputs. Cases of a
// group often compute the same expectation (one shadow-volume scene under several stencil
// techniques, one bump-mapped quad under three scales); the first computes it, the rest reuse it.
//
// Exact by construction: the key holds the bytes of every input the computation reads (the case
// adds them), so a hit returns what computing again would return. A key too narrow would be a
// bug; GLASSAY_REFERENCE_MEMO=off turns the memo off, and a test compares both ways.
#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace glassay {

// The inputs of one computation, as bytes: a name for the computation first, then its inputs.
class MemoKey {
  public:
    explicit MemoKey(std::string_view computation) { add(computation); }

    template <typename T>
    requires std::is_trivially_copyable_v<T> MemoKey& add(const T& value) {
        return addBytes(&value, sizeof value);
    }
    template <typename T>
    requires std::is_trivially_copyable_v<T> MemoKey& add(std::span<const T> values) {
        add(values.size());
        return addBytes(values.data(), values.size_bytes());
    }
    template <typename T>
    requires std::is_trivially_copyable_v<T> MemoKey& add(const std::vector<T>& values) {
        return add(std::span<const T>(values));
    }
    MemoKey& add(std::string_view s) {
        add(s.size());
        return addBytes(s.data(), s.size());
    }
    MemoKey& add(const std::string& s) { return add(std::string_view(s)); }
    MemoKey& add(const char* s) { return add(std::string_view(s)); }

    const std::string& bytes() const { return bytes_; }

  private:
    MemoKey& addBytes(const void* data, std::size_t n) {
        bytes_.append(static_cast<const char*>(data), n);
        return *this;
    }
    std::string bytes_;
};

class ReferenceMemo {
  public:
    // Least recently used entries go first once there are more than `maxEntries` or their
    // sizes (as the callers estimate them) pass `maxBytes`.
    explicit ReferenceMemo(bool enabled = true, std::size_t maxEntries = 16,
                           std::size_t maxBytes = std::size_t{512} << 20)
        : enabled_(enabled), maxEntries_(maxEntries), maxBytes_(maxBytes) {}

    // The result of `compute()` for `key`: computed now, or kept from an earlier case of this
    // worker. `bytesOf` estimates a result's memory, for the budget.
    template <typename Compute, typename Bytes>
    auto get(const MemoKey& key, Compute&& compute, Bytes&& bytesOf)
        -> std::shared_ptr<const std::invoke_result_t<Compute&>> {
        using T = std::invoke_result_t<Compute&>;
        if (enabled_) {
            if (auto hit = find(key.bytes())) {
                ++hits_;
                return std::static_pointer_cast<const T>(hit);
            }
        }
        ++misses_;
        auto value = std::make_shared<const T>(compute());
        if (enabled_) insert(key.bytes(), value, bytesOf(*value));
        return value;
    }
    template <typename Compute>
    auto get(const MemoKey& key, Compute&& compute) {
        return get(key, std::forward<Compute>(compute), [](const auto& v) { return sizeof v; });
    }

    bool enabled() const { return enabled_; }
    int hits() const { return hits_; }
    int misses() const { return misses_; }

  private:
    struct Entry {
        std::string key;
        std::shared_ptr<const void> value;
        std::size_t bytes = 0;
    };
    std::shared_ptr<const void> find(const std::string& key);
    void insert(std::string key, std::shared_ptr<const void> value, std::size_t bytes);

    bool enabled_;
    std::size_t maxEntries_, maxBytes_;
    std::size_t bytes_ = 0;
    std::list<Entry> entries_;  // most recently used first
    int hits_ = 0, misses_ = 0;
};

// Whether the environment leaves the memo on (GLASSAY_REFERENCE_MEMO unset, or anything but
// "off" / "0").
bool referenceMemoEnabledByEnvironment();

}  // namespace glassay
