#pragma once
// What the dot3 cases need from the GL, written once so that every case of the family asks for
// the same versions and extensions and a change to one list reaches them all. Returned by value:
// no globals, and CaseInfo keeps its own copy anyway.
#include "harness/requirements.hpp"

namespace glassay::cases::dot3 {

// Two texture units: core from GL 1.3, ARB_multitexture before.
inline Requirements multitextureRequirements() {
    return anyOf(glVersion(1, 3), extension("GL_ARB_multitexture"));
}

// The COMBINE mode and the ARB DOT3 tokens on the current unit: core from GL 1.3.
inline Requirements arbDot3Requirements() {
    return anyOf(glVersion(1, 3), allOf(extension("GL_ARB_texture_env_combine"),
                                        extension("GL_ARB_texture_env_dot3")));
}

// The EXT DOT3 tokens, which no core version has.
inline Requirements extDot3Requirements() {
    return allOf(extension("GL_EXT_texture_env_combine"), extension("GL_EXT_texture_env_dot3"));
}

// The EXT DOT3 tokens on two texture units.
inline Requirements extDot3MultitextureRequirements() {
    return allOf(multitextureRequirements(), extDot3Requirements());
}

// COMBINE with the DOT3 functions on two texture units: core from GL 1.3, before that
// ARB_multitexture with ARB_texture_env_combine and ARB_texture_env_dot3.
inline Requirements combineDot3Requirements() {
    return anyOf(glVersion(1, 3),
                 allOf(extension("GL_ARB_multitexture"), extension("GL_ARB_texture_env_combine"),
                       extension("GL_ARB_texture_env_dot3")));
}

// The same with a stage reading another unit's texture (TEXTUREn sources): core from GL 1.4,
// ARB_texture_env_crossbar before that.
inline Requirements crossbarRequirements() {
    return anyOf(glVersion(1, 4),
                 allOf(combineDot3Requirements(), extension("GL_ARB_texture_env_crossbar")));
}

// The crossbar with a cube map on one unit (core from GL 1.3, ARB_texture_cube_map before).
inline Requirements cubeMapCrossbarRequirements() {
    const Requirements cubeMapCombineDot3 =
        anyOf(glVersion(1, 3),
              allOf(extension("GL_ARB_multitexture"), extension("GL_ARB_texture_cube_map"),
                    extension("GL_ARB_texture_env_combine"), extension("GL_ARB_texture_env_dot3")));
    return anyOf(glVersion(1, 4),
                 allOf(cubeMapCombineDot3, extension("GL_ARB_texture_env_crossbar")));
}

// ---- OpenGL ES 1.1 ----------------------------------------------------------------------------
// COMBINE with DOT3_RGB / DOT3_RGBA on two texture units: core in ES 1.1 (es_full_spec_1.1
// 3.7.12, table 3.17; at least two units, table 6.21). Empty: nothing beyond the context.
inline Requirements esCombineRequirements() {
    return {};
}

// TEXTUREn sources: not core in ES 1.1 (appendix D.2: every GL 1.5 environment but the crossbar),
// only with OES_texture_env_crossbar (extension pack, chapter 2).
inline Requirements esCrossbarRequirements() {
    return extension("GL_OES_texture_env_crossbar");
}

// The crossbar with a cube map on one unit: OES_texture_cube_map as well.
inline Requirements esCubeMapCrossbarRequirements() {
    return allOf(extension("GL_OES_texture_cube_map"), esCrossbarRequirements());
}

// Perspective-correct interpolation of every attribute but depth: required from GL 2.1
// (appendix J.5); before it the GL may interpolate linearly in window coordinates.
inline Requirements perspectiveCorrectRequirements() {
    return glVersion(2, 1);
}

}  // namespace glassay::cases::dot3
