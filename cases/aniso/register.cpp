#include "cases/all_cases.hpp"

namespace glassay::cases::aniso {

// The aniso groups in report order; add<Group> is in cases/aniso/<group>.cpp.
#define ANISO_GROUPS(X) X(Limits) X(State) X(Baseline) X(Levels) X(Quality) X(Glsl) X(SamplerRules)
GLASSAY_FEATURE_GROUPS(ANISO_GROUPS)

}  // namespace glassay::cases::aniso
