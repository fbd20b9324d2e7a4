#include "reference/stencil/scenes.hpp"

namespace glassay::reference::stencil {

std::vector<SceneSpec> groundSphereBoxScenes(bool infiniteFar) {
    SceneSpec s;
    s.view.infiniteFar = infiniteFar;
    s.ground = groundMesh(40, 10);
    s.occluders = {sphereMesh({-0.8, 1.3, 0}, 0.9, 18, 10),
                   boxMesh({1.5, 0.55, 0.6}, {0.55, 0.55, 0.55})};
    std::vector<SceneSpec> out;
    for (glm::dvec3 light : {glm::dvec3(-3, 8, 2), glm::dvec3(-7, 3.2, -0.4)}) {
        s.light = light;
        out.push_back(s);
    }
    return out;
}

std::vector<SceneSpec> eyeInsideScenes(bool infiniteFar) {
    SceneSpec s;
    s.view.infiniteFar = infiniteFar;
    s.ground = groundMesh(40, 10);
    // The light, the box and the eye on one line: the box's volume holds the eye and falls
    // forward onto the sphere and the ground in view.
    s.light = {0, 9, 14};
    s.occluders = {sphereMesh({-0.8, 1.3, 0}, 0.9, 18, 10),
                   boxMesh({0, 7.5, 11.5}, {0.3, 0.3, 0.3})};
    return {s};
}

}  // namespace glassay::reference::stencil
