#include <gtest/gtest.h>

#include <cmath>

#include "analysis/dot3/vector_quality.hpp"

namespace glassay::analysis::dot3 {
namespace {

TEST(VectorQuality, EncodedLengthDecodesEachByte) {
    core::Image8 img(2, 1, 4, 128);
    img.at(0, 0, 2) = 255;  // (~0, ~0, 1)
    EXPECT_NEAR(encodedLength(img, 0, 0), 1.0, 0.01);
    EXPECT_NEAR(encodedLength(img, 1, 0), std::sqrt(3.0) / 255, 1e-9);
}

TEST(VectorQuality, RedErrorFindsTheWorstPixel) {
    core::Image8 img(3, 2, 4, 100);
    img.at(2, 1, 0) = 90;
    core::ImageF ideal(3, 2, 1, 100.f);
    const ErrorStats e = redError(img, ideal, 0, 3, 0, 2);
    EXPECT_DOUBLE_EQ(e.max, 10);
    EXPECT_EQ(e.maxX, 2);
    EXPECT_EQ(e.maxY, 1);
    EXPECT_NEAR(e.mean, 10.0 / 6, 1e-12);
}

}  // namespace
}  // namespace glassay::analysis::dot3
