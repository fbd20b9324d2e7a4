#include "reference/dot3/scene.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "reference/dot3/tangent_space.hpp"

namespace glassay::reference::dot3 {

BumpScene tiltedQuad() {
    // The quad's frame: the standard basis turned 35 degrees about (1, 1, 0), so no axis of the
    // tangent frame coincides with an object axis and the quaternion has work to do.
    const glm::dquat tilt = glm::angleAxis(glm::radians(35.0), glm::normalize(glm::dvec3(1, 1, 0)));
    BumpScene s;
    s.tangent = tilt * glm::dvec3(1, 0, 0);
    s.bitangent = tilt * glm::dvec3(0, 1, 0);
    s.normal = tilt * glm::dvec3(0, 0, 1);
    s.center = glm::dvec3(0.5, -0.25, 1.0);
    s.toTangent = tangentSpaceRotation(s.tangent, s.bitangent, s.normal);
    return s;
}

glm::dvec3 circlingLight(const BumpScene& s, double angle) {
    return s.center + 1.0 * s.normal +
           1.1 * (std::cos(angle) * s.tangent + std::sin(angle) * s.bitangent);
}

std::vector<std::array<int, 4>> vertexLightColors(const BumpScene& s, glm::dvec3 light, int n) {
    std::vector<std::array<int, 4>> out;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const double u = static_cast<double>(i) / n - 0.5, v = static_cast<double>(j) / n - 0.5;
            const glm::dvec3 p = s.center + s.size * (u * s.tangent + v * s.bitangent);
            out.push_back(encodeLightColor(tangentSpaceLight(s.toTangent, light, p)));
        }
    return out;
}

}  // namespace glassay::reference::dot3
