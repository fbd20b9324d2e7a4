#include "reference/aniso/texture_filter.hpp"

#include <algorithm>
#include <cmath>

namespace glassay::reference::aniso {

namespace {

int wrap(int i, int n) {  // REPEAT (3.8.7, and "mod" of 3.8.8)
    if (static_cast<unsigned>(i) < static_cast<unsigned>(n)) return i;  // most are: no division
    const int m = i % n;
    return m < 0 ? m + n : m;
}

// One axis of equation 3.26: the texel pair (REPEAT wrap) and the weight of the second.
struct Tap {
    int i0, i1;
    double weight;
};

Tap tap(double u, int n) {
    const double f = std::floor(u - 0.5);
    const int i0 = wrap(static_cast<int>(f), n);
    return {i0, i0 + 1 == n ? 0 : i0 + 1, (u - 0.5) - f};
}

// The four texels of one cell as doubles. The breakpoints of one box mostly lie in the same
// cell, so its texels are read and converted once for all of them.
struct Cell {
    int i0 = -1, i1 = -1, j0 = -1, j1 = -1;
    double t00[4], t10[4], t01[4], t11[4];

    void load(const MipLevel& lv, const Tap& s, const Tap& t) {
        if (s.i0 == i0 && s.i1 == i1 && t.i0 == j0 && t.i1 == j1) return;
        i0 = s.i0, i1 = s.i1, j0 = t.i0, j1 = t.i1;
        for (int c = 0; c < 4; ++c) {
            t00[c] = lv.texel(i0, j0, c), t10[c] = lv.texel(i1, j0, c);
            t01[c] = lv.texel(i0, j1, c), t11[c] = lv.texel(i1, j1, c);
        }
    }
    // Equation 3.26; the weights rounded as the products (1 - a) * (1 - b) etc. round them.
    std::array<float, 4> bilinear(double a, double b) const {
        const double w00 = (1 - a) * (1 - b), w10 = a * (1 - b), w01 = (1 - a) * b, w11 = a * b;
        std::array<float, 4> out{};
        for (int c = 0; c < 4; ++c)
            out[c] = static_cast<float>(w00 * t00[c] + w10 * t10[c] + w01 * t01[c] + w11 * t11[c]);
        return out;
    }
};

// Equation 3.26 at level coordinates (u, v) of one level, REPEAT wrap. Inlined, as are nearest()
// and include(): returned through the stack, the four floats cost more than the arithmetic.
[[gnu::always_inline]] inline std::array<float, 4> bilinear(const MipLevel& lv, double u,
                                                            double v) {
    const Tap s = tap(u, lv.width), t = tap(v, lv.height);
    Cell cell;
    cell.load(lv, s, t);
    return cell.bilinear(s.weight, t.weight);
}

[[gnu::always_inline]] inline std::array<float, 4> nearest(const MipLevel& lv, double u,
                                                           double v) {  // 3.23, 3.24
    const int i = wrap(static_cast<int>(std::floor(u)), lv.width);
    const int j = wrap(static_cast<int>(std::floor(v)), lv.height);
    std::array<float, 4> out{};
    for (int c = 0; c < 4; ++c) out[c] = lv.texel(i, j, c);
    return out;
}

[[gnu::always_inline]] inline void include(ValueRange& r, const std::array<float, 4>& v) {
    for (int c = 0; c < 4; ++c) {
        r.lo[c] = std::min(r.lo[c], v[c]);
        r.hi[c] = std::max(r.hi[c], v[c]);
    }
}

ValueRange emptyRange() {
    ValueRange r;
    r.lo.fill(1e30f);
    r.hi.fill(-1e30f);
    return r;
}

// Calls f at each point where a piecewise-bilinear function over [c - e, c + e] can take its
// extremes: the ends, and each texel centre (k + 1/2) inside, where the pieces meet. (A range
// is a minimum and a maximum, so the order of the points does not matter.)
template <typename F>
void forEachBreakpoint(double c, double e, F&& f) {
    f(c - e);
    f(c + e);
    for (double k = std::ceil(c - e - 0.5); k + 0.5 < c + e; ++k)
        if (k + 0.5 > c - e) f(k + 0.5);
}

// Every value the level's bilinear (or nearest) filter takes over the box of half-width e.
// Bilinear is linear along each axis inside a cell, so its extremes over the box lie on the
// grid of breakpoints; nearest takes each texel the box touches.
ValueRange levelRange(const MipLevel& lv, bool linear, double u, double v, double e) {
    ValueRange r = emptyRange();
    if (linear) {
        Cell cell;
        forEachBreakpoint(u, e, [&](double pu) {
            const Tap s = tap(pu, lv.width);
            forEachBreakpoint(v, e, [&](double pv) {
                const Tap t = tap(pv, lv.height);
                cell.load(lv, s, t);
                include(r, cell.bilinear(s.weight, t.weight));
            });
        });
    } else {
        for (double i = std::floor(u - e); i <= std::floor(u + e); ++i)
            for (double j = std::floor(v - e); j <= std::floor(v + e); ++j)
                include(r, nearest(lv, i + 0.5, j + 0.5));
    }
    return r;
}

struct Levels {
    int base, q;  // levelbase and q = min(p, levelmax) of 3.8.8
};

Levels levels(const MipChain& tex, const Sampling& s) {
    return {s.baseLevel, std::min(tex.levelCount() - 1, s.maxLevel)};
}

// d of equation 3.27 (LINEAR_MIPMAP_NEAREST).
int nearestLevel(const Levels& l, double lambda) {
    if (lambda <= 0.5) return l.base;
    if (l.base + lambda <= l.q + 0.5) return static_cast<int>(std::ceil(l.base + lambda + 0.5)) - 1;
    return l.q;
}

}  // namespace

const char* minFilterName(MinFilter f) {
    switch (f) {
        case MinFilter::Nearest:
            return "NEAREST";
        case MinFilter::Linear:
            return "LINEAR";
        case MinFilter::LinearMipmapNearest:
            return "LINEAR_MIPMAP_NEAREST";
        case MinFilter::LinearMipmapLinear:
            return "LINEAR_MIPMAP_LINEAR";
    }
    return "?";
}

bool mipmaps(MinFilter f) {
    return f == MinFilter::LinearMipmapNearest || f == MinFilter::LinearMipmapLinear;
}

ValueRange filterRange(const MipChain& tex, const Sampling& sampling, double s, double t,
                       double coordError, double lambdaLo, double lambdaHi) {
    const Levels l = levels(tex, sampling);
    const double baseWidth = tex.levels[l.base].width;
    // The range at one level: coordinates scaled to its size; the coordinate error shrinks with
    // the level, the weight quantisation (one step of a weight = a shift of one step) does not.
    auto at = [&](int d, bool linear) {
        const MipLevel& lv = tex.levels[d];
        const double e = coordError * lv.width / baseWidth + kWeightStep;
        return levelRange(lv, linear, s * lv.width, t * lv.height, e);
    };
    switch (sampling.minFilter) {
        case MinFilter::Nearest:
            return at(l.base, false);
        case MinFilter::Linear:
            return at(l.base, true);
        case MinFilter::LinearMipmapNearest: {
            ValueRange r = emptyRange();
            for (int d = nearestLevel(l, lambdaLo); d <= nearestLevel(l, lambdaHi); ++d) {
                const ValueRange one = at(d, true);
                include(r, one.lo);
                include(r, one.hi);
            }
            return r;
        }
        case MinFilter::LinearMipmapLinear: {
            // Magnification (lambda <= c = 0) uses the base level, as lambda = 0 does here.
            const double lo = std::max(0.0, lambdaLo), hi = std::max(0.0, lambdaHi);
            // The upper level of one k is the lower one of the next: each level's range once.
            int cachedLevel = -1;
            ValueRange cached;
            auto linearAt = [&](int d) {
                if (d != cachedLevel) cached = at(d, true), cachedLevel = d;
                return cached;
            };
            ValueRange r = emptyRange();
            for (double k = std::floor(lo); k <= std::floor(hi); ++k) {
                const int d1 = l.base + static_cast<int>(k);
                if (d1 >= l.q) {  // 3.28, 3.29: both levels are q
                    const ValueRange one = linearAt(l.q);
                    include(r, one.lo);
                    include(r, one.hi);
                    continue;
                }
                const ValueRange r1 = linearAt(d1), r2 = linearAt(d1 + 1);
                const double f0 = std::clamp(std::max(lo, k) - k - kWeightStep, 0.0, 1.0);
                const double f1 = std::clamp(std::min(hi, k + 1) - k + kWeightStep, 0.0, 1.0);
                for (double f : {f0, f1}) {
                    std::array<float, 4> a{}, b{};
                    for (int c = 0; c < 4; ++c) {
                        a[c] = static_cast<float>((1 - f) * r1.lo[c] + f * r2.lo[c]);
                        b[c] = static_cast<float>((1 - f) * r1.hi[c] + f * r2.hi[c]);
                    }
                    include(r, a);
                    include(r, b);
                }
            }
            return r;
        }
    }
    return emptyRange();
}

std::array<float, 4> filterExact(const MipChain& tex, const Sampling& sampling, double s, double t,
                                 double lambda) {
    const Levels l = levels(tex, sampling);
    auto at = [&](int d, bool linear) {
        const MipLevel& lv = tex.levels[d];
        return linear ? bilinear(lv, s * lv.width, t * lv.height)
                      : nearest(lv, s * lv.width, t * lv.height);
    };
    switch (sampling.minFilter) {
        case MinFilter::Nearest:
            return at(l.base, false);
        case MinFilter::Linear:
            return at(l.base, true);
        case MinFilter::LinearMipmapNearest:
            return at(nearestLevel(l, lambda), true);
        case MinFilter::LinearMipmapLinear: {
            const double lam = std::max(0.0, lambda);
            if (l.base + lam >= l.q) return at(l.q, true);
            const int d1 = l.base + static_cast<int>(std::floor(lam));
            const double f = lam - std::floor(lam);
            const auto a = at(d1, true), b = at(d1 + 1, true);
            std::array<float, 4> out{};
            for (int c = 0; c < 4; ++c) out[c] = static_cast<float>((1 - f) * a[c] + f * b[c]);
            return out;
        }
    }
    return {};
}

}  // namespace glassay::reference::aniso
