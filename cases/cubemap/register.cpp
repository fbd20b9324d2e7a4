#include "cases/all_cases.hpp"

namespace glassay::cases::cubemap {

// The cubemap groups in report order; add<Group> is in cases/cubemap/<group>.cpp.
#define CUBEMAP_GROUPS(X)                                                                  \
    X(Limits)                                                                              \
    X(Explicit)                                                                            \
    X(Texgen)                                                                              \
    X(Spheremap)                                                                           \
    X(Completeness)                                                                        \
    X(EdgeFilter) X(Compare) X(Rules) X(Sampler) X(Reflect) X(ReflectFragment) X(Seamless) \
        X(Storage)
GLASSAY_FEATURE_GROUPS(CUBEMAP_GROUPS)

}  // namespace glassay::cases::cubemap
