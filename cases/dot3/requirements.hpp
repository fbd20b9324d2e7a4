#pragma once
// What the dot3 cases need from the GL, written once so that every case of the family asks for
// the same versions and extensions and a change to one list reaches them all.
#include <vector>

#include "harness/case.hpp"

namespace glassay::cases::dot3 {

// COMBINE with the DOT3 functions on two texture units: core from GL 1.3, before that
// ARB_multitexture with ARB_texture_env_combine and ARB_texture_env_dot3.
std::vector<Requirement> combineDot3Requirements();
// The same with a stage reading another unit's texture (TEXTUREn sources): core from GL 1.4,
// ARB_texture_env_crossbar before that.
std::vector<Requirement> crossbarRequirements();
// The crossbar with a cube map on one unit (core from GL 1.3, ARB_texture_cube_map before).
std::vector<Requirement> cubeMapCrossbarRequirements();

}  // namespace glassay::cases::dot3
