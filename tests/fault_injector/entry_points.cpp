#include "entry_points.hpp"

#include <cstring>

namespace glassay::fault_injector {

namespace {
constexpr const char* kNames[] = {
#define GLASSAY_ENTRY_POINT(name, result, parameters, arguments) #name,
#include "entry_points.inc"
#undef GLASSAY_ENTRY_POINT
};
static_assert(sizeof(kNames) / sizeof(kNames[0]) == kEntryPointCount);
}  // namespace

const char* entry_point_name(EntryPoint entry_point) {
    return kNames[static_cast<std::size_t>(entry_point)];
}

bool find_entry_point(const char* name, EntryPoint* entry_point) {
    // dlsym passes every symbol name through here: reject non-GL names on two bytes.
    if (name == nullptr || name[0] != 'g' || name[1] != 'l') return false;
    for (std::size_t i = 0; i < kEntryPointCount; ++i) {
        if (std::strcmp(kNames[i], name) == 0) {
            *entry_point = static_cast<EntryPoint>(i);
            return true;
        }
    }
    return false;
}

}  // namespace glassay::fault_injector
