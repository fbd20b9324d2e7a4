#include "analysis/aniso/band_quality.hpp"

#include <algorithm>
#include <cmath>

namespace glassay::analysis::aniso {

BandQuality bandQuality(const core::Image8& actual, const core::ImageF& ideal, int y0, int y1) {
    double n = 0, sa = 0, sa2 = 0, si = 0, si2 = 0, se2 = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = 0; x < actual.width; ++x) {
            const double a = actual.at(x, y, 0), i = ideal.at(x, y, 0);
            n += 1, sa += a, sa2 += a * a, si += i, si2 += i * i, se2 += (a - i) * (a - i);
        }
    BandQuality q;
    if (n == 0) return q;
    const double va = std::max(0.0, sa2 / n - (sa / n) * (sa / n));
    const double vi = std::max(0.0, si2 / n - (si / n) * (si / n));
    q.rmsError = std::sqrt(se2 / n);
    q.modulation = std::sqrt(va);
    q.idealModulation = std::sqrt(vi);
    q.sharpness = q.idealModulation > 0 ? q.modulation / q.idealModulation : 0;
    q.excessEnergy = std::max(0.0, va - vi);
    return q;
}

double rmsDifference(const core::Image8& a, const core::Image8& b,
                     const std::vector<RowSpan>& rows) {
    double se = 0, n = 0;
    for (const RowSpan& span : rows)
        for (int y = span.y0; y < span.y1; ++y)
            for (int x = 0; x < a.width; ++x) {
                const double d = a.at(x, y, 0) - b.at(x, y, 0);
                se += d * d, n += 1;
            }
    return n ? std::sqrt(se / n) : 0;
}

double meanTemporalVariance(const core::Image8* frames, int count, int y0, int y1) {
    if (count < 2) return 0;
    double total = 0, n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = 0; x < frames[0].width; ++x) {
            double s = 0, s2 = 0;
            for (int f = 0; f < count; ++f) {
                const double v = frames[f].at(x, y, 0);
                s += v, s2 += v * v;
            }
            total += std::max(0.0, s2 / count - (s / count) * (s / count));
            n += 1;
        }
    return n ? total / n : 0;
}

}  // namespace glassay::analysis::aniso
