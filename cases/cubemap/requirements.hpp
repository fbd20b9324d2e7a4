#pragma once
// What the cubemap cases need from the GL, written once so that every case of the family asks
// for the same versions and extensions. The order of the alternatives is the order a skip
// message names them in.
#include <vector>

#include "harness/gl/client_api.hpp"
#include "harness/requirements.hpp"

namespace glassay::cases::cubemap {

// Cube maps: core from GL 1.3, ARB_texture_cube_map before.
inline Requirements cubeMaps() {
    return anyOf(glVersion(1, 3), extension("GL_ARB_texture_cube_map"));
}

// REFLECTION_MAP and NORMAL_MAP texgen: with cube maps, or from NV_texgen_reflection alone.
inline Requirements reflectionTexgen() {
    return anyOf(cubeMaps(), extension("GL_NV_texgen_reflection"));
}

// Cube faces of any size: core from GL 2.0, ARB_texture_non_power_of_two on cube maps before.
inline Requirements npotCubeMaps() {
    return anyOf(glVersion(2, 0),
                 allOf(glVersion(1, 3), extension("GL_ARB_texture_non_power_of_two")));
}

// MIRRORED_REPEAT on cube maps: core from GL 1.4, ARB_texture_mirrored_repeat before.
inline Requirements mirroredRepeatCubeMaps() {
    return anyOf(glVersion(1, 4),
                 allOf(glVersion(1, 3), extension("GL_ARB_texture_mirrored_repeat")));
}

// The TEXTURE_CUBE_MAP_SEAMLESS switch: core from GL 3.2, ARB_seamless_cube_map before.
inline Requirements seamlessSwitch() {
    return anyOf(glVersion(3, 2), extension("GL_ARB_seamless_cube_map"));
}

// Seamless filtering of a cube map (the switch and the cube maps it filters).
inline Requirements seamlessFiltering() {
    return anyOf(glVersion(3, 2), allOf(glVersion(1, 3), extension("GL_ARB_seamless_cube_map")));
}

// SPHERE_MAP texgen into a 2D texture: GL 1.0.
inline Requirements sphereMaps() {
    return {};
}

// On OpenGL ES 1.1 cube maps, REFLECTION_MAP_OES and NORMAL_MAP_OES texgen all come from
// OES_texture_cube_map (es_full_spec_1.1 has neither; the extension pack, section 4).
inline Requirements esCubeMaps() {
    return extension("GL_OES_texture_cube_map");
}

// ES 1.1 texture images are powers of two (es_full_spec_1.1 3.7.1, equations 3.12 and 3.13):
// other sizes need OES_texture_npot.
inline Requirements esNpotCubeMaps() {
    return allOf(esCubeMaps(), extension("GL_OES_texture_npot"));
}

// MIRRORED_REPEAT on ES 1.1: OES_texture_mirrored_repeat (extension pack, section 3).
inline Requirements esMirroredRepeatCubeMaps() {
    return allOf(esCubeMaps(), extension("GL_OES_texture_mirrored_repeat"));
}

}  // namespace glassay::cases::cubemap
