#include "analysis/cubemap/filter_check.hpp"

#include <algorithm>
#include <cmath>

namespace glassay::analysis::cubemap {

void checkFilteredRows(const core::Image8& actual, int y0, int y1,
                       std::span<const AllowedColor> allowed, double tolerance, FilterCheck& out) {
    if (out.errorMap.width != actual.width || out.errorMap.height != actual.height ||
        out.errorMap.channels != 3)
        out.errorMap = core::Image8(actual.width, actual.height, 3, 0);
    if (!out.expected.sameShape(actual))
        out.expected = core::Image8(actual.width, actual.height, 4, 0);
    for (int y = y0; y < y1; ++y)
        for (int x = 0; x < actual.width; ++x) {
            const AllowedColor& a = allowed[size_t(y - y0) * actual.width + x];
            for (int c = 0; c < 4; ++c)
                out.expected.at(x, y, c) =
                    a.kind == AllowedColor::Unchecked
                        ? std::uint8_t(c < 3 ? 128 : 255)
                        : std::uint8_t(std::clamp(std::lround((a.lo[c] + a.hi[c]) / 2), 0L, 255L));
            if (a.kind == AllowedColor::Unchecked) continue;
            if (a.kind == AllowedColor::MayBeEmpty && actual.at(x, y, 3) < 128) continue;
            ++out.checked;
            double excess = 0;
            for (int c = 0; c < 4; ++c) {
                const double v = actual.at(x, y, c);
                excess = std::max({excess, a.lo[c] - tolerance - v, v - a.hi[c] - tolerance});
            }
            const std::uint8_t gray = actual.at(x, y, 0) / 4;
            for (int c = 0; c < 3; ++c) out.errorMap.at(x, y, c) = gray;
            if (excess <= 0) continue;
            if (out.errors++ == 0) out.firstX = x, out.firstY = y;
            out.worstExcess = std::max(out.worstExcess, excess);
            out.errorMap.at(x, y, 0) = 255;
            out.errorMap.at(x, y, 1) = out.errorMap.at(x, y, 2) = 0;
        }
}

FilterCheck checkFilteredColors(const core::Image8& actual,
                                const std::vector<AllowedColor>& allowed, double tolerance) {
    FilterCheck out;
    checkFilteredRows(actual, 0, actual.height, allowed, tolerance, out);
    return out;
}

}  // namespace glassay::analysis::cubemap
