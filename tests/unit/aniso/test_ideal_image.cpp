#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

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

// The definition the separable integration must reproduce bit for bit: the mean of nx x ny
// bilinear samples of level 0, summed row of samples by row of samples.
core::ImageF supersampled(const MipLevel& tex, const std::vector<IdealBand>& bands, int width,
                              int height) {
    core::ImageF out(width, height, 4, 0.0f);
    const auto wrap = [](int i, int n) { return ((i % n) + n) % n; };
    for (const IdealBand& b : bands) {
        const auto along = [](glm::dvec2 axis) {
            return std::max(8, static_cast<int>(std::ceil(4.0 * glm::length(axis))));
        };
        const int nx = along(b.map.dx), ny = along(b.map.dy);
        const double inv = 1.0 / (static_cast<double>(nx) * ny);
        for (int y = b.y0; y < b.y1; ++y)
            for (int x = 0; x < width; ++x) {
                double sum[4] = {0, 0, 0, 0};
                for (int j = 0; j < ny; ++j)
                    for (int i = 0; i < nx; ++i) {
                        const glm::dvec2 uv = b.map.at(x + (i + 0.5) / nx, y + (j + 0.5) / ny);
                        const double fu = std::floor(uv.x - 0.5), fv = std::floor(uv.y - 0.5);
                        const double a = uv.x - 0.5 - fu, c = uv.y - 0.5 - fv;
                        const int i0 = wrap(static_cast<int>(fu), tex.width);
                        const int i1 = wrap(i0 + 1, tex.width);
                        const int j0 = wrap(static_cast<int>(fv), tex.height);
                        const int j1 = wrap(j0 + 1, tex.height);
                        for (int ch = 0; ch < 4; ++ch)
                            sum[ch] += (1 - a) * (1 - c) * tex.texel(i0, j0, ch) +
                                       a * (1 - c) * tex.texel(i1, j0, ch) +
                                       (1 - a) * c * tex.texel(i0, j1, ch) +
                                       a * c * tex.texel(i1, j1, ch);
                    }
                for (int ch = 0; ch < 4; ++ch) out.at(x, y, ch) = static_cast<float>(sum[ch] * inv);
            }
    }
    return out;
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
        const auto ref = supersampled(c->levels[0], bands, 23, 15);
        ASSERT_EQ(fast.data.size(), ref.data.size());
        EXPECT_EQ(std::memcmp(fast.data.data(), ref.data.data(), ref.data.size() * sizeof(float)),
                  0);
    }
}

TEST(IdealImage, RotatedBandsAreTheSupersampledDefinition) {
    const MipChain c = randomMipChain(16, 3);
    const std::vector<IdealBand> bands = {{footprint(1.5, 4.0, 30, {0.3, 0.1}), 0, 4}};
    const auto fast = idealImage(c.levels[0], bands, 6, 4);
    const auto ref = supersampled(c.levels[0], bands, 6, 4);
    EXPECT_EQ(std::memcmp(fast.data.data(), ref.data.data(), ref.data.size() * sizeof(float)), 0);
}

}  // namespace
}  // namespace glassay::reference::aniso
