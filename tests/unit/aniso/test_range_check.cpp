#include <gtest/gtest.h>

#include "analysis/aniso/range_check.hpp"

namespace glassay::analysis::aniso {
namespace {

TEST(RangeCheck, CountsPixelsOutsideTheirBoundsOnlyWhereJudged) {
    Bounds b{core::Image8(4, 2, 4, 10), core::Image8(4, 2, 4, 20), core::Image8(4, 2, 1, 255)};
    b.mask.at(3, 1) = 0;
    core::Image8 img(4, 2, 4, 15);
    img.at(1, 0, 2) = 25;  // 5 above
    img.at(3, 1, 0) = 0;   // not judged
    const RangeDiff d = compareRange(img, b);
    EXPECT_EQ(d.compared, 7u);
    EXPECT_EQ(d.outside, 1u);
    EXPECT_EQ(d.firstX, 1);
    EXPECT_EQ(d.firstChannel, 2);
    EXPECT_EQ(d.worstExcess, 5);
    EXPECT_NE(describe(d).find("got 25, allowed 10..20"), std::string::npos) << describe(d);
}

TEST(RangeCheck, RejectsShapesThatDiffer) {
    Bounds b{core::Image8(2, 2, 4), core::Image8(2, 2, 4), core::Image8(2, 2, 1)};
    EXPECT_THROW(compareRange(core::Image8(3, 2, 4), b), std::invalid_argument);
}

}  // namespace
}  // namespace glassay::analysis::aniso
