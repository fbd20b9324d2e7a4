#include "analysis/aniso/motion_quality.hpp"

#include <algorithm>
#include <cmath>

namespace glassay::analysis::aniso {

namespace {

struct Sums {
    double n = 0, err2 = 0, alias2 = 0, idealMoving2 = 0, variance = 0;
    double sa = 0, si = 0, sai = 0, sii = 0;  // static images, for the gain
};

// One pixel's share of a band's sums.
struct PixelTerms {
    double err2, alias2, idealMoving2, variance, as, is;
};

PixelTerms pixelTerms(const std::vector<core::Image8>& frames, const std::vector<core::ImageF>& ideals, int x,
                      int y) {
    double a[kMotionFrames], i[kMotionFrames], as = 0, is = 0;
    for (int f = 0; f < kMotionFrames; ++f) {
        a[f] = frames[f].at(x, y, 0);
        i[f] = ideals[f].at(x, y, 0);
        as += a[f] / kMotionFrames, is += i[f] / kMotionFrames;
    }
    PixelTerms p;
    p.err2 = (a[0] - i[0]) * (a[0] - i[0]);
    const double moving = 0.5 * (a[0] - a[2]), idealMoving = 0.5 * (i[0] - i[2]);
    p.alias2 = (moving - idealMoving) * (moving - idealMoving);
    p.idealMoving2 = idealMoving * idealMoving;
    double m = 0, m2 = 0;
    for (int f = 0; f < kMotionFrames; ++f) {
        const double d = a[f] - i[f];
        m += d / kMotionFrames, m2 += d * d / kMotionFrames;
    }
    p.variance = std::max(0.0, m2 - m * m);
    p.as = as, p.is = is;
    return p;
}

void add(Sums& t, const PixelTerms& p) {
    t.n += 1;
    t.err2 += p.err2;
    t.alias2 += p.alias2;
    t.idealMoving2 += p.idealMoving2;
    t.variance += p.variance;
    t.sa += p.as, t.si += p.is, t.sai += p.as * p.is, t.sii += p.is * p.is;
}

std::vector<MotionQuality> qualities(const std::vector<Sums>& s) {
    std::vector<MotionQuality> out(s.size());
    for (std::size_t b = 0; b < s.size(); ++b) {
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

}  // namespace

std::vector<std::vector<MotionQuality>> motionQuality(const std::vector<core::Image8>& frames,
                                                      const std::vector<core::ImageF>& ideals,
                                                      const std::vector<Banding>& bandings) {
    std::vector<std::vector<Sums>> s;
    for (const Banding& g : bandings) s.emplace_back(g.bandCount);
    if (bandings.empty()) return {};
    const int w = bandings[0].band->width, h = bandings[0].band->height;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            bool judged = false;
            for (const Banding& g : bandings) {
                const int b = g.band->at(x, y);
                judged = judged || (b >= 0 && b < g.bandCount);
            }
            if (!judged) continue;
            // The pixel's terms once, added to its band in every banding: each band's sums
            // still run over its pixels in the same order.
            const PixelTerms p = pixelTerms(frames, ideals, x, y);
            for (std::size_t k = 0; k < bandings.size(); ++k) {
                const int b = bandings[k].band->at(x, y);
                if (b >= 0 && b < bandings[k].bandCount) add(s[k][b], p);
            }
        }
    std::vector<std::vector<MotionQuality>> out;
    for (const auto& sums : s) out.push_back(qualities(sums));
    return out;
}

std::vector<MotionQuality> motionQuality(const std::vector<core::Image8>& frames,
                                         const std::vector<core::ImageF>& ideals, const core::Image<int>& band,
                                         int bandCount) {
    return motionQuality(frames, ideals, std::vector<Banding>{{&band, bandCount}})[0];
}

}  // namespace glassay::analysis::aniso
