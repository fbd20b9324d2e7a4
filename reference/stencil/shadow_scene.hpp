#pragma once
// The shadow-volume scene: a ground plane, occluders and a point light, and the volumes the
// occluders cast, as triangles in clip coordinates. The case hands exactly these floats to the
// GL (with identity matrices), so the GL and the reference see bit-identical geometry; what is
// left to the GL is clipping, the perspective divide, the viewport and rasterization.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "reference/stencil/meshes.hpp"

namespace glassay::reference::stencil {

struct View {
    glm::dvec3 eye{0, 6, 9}, target{0, 0.5, 0};
    double fovyDegrees = 45, zNear = 1, zFar = 60;
    // Far plane at infinity (Everitt and Kilgard): z/w tends to 1 - kInfiniteFarEpsilon for points
    // at infinity, so they are never clipped by the far plane.
    bool infiniteFar = false;
};

// 2^-20: window depth of a point at infinity is 1 - 2^-21, 8 units of a 24-bit buffer below 1.
inline constexpr double kInfiniteFarEpsilon = 1.0 / (1 << 20);

glm::dmat4 projectionMatrix(const View& v, double aspect);
glm::dmat4 viewMatrix(const View& v);

struct SceneSpec {
    View view;
    glm::dvec3 light{-3, 8, 2};
    Mesh ground;
    std::vector<Mesh> occluders;
};

enum class Extrusion {
    Finite,   // away from the light to kExtrusionScale times the vertex's distance from it
    Infinite  // to the point at infinity (w = 0) in the direction away from the light
};
inline constexpr double kExtrusionScale = 200;

struct VolumeOptions {
    bool caps = false;  // near cap (light-facing triangles) and far cap (the rest, extruded)
    Extrusion extrusion = Extrusion::Finite;
};

// Triangles as the GL receives them: three clip-space vertices each, counter-clockwise for the
// face a volume or surface turns outward.
struct ClipTriangles {
    std::vector<glm::vec4> vertices;
    std::vector<std::array<std::uint8_t, 4>> colors;  // per vertex (scene only), flat per triangle
    // Per triangle: the scene triangle with bit-identical vertices (a near cap on its occluder),
    // or -1. Invariance (glspec21 appendix A, rule 2 and corollary 1) gives it the same depth.
    std::vector<int> twin;
    std::size_t size() const { return twin.size(); }
};

struct ShadowScene {
    ClipTriangles scene;    // ground and occluders, drawn for color and depth
    ClipTriangles volumes;  // per occluder: sides, then near cap, then far cap
};

ShadowScene buildShadowScene(const SceneSpec& spec, const VolumeOptions& options, int width,
                             int height);

// The same triangles with those of one facing first: ordered so that a wrapping op takes the
// count below zero before it comes back, which a saturating implementation gets wrong.
ClipTriangles byFacing(const ClipTriangles& t, int width, int height, bool eyeFacingFirst);

// Whether the triangle faces the eye (counter-clockwise in window coordinates, glspec21 2.14.1
// equation 2.6; for a triangle crossing w = 0, the sign of its 2D homogeneous determinant).
bool facesEye(const ClipTriangles& t, std::size_t i, int width, int height);

// The same triangles in the opposite winding (for FrontFace(CW) cases).
ClipTriangles reversedWinding(ClipTriangles t);

}  // namespace glassay::reference::stencil
