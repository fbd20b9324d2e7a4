#include "active_faults.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>

#include "fault_registry.hpp"

namespace glassay::fault_injector {

namespace {

// Messages are built in a fixed buffer and written with one write(2): no allocation during
// early init, and one line stays one line when several processes share stderr.
class Line {
  public:
    void append(const char* text, std::size_t length) {
        std::size_t room = sizeof(text_) - 1 - length_;  // keep a byte for the newline
        if (length > room) length = room;
        std::memcpy(text_ + length_, text, length);
        length_ += length;
    }
    void append(const char* text) { append(text, std::strlen(text)); }
    void write_to_stderr() {
        text_[length_++] = '\n';
        ssize_t ignored = ::write(STDERR_FILENO, text_, length_);
        (void)ignored;  // nothing better to do when stderr is gone
    }

  private:
    char text_[4096];
    std::size_t length_ = 0;
};

constexpr const char kPrefix[] = "glassay fault injector: ";

[[noreturn]] void exit_unknown_fault(const char* name, std::size_t length) {
    Line line;
    line.append(kPrefix);
    line.append("unknown fault '");
    line.append(name, length);
    line.append("' (known: ");
    for (std::size_t i = 0; i < known_fault_count(); ++i) {
        if (i > 0) line.append(", ");
        line.append(known_fault(i).name);
    }
    line.append(")");
    line.write_to_stderr();
    _exit(2);  // not exit(): the process is half loaded, run none of its atexit handlers
}

bool is_space(char c) {
    return c == ' ' || c == '\t';
}

}  // namespace

HookChain ActiveFaults::chain(EntryPoint entry_point) const {
    std::size_t i = static_cast<std::size_t>(entry_point);
    return HookChain{hooks_[i], hook_counts_[i]};
}

void ActiveFaults::add(const Fault& fault) {
    for (std::size_t i = 0; i < fault_count_; ++i) {
        if (faults_[i] == &fault) return;  // named twice: inject it once
    }
    if (fault_count_ == kMaxActiveFaults) return;  // more than the registry will ever hold
    faults_[fault_count_++] = &fault;
    for (const Hook& hook : fault.hooks) {
        std::size_t i = static_cast<std::size_t>(hook.entry_point);
        hooks_[i][hook_counts_[i]++] = &hook;
    }
}

const ActiveFaults& active_faults() {
    static const ActiveFaults active = [] {
        ActiveFaults parsed;
        const char* names = std::getenv("GLASSAY_FAULT");
        if (names == nullptr) return parsed;
        // Comma-separated; blanks around a name and empty items are ignored.
        for (const char* cursor = names; *cursor != '\0';) {
            const char* end = std::strchr(cursor, ',');
            if (end == nullptr) end = cursor + std::strlen(cursor);
            const char* first = cursor;
            const char* last = end;
            while (first < last && is_space(*first)) ++first;
            while (last > first && is_space(last[-1])) --last;
            std::size_t length = static_cast<std::size_t>(last - first);
            if (length > 0) {
                const Fault* fault = find_fault(first, length);
                if (fault == nullptr) exit_unknown_fault(first, length);
                parsed.add(*fault);
            }
            cursor = *end == ',' ? end + 1 : end;
        }
        return parsed;
    }();
    return active;
}

void log_active_faults() {
    const ActiveFaults& active = active_faults();
    if (!active.any()) return;
    Line line;
    line.append(kPrefix);
    line.append("active: ");
    for (std::size_t i = 0; i < active.fault_count(); ++i) {
        if (i > 0) line.append(", ");
        line.append(active.fault(i).name);
    }
    line.write_to_stderr();
}

}  // namespace glassay::fault_injector
