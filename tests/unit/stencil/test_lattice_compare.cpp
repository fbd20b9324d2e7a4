// Tile-by-tile stencil and colour comparison, and the multi-pass composite comparison.
#include <gtest/gtest.h>

#include "analysis/stencil/lattice_compare.hpp"
#include "analysis/stencil/multipass_compare.hpp"

namespace glassay::analysis::stencil {
namespace {

constexpr std::array<std::uint8_t, 4> kWhite{255, 255, 255, 255}, kBlack{0, 0, 0, 0};

TEST(LatticeCompare, NamesTheFirstWrongPixelOfEachTile) {
    core::Image8 expected(8, 2, 1, 3), actual = expected, written(8, 2, 1, 0), color(8, 2, 4, 0);
    actual.at(5, 1) = 4;
    actual.at(6, 1) = 9;
    const std::vector<TileRect> tiles = {{0, 0, 4, 2}, {4, 0, 4, 2}};
    const LatticeDiff d = compareLattice(actual, expected, color, written, tiles, kWhite, kBlack);
    ASSERT_EQ(d.tiles.size(), 2u);
    EXPECT_TRUE(d.tiles[0].ok());
    EXPECT_EQ(d.tiles[1].stencilMismatches, 2u);
    EXPECT_EQ(d.tiles[1].firstX, 5);
    EXPECT_EQ(d.tiles[1].firstActual, 4);
    EXPECT_EQ(d.tiles[1].firstExpected, 3);
    EXPECT_EQ(d.stencilMismatches, 2u);
}

TEST(LatticeCompare, ColourMustShowExactlyTheFragmentsThatPassed) {
    core::Image8 stencil(2, 1, 1, 0), written(2, 1, 1, 0), color(2, 1, 4, 0);
    written.at(1, 0) = 1;
    for (int c = 0; c < 4; ++c) color.at(0, 0, c) = 255;  // rejected, yet written
    const std::vector<TileRect> tiles = {{0, 0, 2, 1}};
    const LatticeDiff d = compareLattice(stencil, stencil, color, written, tiles, kWhite, kBlack);
    EXPECT_EQ(d.tiles[0].wroteWhenRejected, 1u);
    EXPECT_EQ(d.tiles[0].missingWrites, 1u);
    EXPECT_EQ(d.tiles[0].colorX, 0);
}

TEST(LatticeCompare, AOneUnitReadbackErrorIsNotAColourMismatch) {
    core::Image8 stencil(2, 1, 1, 0), written(2, 1, 1, 0), color(2, 1, 4, 1);
    written.at(1, 0) = 1;
    for (int c = 0; c < 4; ++c) color.at(1, 0, c) = 254;
    const std::vector<TileRect> tiles = {{0, 0, 2, 1}};
    EXPECT_TRUE(
        compareLattice(stencil, stencil, color, written, tiles, kWhite, kBlack).tiles[0].ok());
}

TEST(MultipassCompare, AddsTheDirectLightOnlyWhereTheStencilIsClear) {
    core::Image8 ambient(2, 1, 4, 40), direct(2, 1, 4, 230), shadow(2, 1, 1, 0), excluded(2, 1, 1, 0);
    shadow.at(1, 0) = 1;
    core::Image8 actual = ambient;
    for (int c = 0; c < 4; ++c) actual.at(0, 0, c) = 255;  // 40 + 230 clamps to 255
    EXPECT_EQ(compareAdditive(actual, ambient, direct, shadow, excluded).mismatches, 0u);
    for (int c = 0; c < 4; ++c) actual.at(1, 0, c) = 255;  // lit where the stencil is set
    const BlendDiff d = compareAdditive(actual, ambient, direct, shadow, excluded);
    EXPECT_EQ(d.mismatches, 1u);
    EXPECT_EQ(d.firstX, 1);
}

TEST(MultipassCompare, StaysWithinTheBoundForReadbackErrors) {
    core::Image8 ambient(1, 1, 4, 40), direct(1, 1, 4, 60), shadow(1, 1, 1, 0), excluded(1, 1, 1, 0);
    core::Image8 actual(1, 1, 4, 100 + 4);
    EXPECT_EQ(compareAdditive(actual, ambient, direct, shadow, excluded).mismatches, 0u);
    actual = core::Image8(1, 1, 4, 100 + 5);
    EXPECT_EQ(compareAdditive(actual, ambient, direct, shadow, excluded).mismatches, 1u);
}

}  // namespace
}  // namespace glassay::analysis::stencil
