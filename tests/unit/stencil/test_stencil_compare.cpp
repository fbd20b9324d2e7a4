#include <cmath>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "analysis/stencil/blend_compare.hpp"
#include "analysis/stencil/stencil_compare.hpp"

namespace glassay::analysis::stencil {
namespace {

TEST(StencilCompare, SkipsExcludedPixelsAndReportsTheFirstMismatch) {
    core::Image8 actual(3, 2, 1), expected(3, 2, 1), excluded(3, 2, 1);
    actual.at(0, 0) = 9;  // excluded: not a mismatch
    excluded.at(0, 0) = 1;
    actual.at(2, 0) = 1;  // first mismatch in row order
    actual.at(1, 1) = 255;
    const MaskedDiff d = compareMasked(actual, expected, excluded);
    EXPECT_EQ(d.compared, 5u);
    EXPECT_EQ(d.excluded, 1u);
    EXPECT_EQ(d.mismatches, 2u);
    EXPECT_EQ(d.firstX, 2);
    EXPECT_EQ(d.firstY, 0);
    EXPECT_EQ(d.firstActual, 1);
    EXPECT_EQ(d.firstExpected, 0);
    EXPECT_EQ(d.errorMap.at(2, 0, 0), 255);
    EXPECT_EQ(d.errorMap.at(1, 0, 0), 0);
    EXPECT_NE(describe(d).find("2 of 5 compared pixels differ (first at 2,0: got 1, expected 0)"),
              std::string::npos);
}

// Shadowed pixels within the blend bound, the others exact, excluded ones counted apart.
TEST(BlendCompare, BlendsInShadowWithinTheBoundAndLeavesTheRestExact) {
    core::Image8 base(3, 1, 4, 200), shadow(3, 1, 1, 0), excluded(3, 1, 1, 0);
    shadow.at(0, 0) = 1;
    excluded.at(2, 0) = 1;
    const std::array<std::uint8_t, 4> black{0, 0, 0, 128};
    const double a = 128 / 255.0;
    core::Image8 actual = base;
    // One unit above the exact blend: inside the bound.
    for (int c = 0; c < 4; ++c)
        actual.at(0, 0, c) =
            static_cast<std::uint8_t>(std::lround(200 * (1 - a) + black[c] * a) + 1);
    actual.at(2, 0, 1) = 0;  // excluded: not a mismatch
    BlendDiff d = compareComposite(actual, base, shadow, excluded, black);
    EXPECT_EQ(d.compared, 2u);
    EXPECT_EQ(d.excluded, 1u);
    EXPECT_EQ(d.shadowed, 1u);
    EXPECT_EQ(d.mismatches, 0u);
    EXPECT_DOUBLE_EQ(d.bound, blendBound(a));
    EXPECT_EQ(d.errorMap.at(2, 0, 0), 64);
    actual.at(1, 0, 3) = 199;  // one unit off where nothing was drawn
    d = compareComposite(actual, base, shadow, excluded, black);
    EXPECT_EQ(d.mismatches, 1u);
    EXPECT_EQ(d.firstX, 1);
    EXPECT_EQ(d.firstChannel, 3);
    EXPECT_EQ(d.errorMap.at(1, 0, 0), 255);
}

// The message cites the bound of the pixel it names: an unshaded pixel is never written, so its
// bound is 0, not the blend's 2.5 units in shadow.
TEST(BlendCompare, CitesTheBoundThatAppliedAtTheFirstMismatch) {
    core::Image8 base(2, 1, 4, 200), shadow(2, 1, 1, 0), excluded(2, 1, 1, 0);
    shadow.at(1, 0) = 1;
    const std::array<std::uint8_t, 4> black{0, 0, 0, 128};
    core::Image8 actual = base;
    const double a = 128 / 255.0;
    for (int c = 0; c < 4; ++c)
        actual.at(1, 0, c) = static_cast<std::uint8_t>(std::lround(200 * (1 - a) + black[c] * a));
    actual.at(0, 0, 2) = 199;  // unshaded, one unit off
    BlendDiff d = compareComposite(actual, base, shadow, excluded, black);
    ASSERT_EQ(d.mismatches, 1u);
    EXPECT_EQ(d.firstBound, 0);
    EXPECT_FALSE(d.firstInShadow);
    const std::string lit = describe(d);
    EXPECT_NE(lit.find("got 199, expected 200.00 exactly (not in shadow"), std::string::npos)
        << lit;
    EXPECT_EQ(lit.find("within"), std::string::npos) << lit;

    actual.at(0, 0, 2) = 200;
    actual.at(1, 0, 0) = 200;  // shadowed, far off: the blend's bound applies
    d = compareComposite(actual, base, shadow, excluded, black);
    ASSERT_EQ(d.mismatches, 1u);
    const std::string shaded = describe(d);
    EXPECT_NE(shaded.find(fmt::format("got 200, expected {:.2f} within {:.2f} (in shadow)",
                                      200 * (1 - a), blendBound(a))),
              std::string::npos)
        << shaded;

    actual.at(1, 0, 0) = actual.at(1, 0, 1);
    const std::string pass = describe(compareComposite(actual, base, shadow, excluded, black));
    EXPECT_NE(pass.find(fmt::format("the 1 shadowed within {:.2f} units, the other 1 exactly",
                                    blendBound(a))),
              std::string::npos)
        << pass;
}

TEST(StencilCompare, FalseColorKeepsZeroBlackAndFullWhite) {
    core::Image8 s(3, 1, 1);
    s.at(1, 0) = 255;
    s.at(2, 0) = 1;
    const core::Image8 c = falseColor(s);
    EXPECT_EQ(c.at(0, 0, 0), 0);
    EXPECT_EQ(c.at(1, 0, 1), 255);
    EXPECT_NE(c.at(2, 0, 0) + c.at(2, 0, 1) + c.at(2, 0, 2), 0);
}

}  // namespace
}  // namespace glassay::analysis::stencil
