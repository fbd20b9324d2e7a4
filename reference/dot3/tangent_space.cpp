#include "reference/dot3/tangent_space.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "reference/dot3/normal_map.hpp"

namespace glassay::reference::dot3 {

glm::dquat tangentSpaceRotation(glm::dvec3 tangent, glm::dvec3 bitangent, glm::dvec3 normal) {
    // The matrix with T, B, N as columns takes tangent space to object space; its transpose (the
    // inverse of a rotation) goes the other way.
    const glm::dmat3 tangentToObject(tangent, bitangent, normal);
    return glm::normalize(glm::quat_cast(glm::transpose(tangentToObject)));
}

glm::dvec3 tangentSpaceLight(const glm::dquat& toTangent, glm::dvec3 light, glm::dvec3 vertex) {
    return toTangent * glm::normalize(light - vertex);
}

std::array<int, 4> encodeLightColor(glm::dvec3 v) {
    return {encodeSigned(v.x), encodeSigned(v.y), encodeSigned(v.z), 255};
}

}  // namespace glassay::reference::dot3
