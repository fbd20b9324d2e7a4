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

// What the messages cite and how they word the rules, in the API's own spec: the case passes
// them in. The defaults are those of GL 2.1 with ARB_texture_cube_map, which the fixed-function
// cases (desktop and ES 1.1) cite.
struct CubeRuleText {
    std::string faceTable = "ARB_texture_cube_map, glspec21 3.8.6 table 3.19";
    std::string texelRule =
        "s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2 of glspec21 3.8.6 table 3.19, NEAREST texel of "
        "3.8.8";
    std::string levelRule = "glspec21 3.8.8, 3.8.9";
    std::string noTexel =
        "texturing acted as disabled, as for a cube-incomplete texture; glspec21 3.8.10";
    std::string notATexel = "NEAREST returns one texel unchanged, glspec21 3.8.8 and 3.8.13";
    std::string tieRule = "glspec21 3.8.6";
};

// `levelRule` names what fixes the level in messages ("BASE_LEVEL = MAX_LEVEL").
CubeSampleCheck checkCubeSamples(const core::Image8& actual,
                                 const reference::cubemap::PixelExpectations& expected,
                                 const std::string& levelRule, const CubeRuleText& rules = {});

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
TieRule observeTieRule(const CubeSampleCheck& check, const std::map<int, glm::dvec3>& tieGroups,
                       const CubeRuleText& rules = {});

}  // namespace glassay::analysis::cubemap
