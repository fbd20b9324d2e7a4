#include <gtest/gtest.h>

#include <cmath>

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
    analysis::Image8 asBytes(64, 8, 4, 0);
    for (std::size_t i = 0; i < img.data.size(); ++i)
        asBytes.data[i] = static_cast<std::uint8_t>(std::lround(img.data[i]));
    const auto q = analysis::aniso::bandQuality(asBytes, img, 0, 8);
    const double amplitude = q.idealModulation * std::sqrt(2.0);
    const double sinc = std::sin(M_PI / 8) / (M_PI / 8);
    EXPECT_LT(amplitude, 127.5 * sinc + 1);
    EXPECT_GT(amplitude, 127.5 * sinc * 0.9);
    EXPECT_LT(q.rmsError, 0.6);  // rounding only
}

TEST(IdealCache, SameInputsGiveTheSameImage) {
    const MipChain c = randomMipChain(16, 9);
    IdealCache cache;
    const std::vector<IdealBand> bands = {{footprint(2.0, 3.0, 10, {0, 0}), 0, 4}};
    const auto a = cache.get(c.levels[0], bands, 4, 4);
    const auto b = cache.get(c.levels[0], bands, 4, 4);
    EXPECT_EQ(a.get(), b.get());
    const auto other = cache.get(c.levels[1], bands, 4, 4);
    EXPECT_NE(a.get(), other.get());
}

}  // namespace
}  // namespace glassay::reference::aniso
