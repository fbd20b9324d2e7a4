#pragma once
// Decodes a drawing of coordinate-encoding cube texels and checks every pixel against the faces,
// texels and level the reference allows there.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/image.hpp"
#include "reference/cubemap/pixel_expectations.hpp"

namespace glassay::analysis::cubemap {

struct CubeSampleCheck {
    std::size_t checked = 0;         // pixels the drawing covers
    std::size_t errors = 0;          // pixels outside their allowed set, all kinds together
    std::size_t ties = 0;            // pixels where more than one face is allowed
    std::size_t distinctTexels = 0;  // different texels (face, level, i, j) the drawing shows
    // One line per kind of error, the most frequent first: what a driver developer reads.
    std::vector<std::string> problems;
    // Per scene group, how many pixels decoded to each face (-1: no texel).
    std::map<int, std::map<int, std::size_t>> groupFaces;
    core::Image8 decodedFaces, expectedFaces, errorMap;  // RGB
};

// `levelRule` names what fixes the level in messages ("BASE_LEVEL = MAX_LEVEL").
CubeSampleCheck checkCubeSamples(const core::Image8& actual,
                                 const reference::cubemap::PixelExpectations& expected,
                                 const std::string& levelRule);

// The observed tie rule. For every tie direction (group -> direction) whose pixels all chose one
// face: "x before y before z" when one priority of axes explains every choice, otherwise
// "no fixed axis priority". Directions sampled from several faces are listed in problems
// (glspec21 3.8.6: the rule must be deterministic and depend only on the direction).
struct TieRule {
    std::string summary;
    // Per kind of tie, the axes chosen: "|x|=|y| -> x; |x|=|z| -> x; |y|=|z| -> y; ...".
    std::string perKind;
    std::map<std::string, std::string> perDirection;  // "(+1,+1,+0.5)" -> "+X"
    std::vector<std::string> problems;
};
TieRule observeTieRule(const CubeSampleCheck& check, const std::map<int, glm::dvec3>& tieGroups);

}  // namespace glassay::analysis::cubemap
