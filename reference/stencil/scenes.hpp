#pragma once
// The scenes the shadow-volume cases draw: ground, a sphere and a box, each under two lights
// (the second low, so that the sphere's volume crosses the box and counts reach 2); and the eye
// inside the volume of a small box behind it.
#include <vector>

#include "reference/stencil/shadow_scene.hpp"

namespace glassay::reference::stencil {

std::vector<SceneSpec> groundSphereBoxScenes(bool infiniteFar = false);
std::vector<SceneSpec> eyeInsideScenes(bool infiniteFar = false);

}  // namespace glassay::reference::stencil
