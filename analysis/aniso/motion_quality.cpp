#include "analysis/aniso/motion_quality.hpp"

#include <cmath>

namespace glassay::analysis::aniso {

namespace {

struct Sums {
    double n = 0, err2 = 0, alias2 = 0, idealMoving2 = 0, variance = 0;
    double sa = 0, si = 0, sai = 0, sii = 0;  // static images, for the gain
};

}  // namespace

std::vector<MotionQuality> motionQuality(const std::vector<Image8>& frames,
                                         const std::vector<ImageF>& ideals, const Image<int>& band,
                                         int bandCount) {
    std::vector<Sums> s(bandCount);
    const int w = band.width, h = band.height;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int b = band.at(x, y);
            if (b < 0 || b >= bandCount) continue;
            double a[kMotionFrames], i[kMotionFrames], as = 0, is = 0;
            for (int f = 0; f < kMotionFrames; ++f) {
                a[f] = frames[f].at(x, y, 0);
                i[f] = ideals[f].at(x, y, 0);
                as += a[f] / kMotionFrames, is += i[f] / kMotionFrames;
            }
            Sums& t = s[b];
            t.n += 1;
            t.err2 += (a[0] - i[0]) * (a[0] - i[0]);
            const double moving = 0.5 * (a[0] - a[2]), idealMoving = 0.5 * (i[0] - i[2]);
            t.alias2 += (moving - idealMoving) * (moving - idealMoving);
            t.idealMoving2 += idealMoving * idealMoving;
            double m = 0, m2 = 0;
            for (int f = 0; f < kMotionFrames; ++f) {
                const double d = a[f] - i[f];
                m += d / kMotionFrames, m2 += d * d / kMotionFrames;
            }
            t.variance += std::max(0.0, m2 - m * m);
            t.sa += as, t.si += is, t.sai += as * is, t.sii += is * is;
        }
    std::vector<MotionQuality> out(bandCount);
    for (int b = 0; b < bandCount; ++b) {
        const Sums& t = s[b];
        if (t.n == 0) continue;
        MotionQuality& q = out[b];
        q.pixels = static_cast<std::size_t>(t.n);
        q.rmsError = std::sqrt(t.err2 / t.n);
        q.aliasing = std::sqrt(t.alias2 / t.n);
        q.idealMoving = std::sqrt(t.idealMoving2 / t.n);
        q.sparkle = std::sqrt(t.variance / t.n);
        const double cov = t.sai / t.n - (t.sa / t.n) * (t.si / t.n);
        const double var = t.sii / t.n - (t.si / t.n) * (t.si / t.n);
        q.sharpness = var > 1e-9 ? cov / var : 0;
    }
    return out;
}

}  // namespace glassay::analysis::aniso
