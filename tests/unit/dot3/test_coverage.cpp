#include <gtest/gtest.h>

#include "reference/dot3/coverage.hpp"

namespace glassay::reference::dot3 {
namespace {

TEST(Coverage, OneStageCoversItsOwnPairsOnly) {
    Stage s;  // MODULATE(TEXTURE SRC_COLOR, PREVIOUS SRC_COLOR), scale 1
    const auto rows = pairwiseCoverage({{s, 1}});
    ASSERT_EQ(rows.size(), 12u);  // 6 kinds of pair on each of the RGB and alpha sides
    EXPECT_EQ(rows[0].kind, "RGB function x operand");
    EXPECT_EQ(rows[0].total, 8 * 4);
    EXPECT_EQ(rows[0].covered, 1);  // MODULATE with SRC_COLOR
    EXPECT_EQ(rows[1].kind, "RGB function x source");
    EXPECT_EQ(rows[1].covered, 2);  // MODULATE with TEXTURE and with PREVIOUS (unit > 0)
}

TEST(Coverage, PreviousOnUnitZeroIsItsOwnSource) {
    Stage s;
    const auto onZero = pairwiseCoverage({{s, 0}});
    bool found = false;
    for (const auto& m : onZero[1].missing)
        found = found || m == "MODULATE with PREVIOUS (unit > 0)";
    EXPECT_TRUE(found);
}

TEST(Coverage, Dot3RgbaIgnoresTheAlphaSide) {
    Stage s;
    s.rgb = Function::Dot3Rgba;
    const auto rows = pairwiseCoverage({{s, 1}});
    for (std::size_t i = 6; i < rows.size(); ++i) EXPECT_EQ(rows[i].covered, 0) << rows[i].kind;
}

}  // namespace
}  // namespace glassay::reference::dot3
