#include "cases/dot3/requirements.hpp"

namespace glassay::cases::dot3 {

// Returned by value rather than held in namespace-scope objects: no globals, and CaseInfo keeps
// its own copy anyway.
std::vector<Requirement> combineDot3Requirements() {
    return {
        {{1, 3}, {}},
        {{1, 0}, {"GL_ARB_multitexture", "GL_ARB_texture_env_combine", "GL_ARB_texture_env_dot3"}}};
}

std::vector<Requirement> crossbarRequirements() {
    return {{{1, 4}, {}},
            {{1, 3}, {"GL_ARB_texture_env_crossbar"}},
            {{1, 0},
             {"GL_ARB_multitexture", "GL_ARB_texture_env_combine", "GL_ARB_texture_env_dot3",
              "GL_ARB_texture_env_crossbar"}}};
}

std::vector<Requirement> cubeMapCrossbarRequirements() {
    return {{{1, 4}, {}},
            {{1, 3}, {"GL_ARB_texture_env_crossbar"}},
            {{1, 0},
             {"GL_ARB_multitexture", "GL_ARB_texture_cube_map", "GL_ARB_texture_env_combine",
              "GL_ARB_texture_env_dot3", "GL_ARB_texture_env_crossbar"}}};
}

}  // namespace glassay::cases::dot3
