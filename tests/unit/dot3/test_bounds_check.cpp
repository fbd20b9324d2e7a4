#include <gtest/gtest.h>

#include "analysis/dot3/bounds_check.hpp"

namespace glassay::analysis::dot3 {
namespace {

TEST(BoundsCheck, ReportsTheFirstPixelOutsideItsInterval) {
    core::ByteBounds b(3, 2);
    for (auto& v : b.lo.data) v = 10;
    for (auto& v : b.hi.data) v = 12;
    for (auto& v : b.exact.data) v = 11.f;
    core::Image8 actual(3, 2, 4, 11);
    actual.at(2, 0, 3) = 20;
    actual.at(0, 1, 1) = 5;
    const BoundsReport r = checkBounds(actual, b);
    EXPECT_EQ(r.failing, 2u);
    EXPECT_EQ(r.firstX, 2);
    EXPECT_EQ(r.firstY, 0);
    EXPECT_EQ(r.channel, 3);
    EXPECT_DOUBLE_EQ(r.distance, 9.0);
    EXPECT_DOUBLE_EQ(r.maxExcess, 8.0);
    EXPECT_EQ(r.heatMap.at(2, 0, 0), 255);
    EXPECT_EQ(r.heatMap.at(1, 0, 0), 0);
    EXPECT_EQ(describe(r),
              "2 of 6 pixels (first at 2,0: alpha 20, exact 11.00, allowed [10, 12], 9.0 ulp "
              "away; worst 8 ulp outside its interval)");
}

TEST(BoundsCheck, InsideEverywherePasses) {
    core::ByteBounds b(2, 2);
    const BoundsReport r = checkBounds(core::Image8(2, 2, 4, 7), b);
    EXPECT_EQ(r.failing, 0u);
    EXPECT_EQ(describe(r), "none of 4 pixels");
}

TEST(BoundsCheck, ShapesMustAgree) {
    EXPECT_THROW(checkBounds(core::Image8(2, 2, 4), core::ByteBounds(3, 2)), std::invalid_argument);
}

}  // namespace
}  // namespace glassay::analysis::dot3
