#include "analysis/dot3/bounds_check.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace glassay::analysis::dot3 {

namespace {
constexpr const char* kChannels[] = {"red", "green", "blue", "alpha"};
}

BoundsReport checkBounds(const core::Image8& actual, const core::ByteBounds& b) {
    if (actual.width != b.lo.width || actual.height != b.lo.height || actual.channels != 4 ||
        !b.lo.sameShape(b.hi) || b.exact.width != b.lo.width || b.exact.height != b.lo.height)
        throw std::invalid_argument("image and bounds shapes differ");
    BoundsReport r;
    r.compared = actual.pixelCount();
    r.heatMap = core::Image8(actual.width, actual.height, 4, 255);
    for (int y = 0; y < actual.height; ++y)
        for (int x = 0; x < actual.width; ++x) {
            double worst = 0, worstExcess = 0;
            int worstChannel = -1;
            for (int c = 0; c < 4; ++c) {
                const int v = actual.at(x, y, c), lo = b.lo.at(x, y, c), hi = b.hi.at(x, y, c);
                const double d = std::abs(v - static_cast<double>(b.exact.at(x, y, c)));
                worst = std::max(worst, d);
                const int excess = v < lo ? lo - v : (v > hi ? v - hi : 0);
                if (excess > worstExcess) {
                    worstExcess = excess;
                    worstChannel = c;
                }
            }
            r.maxDistance = std::max(r.maxDistance, worst);
            r.maxExcess = std::max(r.maxExcess, worstExcess);
            auto* px = &r.heatMap.at(x, y, 0);
            if (worstChannel < 0) {
                px[0] = 0;
                px[1] = static_cast<std::uint8_t>(std::min(255.0, 40.0 + worst * 40.0));
                px[2] = 0;
                continue;
            }
            px[0] = 255;
            px[1] = 0;
            px[2] = static_cast<std::uint8_t>(std::min(255.0, worstExcess * 8.0));
            if (r.failing++ == 0) {
                r.firstX = x;
                r.firstY = y;
                r.channel = worstChannel;
                r.actual = actual.at(x, y, worstChannel);
                r.lo = b.lo.at(x, y, worstChannel);
                r.hi = b.hi.at(x, y, worstChannel);
                r.exact = b.exact.at(x, y, worstChannel);
                r.distance = std::abs(r.actual - r.exact);
            }
        }
    return r;
}

std::string describe(const BoundsReport& r) {
    if (r.failing == 0) return fmt::format("none of {} pixels", r.compared);
    return fmt::format(
        "{} of {} pixels (first at {},{}: {} {}, exact {:.2f}, allowed [{}, {}], {:.1f} ulp "
        "away; worst {:.0f} ulp outside its interval)",
        r.failing, r.compared, r.firstX, r.firstY, kChannels[r.channel], r.actual, r.exact, r.lo,
        r.hi, r.distance, r.maxExcess);
}

core::Image8 exactImage(const core::ByteBounds& b) {
    core::Image8 out(b.exact.width, b.exact.height, 4);
    for (std::size_t i = 0; i < out.data.size(); ++i)
        out.data[i] =
            static_cast<std::uint8_t>(std::lround(std::clamp(b.exact.data[i], 0.f, 255.f)));
    return out;
}

}  // namespace glassay::analysis::dot3
