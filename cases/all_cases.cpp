#include "cases/all_cases.hpp"

namespace glassay::cases {

void addAll(Registry& r) {
#define GLASSAY_ADD_FEATURE(name) name::addAll(r);
    GLASSAY_FEATURES(GLASSAY_ADD_FEATURE)
#undef GLASSAY_ADD_FEATURE
}

}  // namespace glassay::cases
