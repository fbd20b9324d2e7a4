#include <gtest/gtest.h>

#include "analysis/compare.hpp"

namespace glassay::analysis {
namespace {

TEST(CompareExact, CountsMismatchesAndReportsTheFirstInRowOrder) {
    core::Image8 expected(4, 3, 1, 7), actual = expected;
    actual.at(2, 1) = 9;
    actual.at(0, 2) = 1;
    const ExactDiff d = compareExact(actual, expected);
    EXPECT_EQ(d.mismatches, 2u);
    EXPECT_EQ(d.compared, 12u);
    EXPECT_EQ(d.firstX, 2);
    EXPECT_EQ(d.firstY, 1);
    EXPECT_EQ(d.firstActual, 9);
    EXPECT_EQ(d.firstExpected, 7);
    EXPECT_EQ(d.errorMap.at(2, 1), 255);
    EXPECT_EQ(d.errorMap.at(0, 2), 255);
    EXPECT_EQ(d.errorMap.at(1, 1), 0);
    EXPECT_EQ(describe(d), "2 of 12 pixels (first at 2,1: got 9, expected 7)");
}

TEST(CompareExact, AnyChannelCounts) {
    core::Image8 expected(2, 2, 4, 0), actual = expected;
    actual.at(1, 1, 3) = 1;
    EXPECT_EQ(compareExact(actual, expected).mismatches, 1u);
}

TEST(CompareExact, IdenticalImagesAndShapeMismatch) {
    core::Image8 a(5, 5, 1, 3);
    EXPECT_EQ(describe(compareExact(a, a)), "none of 25 pixels");
    EXPECT_THROW(compareExact(a, core::Image8(5, 4, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace glassay::analysis

namespace glassay::analysis {
namespace {

TEST(Difference, IsSignedPerChannel) {
    core::Image8 a(2, 1, 1), b(2, 1, 1);
    a.at(0, 0) = 3;
    b.at(1, 0) = 5;
    const core::ImageF d = difference(a, b);
    EXPECT_EQ(d.at(0, 0), 3.0f);
    EXPECT_EQ(d.at(1, 0), -5.0f);
}

}  // namespace
}  // namespace glassay::analysis
