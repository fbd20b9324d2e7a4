#pragma once
// The features, in report order: the one list of them. CMakeLists.txt reads the
// GLASSAY_FEATURES line too: each feature is the folder cases/<feature>/ and, where it has them,
// reference/<feature>/, analysis/<feature>/ and tests/{unit,integration}/<feature>/. Adding a
// feature is its folders plus one name here (docs/writing-cases.md).
#include <string_view>

// X(name) for each feature; keep it on one line, CMake reads it with a regular expression.
#define GLASSAY_FEATURES(X) X(cubemap) X(aniso) X(dot3) X(stencil)

namespace glassay::core {

#define GLASSAY_FEATURE_NAME(name) #name,
inline constexpr std::string_view kFeatures[] = {GLASSAY_FEATURES(GLASSAY_FEATURE_NAME)};
#undef GLASSAY_FEATURE_NAME

}  // namespace glassay::core
