#include "cases/all_cases.hpp"

namespace glassay::cases::dot3 {

// The dot3 groups in report order; add<Group> is in cases/dot3/<group>.cpp.
#define DOT3_GROUPS(X) \
    X(Limits)          \
    X(Arb)             \
    X(Ext) X(Core) X(Fixed) X(Pipeline) X(Interpolation) X(Lattice) X(State) X(Errors) X(Shader)
GLASSAY_FEATURE_GROUPS(DOT3_GROUPS)

}  // namespace glassay::cases::dot3
