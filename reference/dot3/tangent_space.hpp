#pragma once
// The light vector of DOT3 bump mapping: per vertex, from the vertex to a positional light,
// rotated into the polygon's tangent space with a quaternion (GLM's quat) and
// encoded into the primary color bytes.
#include <array>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace glassay::reference::dot3 {

// The rotation taking the polygon's tangent, bitangent and normal (orthonormal, right-handed) to
// +X, +Y and +Z.
glm::dquat tangentSpaceRotation(glm::dvec3 tangent, glm::dvec3 bitangent, glm::dvec3 normal);

// normalize(light - vertex), rotated by `toTangent`.
glm::dvec3 tangentSpaceLight(const glm::dquat& toTangent, glm::dvec3 light, glm::dvec3 vertex);

// The primary color that carries `v` (components [-1, 1] -> bytes), alpha 255.
std::array<int, 4> encodeLightColor(glm::dvec3 v);

}  // namespace glassay::reference::dot3
