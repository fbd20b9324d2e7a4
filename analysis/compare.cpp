#include "analysis/compare.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace glassay::analysis {

ExactDiff compareExact(const core::Image8& actual, const core::Image8& expected) {
    if (!actual.sameShape(expected))
        throw std::invalid_argument(
            fmt::format("image shapes differ: {}x{}x{} vs {}x{}x{}", actual.width, actual.height,
                        actual.channels, expected.width, expected.height, expected.channels));
    ExactDiff d;
    d.errorMap = core::Image8(actual.width, actual.height, 1);
    d.compared = actual.pixelCount();
    for (int y = 0; y < actual.height; ++y) {
        for (int x = 0; x < actual.width; ++x) {
            bool differs = false;
            for (int c = 0; c < actual.channels; ++c)
                differs = differs || actual.at(x, y, c) != expected.at(x, y, c);
            if (!differs) continue;
            if (d.mismatches++ == 0) {
                d.firstX = x;
                d.firstY = y;
                d.firstActual = actual.at(x, y);
                d.firstExpected = expected.at(x, y);
            }
            d.errorMap.at(x, y) = 255;
        }
    }
    return d;
}

core::ImageF difference(const core::Image8& actual, const core::Image8& expected) {
    if (!actual.sameShape(expected)) throw std::invalid_argument("image shapes differ");
    core::ImageF d(actual.width, actual.height, actual.channels);
    for (std::size_t i = 0; i < d.data.size(); ++i)
        d.data[i] = static_cast<float>(actual.data[i]) - static_cast<float>(expected.data[i]);
    return d;
}

std::string describe(const ExactDiff& d) {
    if (d.mismatches == 0) return fmt::format("none of {} pixels", d.compared);
    return fmt::format("{} of {} pixels (first at {},{}: got {}, expected {})", d.mismatches,
                       d.compared, d.firstX, d.firstY, d.firstActual, d.firstExpected);
}

}  // namespace glassay::analysis
