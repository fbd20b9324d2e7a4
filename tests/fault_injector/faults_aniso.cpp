// Faults that imitate aniso driver bugs: each must fail at least one aniso case and no case of
// another feature.
#include "fault_effects.hpp"
#include "fault_registry.hpp"

namespace glassay::fault_injector {

std::span<const Fault> aniso_faults() {
    return {};
}

}  // namespace glassay::fault_injector
