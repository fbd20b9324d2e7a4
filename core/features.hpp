#pragma once
// The features, in report order: the one list of them. CMakeLists.txt reads the
// GLASSAY_FEATURES line too (one folder per feature under reference/, analysis/, cases/ and
// tests/), so adding a feature is its folders plus one name here.
#include <string_view>

// X(name) for each feature; keep it on one line, CMake reads it with a regular expression.
#define GLASSAY_FEATURES(X) X(cubemap) X(aniso) X(dot3) X(stencil)

namespace glassay::core {

#define GLASSAY_FEATURE_NAME(name) #name,
inline constexpr std::string_view kFeatures[] = {GLASSAY_FEATURES(GLASSAY_FEATURE_NAME)};
#undef GLASSAY_FEATURE_NAME

}  // namespace glassay::core
