#include "analysis/aniso/range_check.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace glassay::analysis::aniso {

RangeDiff compareRange(const core::Image8& actual, const Bounds& b) {
    if (!actual.sameShape(b.lo) || !actual.sameShape(b.hi) || b.mask.width != actual.width ||
        b.mask.height != actual.height)
        throw std::invalid_argument("compareRange: image and bounds differ in shape");
    RangeDiff d;
    d.errorMap = core::Image8(actual.width, actual.height, 4, 0);
    for (int y = 0; y < actual.height; ++y)
        for (int x = 0; x < actual.width; ++x) {
            d.errorMap.at(x, y, 3) = 255;
            if (!b.mask.at(x, y)) continue;
            ++d.compared;
            int excess = 0, channel = 0;
            for (int c = 0; c < actual.channels; ++c) {
                const int v = actual.at(x, y, c), lo = b.lo.at(x, y, c), hi = b.hi.at(x, y, c);
                const int e = v < lo ? lo - v : v > hi ? v - hi : 0;
                if (e > excess) excess = e, channel = c;
            }
            if (excess == 0) {
                for (int c = 0; c < 3; ++c) d.errorMap.at(x, y, c) = 64;
                continue;
            }
            if (d.outside++ == 0) {
                d.firstX = x, d.firstY = y, d.firstChannel = channel;
                d.firstActual = actual.at(x, y, channel);
                d.firstLo = b.lo.at(x, y, channel), d.firstHi = b.hi.at(x, y, channel);
            }
            d.worstExcess = std::max(d.worstExcess, excess);
            d.errorMap.at(x, y, 0) = static_cast<std::uint8_t>(std::min(255, 128 + 8 * excess));
        }
    return d;
}

std::string describe(const RangeDiff& d) {
    if (d.outside == 0) return fmt::format("none of {} judged pixels outside", d.compared);
    return fmt::format(
        "{} of {} judged pixels outside (first at {},{} channel {}: got {}, allowed {}..{}; worst "
        "by {})",
        d.outside, d.compared, d.firstX, d.firstY, d.firstChannel, d.firstActual, d.firstLo,
        d.firstHi, d.worstExcess);
}

}  // namespace glassay::analysis::aniso
