#include "harness/reference_memo.hpp"

#include <cstdlib>

namespace glassay {

std::shared_ptr<const void> ReferenceMemo::find(const std::string& key) {
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
        if (it->key == key) {
            entries_.splice(entries_.begin(), entries_, it);
            return entries_.front().value;
        }
    return nullptr;
}

void ReferenceMemo::insert(std::string key, std::shared_ptr<const void> value, std::size_t bytes) {
    if (bytes > maxBytes_) return;
    entries_.push_front({std::move(key), std::move(value), bytes});
    bytes_ += bytes;
    while (entries_.size() > maxEntries_ || bytes_ > maxBytes_) {
        bytes_ -= entries_.back().bytes;
        entries_.pop_back();
    }
}

bool referenceMemoEnabledByEnvironment() {
    const char* v = std::getenv("GLASSAY_REFERENCE_MEMO");
    if (!v) return true;
    const std::string_view s(v);
    return s != "off" && s != "0";
}

}  // namespace glassay
