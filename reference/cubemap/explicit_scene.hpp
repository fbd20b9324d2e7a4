#pragma once
// The drawing of the explicit-coordinate cases: tiles with (s t r) given per vertex, laid out on
// whole pixels so that vertex snapping moves nothing.
//  - six face tiles: the major axis fixed at +-1 and the two minor axes running over
//    [-kFaceTileReach, kFaceTileReach], so each tile shows its face, all four quadrants, and the
//    edges where the neighbouring faces take over;
//  - a strip of tie tiles, each one constant direction where two or three magnitudes are equal,
//    where the spec lets the implementation choose (glspec21 3.8.6).
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "reference/cubemap/pixel_expectations.hpp"

namespace glassay::reference::cubemap {

inline constexpr double kFaceTileReach = 1.25;

struct ExplicitScene {
    std::vector<CubeTriangle> triangles;
    // Group g >= kTieGroupBase is the tie tile of direction tieDirections[g - kTieGroupBase].
    std::vector<glm::dvec3> tieDirections;
};
inline constexpr int kTieGroupBase = 100;

// The directions of the tie tiles: each pair of axes tied with both signs, and cube corners.
const std::vector<glm::dvec3>& tieDirections();

// The tiles inside the pixel rectangle [x0, x0 + w) x [y0, y0 + h), at mip level `level`.
void addExplicitPanel(ExplicitScene& scene, int x0, int y0, int w, int h, int level);

// Six face tiles well inside their faces, no tie strip: the major coordinate fixed at +-1, the
// minor ones over [-kCentralReach, kCentralReach], so every pixel samples the tile's face with
// |ma| = 1. On such a tile a gradient along the face's sc and tc axes (faceAxes) has a known
// footprint on the face: d(s)/d(x) = |dP/dx| / 2 exactly (3.8.6: s = (sc/|ma| + 1)/2), which
// is what the textureGrad cases choose their level of detail with.
inline constexpr double kCentralReach = 0.75;
void addCentralPanel(ExplicitScene& scene, int x0, int y0, int w, int h, int level);

// The unit vectors along which the face's sc and tc grow (table 3.19).
struct FaceAxes {
    glm::dvec3 sc{0}, tc{0};
};
FaceAxes faceAxes(int face);

// "(+1,+1,+0.5)"
std::string formatDirection(const glm::dvec3& d);

}  // namespace glassay::reference::cubemap
