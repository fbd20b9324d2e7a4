#include "fault_registry.hpp"

#include <cstring>

namespace glassay::fault_injector {

namespace {

using FamilyFn = std::span<const Fault> (*)();

// One line per family file.
constexpr FamilyFn kFamilies[] = {
    &harness_faults,       &cubemap_faults, &cubemap_shader_faults, &aniso_faults,
    &aniso_quality_faults, &dot3_faults,    &dot3_shader_faults,    &stencil_faults,
};

}  // namespace

std::size_t known_fault_count() {
    std::size_t count = 0;
    for (FamilyFn family : kFamilies) count += family().size();
    return count;
}

const Fault& known_fault(std::size_t index) {
    for (FamilyFn family : kFamilies) {
        std::span<const Fault> faults = family();
        if (index < faults.size()) return faults[index];
        index -= faults.size();
    }
    __builtin_trap();  // a caller bug: index past known_fault_count()
}

const Fault* find_fault(const char* name, std::size_t length) {
    for (std::size_t i = 0; i < known_fault_count(); ++i) {
        const Fault& fault = known_fault(i);
        if (std::strlen(fault.name) == length && std::strncmp(fault.name, name, length) == 0) {
            return &fault;
        }
    }
    return nullptr;
}

}  // namespace glassay::fault_injector
