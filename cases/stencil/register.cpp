#include "cases/all_cases.hpp"

namespace glassay::cases::stencil {

// The stencil groups in report order; add<Group> is in cases/stencil/<group>.cpp,
// and addLimitQueries in limits.cpp too: the stencil commands' errors and queries come last.
#define STENCIL_GROUPS(X) \
    X(Limits) X(Readback) X(Volume) X(Layers) X(Shade) X(Semantics) X(LimitQueries)
GLASSAY_FEATURE_GROUPS(STENCIL_GROUPS)

}  // namespace glassay::cases::stencil
