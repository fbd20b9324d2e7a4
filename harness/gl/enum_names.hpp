#pragma once
#include <string>

#include "harness/gl/api.hpp"

namespace glassay::gl {
// The name of an enum glassay uses ("GL_REFLECTION_MAP"), or hex when it is not in the table.
// Several names share a value (GL_REFLECTION_MAP_ARB); the core name is given.
std::string enumName(GLenum e);
}  // namespace glassay::gl
