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

}  // namespace glassay::cases
