#pragma once
// reflect() per fragment: the vertex shader passes the eye-space position p and normal n as
// varyings, the fragment shader samples the cube with reflect(normalize(p), normalize(n))
// (GLSL ES 3.20 8.5, GLSL 4.60 8.5). The reference interpolates both varyings at each pixel
// centre, perspective-correctly (es_spec_3.2 13.7.1 equation 13.7, glspec46.core 14.6.1), then
// normalizes and reflects, and bounds the result by the highp rules (GLSL ES 3.20 4.7.1, GLSL
// 4.60 4.7.1) so that a pixel whose direction lies that close to a face boundary or a texel edge
// accepts either side.
#include <array>
#include <span>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "reference/cubemap/pixel_expectations.hpp"
#include "reference/cubemap/texgen_sphere.hpp"

namespace glassay::reference::cubemap {

// One vertex as the fragment stage sees it: its window position and clip w, and the two
// varyings the vertex shader wrote.
struct ReflectVertex {
    glm::dvec2 window{0};
    double w = 1;
    glm::dvec3 position{0}, normal{0};  // eye space: modelview * p, normalMatrix * n
    // What the vertex shader's float arithmetic may have moved each varying by, per component.
    glm::dvec3 positionError{0}, normalError{0};
};
using ReflectTriangle = std::array<ReflectVertex, 3>;

// The sphere drawn with the (float) matrices the GL gets: modelview, projection (orthographic
// or perspective) and the normal matrix, into a width x height viewport, normals `normalScale`
// long. Only the triangles facing the eye, wound counter-clockwise in window space: on the
// convex sphere they never overlap. `drawn` holds their mesh indices in that order.
struct ReflectScene {
    std::vector<ReflectTriangle> triangles;
    std::vector<std::array<int, 3>> drawn;
    // How far (pixels) the GL's float projection, division by w and viewport transform may
    // place a vertex from the exact window position: added to the snapping quantum.
    double windowError = 0;
};
ReflectScene fragmentReflectScene(const SphereMesh& mesh, const glm::dmat4& modelview,
                                  const glm::dmat4& projection, const glm::dmat3& normalMatrix,
                                  double normalScale, int width, int height);

// The relative error of highp's correctly rounded operations (half an ULP of 2^-23, GLSL ES
// 3.20 4.7.1), and the bound it gives normalize() through the operations 8.5 defines it with:
// |normalize(x) - x/|x|| <= normalizeError().
inline constexpr double kHighpUnit = 1.0 / (1 << 24);
double normalizeError();

// How far the shader's direction may lie from reflect(p/|p|, n/|n|) (Euclidean) where p, n are
// known to within dp, dn (Euclidean), the shader computing in highp: a direction moves by at
// most 2d / (2|x| - d), a Householder reflection by |du| for a change du of its operand and by
// at most 2 |dn^| for a change dn^ of its unit normal.
double reflectBound(const glm::dvec3& p, double dp, const glm::dvec3& n, double dn);

struct FragmentReflectPixels {
    PixelExpectations pixels;
    std::size_t ambiguous = 0;             // covered pixels allowed more than one face or texel
    double medianBound = 0, maxBound = 0;  // of the direction's bound over the covered pixels
};
// Every pixel's expectation; `precision` is the GL's (subpixel snapping, 1 part in 10^5 for
// interpolation and the face division).
FragmentReflectPixels expectFragmentReflect(int width, int height, const ReflectScene& scene,
                                            int baseSize, SamplePrecision precision);

}  // namespace glassay::reference::cubemap
