#pragma once
// Cube maps against sphere maps as environment maps, in numbers. Both store an environment as
// a function of direction; what each texel holds is the environment at the direction of its
// center, and a NEAREST lookup of direction d returns the texel whose center direction differs
// from d by the lookup's angular error. Directions are eye space: the sphere map is made for a
// viewer on +z, so "front" (angle 0) is toward the viewer and the back (180 degrees) is the
// sphere map's singular point, spread over its whole rim (glspec21 2.11.4, SPHERE_MAP).
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

namespace glassay::reference::cubemap {

// The unit direction of sphere-map texel (i, j) of an n x n map: (x, y) = 2 (s, t) - 1 is the
// normal (x, y, sqrt(1 - x^2 - y^2)) of the mirror ball, which reflects the view (0, 0, -1) into
// (2 nz nx, 2 nz ny, 2 nz^2 - 1). None for texels outside the disk (the unused corners).
std::optional<glm::dvec3> sphereMapTexelDirection(int i, int j, int n);
// The SPHERE_MAP texel (i, j) that unit direction r selects with NEAREST and CLAMP_TO_EDGE.
void sphereMapTexel(const glm::dvec3& r, int n, int& i, int& j);

// The unit direction of texel (i, j) of `face` in a cube of n x n faces (table 3.19 inverted).
glm::dvec3 cubeTexelDirection(int face, int i, int j, int n);

enum class EnvTechnique { CubeMap, SphereMap };

// Angle in degrees between r and the center direction of the texel the technique's NEAREST
// lookup returns; a sphere-map texel outside the disk counts as the back direction (0, 0, -1),
// where its rim converges.
double lookupErrorDegrees(EnvTechnique t, const glm::dvec3& r, int n);

// The lookup error over directions at `angle` degrees from the front, every `azimuthStep`
// degrees around: the largest and the mean.
struct ErrorAtAngle {
    double angle, max, mean;
};
std::vector<ErrorAtAngle> lookupErrorByAngle(EnvTechnique t, int n, double angleStep,
                                             double azimuthStep);

// Angle in degrees between two directions.
double angleDegrees(const glm::dvec3& a, const glm::dvec3& b);
// The same for directions already normalized (glm::normalize), equal to angleDegrees of the
// originals: for a loop that normalizes each direction once.
double unitAngleDegrees(const glm::dvec3& ua, const glm::dvec3& ub);

// How the n x n texel centers of a sphere map divide: reflecting the front hemisphere
// (rz >= 0), the back one, or outside the disk. Fractions of n^2.
struct SphereMapTexelSplit {
    double front, back, unused;
};
SphereMapTexelSplit sphereMapTexelSplit(int n);

// The analytic environment both techniques store: bands of latitude and longitude (30 degrees
// each) about the viewer's axis, in two tints per hemisphere, so that every error in direction
// shows as a displaced band. RGB in [0, 255].
glm::dvec3 environment(const glm::dvec3& d);

// The exact REFLECTION_MAP direction at eye-space point p of a sphere centered at `center`:
// u = p / |p|, n the sphere's normal, r = u - 2 n (n . u) (glspec21 2.11.4), unnormalized as the
// GL has it; none where the pixel's ray (orthographic, along -z) misses the sphere.
std::optional<glm::dvec3> exactReflection(double xe, double ye, const glm::dvec3& center,
                                          double radius);

}  // namespace glassay::reference::cubemap
