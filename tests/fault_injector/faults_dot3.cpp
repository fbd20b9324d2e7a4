// Faults that imitate dot3 driver bugs: each must fail at least one dot3 case and no case of
// another feature.
#include "fault_effects.hpp"
#include "fault_registry.hpp"

namespace glassay::fault_injector {

std::span<const Fault> dot3_faults() {
    return {};
}

}  // namespace glassay::fault_injector
