#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "analysis/aniso/band_quality.hpp"
#include "reference/aniso/ideal_image.hpp"

namespace glassay::reference::aniso {
namespace {

TEST(IdealImage, AConstantTextureStaysConstantAtAnyTilt) {
    MipChain c = levelColouredMipChain(16, 0, 0);
    const IdealBand b{footprint(1.0, 7.0, 30, {0.3, 0.1}), 0, 4};
    const auto img = idealImage(c.levels[0], {b}, 8, 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) EXPECT_NEAR(img.at(x, y, 0), redOfLevel(0), 1e-3);
}

TEST(IdealImage, ABoxPixelAttenuatesAGratingBySinc) {
    // Period 8 texels at one texel per pixel: the box pixel keeps sinc(1/8) of the amplitude
    // (bilinear reconstruction of the sampled sine costs a little more).
    const MipChain c = sineMipChain(64, 8);
    const IdealBand b{footprint(1.0, 1.0, 0, {0.0, 0.0}), 0, 8};
    const auto img = idealImage(c.levels[0], {b}, 64, 8);
    core::Image8 asBytes(64, 8, 4, 0);
    for (std::size_t i = 0; i < img.data.size(); ++i)
        asBytes.data[i] = static_cast<std::uint8_t>(std::lround(img.data[i]));
    const auto q = analysis::aniso::bandQuality(asBytes, img, 0, 8);
    const double amplitude = q.idealModulation * std::sqrt(2.0);
    const double sinc = std::sin(M_PI / 8) / (M_PI / 8);
    EXPECT_LT(amplitude, 127.5 * sinc + 1);
    EXPECT_GT(amplitude, 127.5 * sinc * 0.9);
    EXPECT_LT(q.rmsError, 0.6);  // rounding only
}

// The first float where two images differ, for the failure message; -1 when none does.
long firstDifference(const core::ImageF& a, const core::ImageF& b) {
    for (std::size_t i = 0; i < a.data.size(); ++i)
        if (std::memcmp(&a.data[i], &b.data[i], sizeof(float)) != 0) return static_cast<long>(i);
    return -1;
}

TEST(IdealImage, AxisAlignedBandsRoundToTheSupersampledFloatsBitForBit) {
    // Grey (one channel computed, copied) and coloured textures; footprints magnified, minified,
    // stretched, mirrored (a negative scale) and with origins on either side of zero.
    const MipChain grey = sineMipChain(64, 8), colour = randomMipChain(32, 5);
    const std::vector<IdealBand> bands = {
        {footprint(1.0, 16.0, 0, {-3.3, 100.7}), 0, 3},
        {footprint(0.4, 0.7, 0, {0.37, 0.21}), 3, 6},
        {footprint(2.0, 2.0, 0, {12.5, -40.25}), 6, 9},
        {{{5.1, 7.9}, {-1.3, 0.0}, {0.0, 3.7}}, 9, 12},
        {footprint(1.0, 5.5, 0, {-200.1, 3.0}), 12, 15},
    };
    for (const MipChain* c : {&grey, &colour}) {
        const auto fast = idealImage(c->levels[0], bands, 23, 15);
        const auto definition = idealImageByDefinition(c->levels[0], bands, 23, 15);
        ASSERT_EQ(fast.data.size(), definition.data.size());
        EXPECT_EQ(firstDifference(fast, definition), -1);
    }
}

TEST(IdealImage, RotatedBandsAreTheSupersampledDefinition) {
    const MipChain c = randomMipChain(16, 3);
    const std::vector<IdealBand> bands = {{footprint(1.5, 4.0, 30, {0.3, 0.1}), 0, 4}};
    const auto fast = idealImage(c.levels[0], bands, 6, 4);
    EXPECT_EQ(firstDifference(fast, idealImageByDefinition(c.levels[0], bands, 6, 4)), -1);
}

// A level of random texels, of any size (wrapping at sizes that are not powers of two); grey:
// red, green and blue agree and alpha is one value, the case idealImage computes on red alone.
MipLevel randomLevel(std::mt19937& rng, int width, int height, bool grey) {
    std::uniform_int_distribution<int> texel(0, 255);
    MipLevel l{width, height,
               std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * 4)};
    const auto alpha = static_cast<std::uint8_t>(texel(rng));
    for (std::size_t i = 0; i < l.rgba.size(); i += 4) {
        for (int c = 0; c < 4; ++c) l.rgba[i + c] = static_cast<std::uint8_t>(texel(rng));
        if (grey) l.rgba[i + 1] = l.rgba[i + 2] = l.rgba[i], l.rgba[i + 3] = alpha;
    }
    return l;
}

// Bands of three rows with random footprints: half axis-aligned (the separable path, mirrored
// along either axis at random), half turned; magnified to minified 12:1, origins far from zero.
std::vector<IdealBand> randomBands(std::mt19937& rng, int count) {
    std::uniform_real_distribution<double> scale(0.3, 12.0), origin(-300.0, 300.0),
        angle(0.0, 360.0), coin(0.0, 1.0);
    std::vector<IdealBand> bands;
    for (int i = 0; i < count; ++i) {
        const double sx = scale(rng), sy = scale(rng);
        const glm::dvec2 o{origin(rng), origin(rng)};
        AffineMap m = footprint(sx, sy, angle(rng), o);
        if (i % 2 == 0)
            m = {o, {coin(rng) < 0.3 ? -sx : sx, 0.0}, {0.0, coin(rng) < 0.3 ? -sy : sy}};
        bands.push_back({m, 3 * i, 3 * i + 3});
    }
    return bands;
}

TEST(IdealImage, IsTheDefinitionBitForBitOnRandomTexturesAndFootprints) {
    std::mt19937 rng(20011);
    std::uniform_int_distribution<int> size(3, 40);
    for (int trial = 0; trial < 24; ++trial) {
        const MipLevel level = randomLevel(rng, size(rng), size(rng), trial % 3 == 0);
        const std::vector<IdealBand> bands = randomBands(rng, 4);
        const int width = 17, height = 12;
        const auto fast = idealImage(level, bands, width, height);
        const auto definition = idealImageByDefinition(level, bands, width, height);
        ASSERT_EQ(fast.data.size(), definition.data.size());
        const long at = firstDifference(fast, definition);
        EXPECT_EQ(at, -1) << "trial " << trial << ": " << (at < 0 ? 0.0f : fast.data[at])
                          << " where the definition gives "
                          << (at < 0 ? 0.0f : definition.data[at]);
    }
}

}  // namespace
}  // namespace glassay::reference::aniso
