#include "cases/all_cases.hpp"

namespace glassay::cases {

void addDot3(Registry& r) {
    addDot3Limits(r);
}

}  // namespace glassay::cases
