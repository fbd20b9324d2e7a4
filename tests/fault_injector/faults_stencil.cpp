// Faults that imitate stencil driver bugs: each must fail at least one stencil case and no case of
// another feature.
#include "fault_effects.hpp"
#include "fault_registry.hpp"

namespace glassay::fault_injector {

std::span<const Fault> stencil_faults() {
    return {};
}

}  // namespace glassay::fault_injector
