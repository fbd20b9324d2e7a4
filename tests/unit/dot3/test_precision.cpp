#include <gtest/gtest.h>

#include "reference/dot3/precision.hpp"

namespace glassay::reference::dot3 {
namespace {

TEST(Precision, AnExactByteStaysItself) {
    const Interval r = roundToBytes(Interval::byte(153));
    EXPECT_DOUBLE_EQ(r.lo * 255, 153);
    EXPECT_DOUBLE_EQ(r.hi * 255, 153);
}

TEST(Precision, AValueBetweenBytesMayBecomeEitherNeighbour) {
    const Interval r = roundToBytes(Interval::exact(100.4 / 255));
    EXPECT_DOUBLE_EQ(r.lo * 255, 100);
    EXPECT_DOUBLE_EQ(r.hi * 255, 101);
}

TEST(Precision, TheFinalBoundAddsOneUnitEitherWayWithinTheRange) {
    const ByteRange r = allowedBytes(roundToBytes(Interval::exact(100.4 / 255)));
    EXPECT_EQ(r.lo, 99);
    EXPECT_EQ(r.hi, 102);
    EXPECT_EQ(allowedBytes(Interval::byte(0)).lo, 0);
    EXPECT_EQ(allowedBytes(Interval::byte(255)).hi, 255);
    // A readback off by one unit (harmless-readback-ulp) stays inside.
    EXPECT_EQ(allowedBytes(Interval::byte(7)).lo, 6);
    EXPECT_EQ(allowedBytes(Interval::byte(7)).hi, 8);
}

}  // namespace
}  // namespace glassay::reference::dot3
