#include <gtest/gtest.h>

#include "analysis/stencil/stencil_compare.hpp"

namespace glassay::analysis::stencil {
namespace {

TEST(StencilCompare, SkipsExcludedPixelsAndReportsTheFirstMismatch) {
    Image8 actual(3, 2, 1), expected(3, 2, 1), excluded(3, 2, 1);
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

TEST(StencilCompare, FalseColorKeepsZeroBlackAndFullWhite) {
    Image8 s(3, 1, 1);
    s.at(1, 0) = 255;
    s.at(2, 0) = 1;
    const Image8 c = falseColor(s);
    EXPECT_EQ(c.at(0, 0, 0), 0);
    EXPECT_EQ(c.at(1, 0, 1), 255);
    EXPECT_NE(c.at(2, 0, 0) + c.at(2, 0, 1) + c.at(2, 0, 2), 0);
}

}  // namespace
}  // namespace glassay::analysis::stencil
