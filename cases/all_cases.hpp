#pragma once
// Every case of every feature. Each feature of core/features.hpp defines
// cases::<feature>::addAll in cases/<feature>/register.cpp: its groups, in report order.
#include "core/features.hpp"
#include "harness/registry.hpp"

namespace glassay::cases {

// Every case of every feature, in report order.
void addAll(Registry& r);

#define GLASSAY_DECLARE_FEATURE(name) \
    namespace name {                  \
    void addAll(Registry& r);         \
    }
GLASSAY_FEATURES(GLASSAY_DECLARE_FEATURE)
#undef GLASSAY_DECLARE_FEATURE

// A feature's register.cpp lists its groups once, in report order, and this makes the rest:
//   #define CUBEMAP_GROUPS(X) X(Limits) X(Explicit) X(Texgen)
//   GLASSAY_FEATURE_GROUPS(CUBEMAP_GROUPS)
// declares addLimits, addExplicit, addTexgen (each defined in cases/cubemap/<group>.cpp, which
// registers <feature>.<group>.*) and defines the feature's addAll calling them in that order.
#define GLASSAY_DECLARE_GROUP(Group) void add##Group(Registry& r);
#define GLASSAY_CALL_GROUP(Group) add##Group(r);
#define GLASSAY_FEATURE_GROUPS(LIST) \
    LIST(GLASSAY_DECLARE_GROUP)      \
    void addAll(Registry& r) {       \
        LIST(GLASSAY_CALL_GROUP)     \
    }

}  // namespace glassay::cases
