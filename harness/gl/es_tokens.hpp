#pragma once
// OpenGL ES 1.1 tokens that desktop headers lack (OES_texture_cube_map and the ES-only names).
// Most OES tokens share their desktop twin's value (REFLECTION_MAP_OES is REFLECTION_MAP) and
// are written with the desktop name; these have no twin.
#include "harness/gl/api.hpp"

#ifndef GL_TEXTURE_GEN_STR_OES
#define GL_TEXTURE_GEN_STR_OES 0x8D60  // OES_texture_cube_map: S, R and T together
#endif
