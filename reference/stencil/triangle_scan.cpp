#include "reference/stencil/triangle_scan.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace glassay::reference::stencil {

ScanTriangle::ScanTriangle(const glm::vec4* clip, const RasterSettings& s)
    : t_(clip, s.width, s.height), front_((t_.determinant() > 0) == s.frontFaceCcw) {
    if (t_.degenerate()) return;
    tol_ = depthTolerance(t_, s.edgeMargin);
    depthGradient_ = t_.depth().gradient();
    auto largest = [&](const Plane& f, double extra) {
        return std::abs(f.a) * (s.width + 1) + std::abs(f.b) * (s.height + 1) + std::abs(f.c) +
               extra;
    };
    auto add = [&](Plane f, double extra) {
        const double magnitude = largest(f, s.edgeMargin + extra);
        if (!std::isfinite(magnitude)) return;  // it narrows no span: the test decides alone
        bounds_[boundCount_++] = {f, 1e-9 * magnitude};
    };
    for (const Plane& e : t_.edges()) add(e, 0);
    const double g = depthGradient_;
    if (!s.depthClamp && g > 0) {
        // The test divides the depth (and 1 - depth) by g: its rounding scales with the
        // depth's own magnitude over g, which the quotients' coefficients need not show.
        const Plane& z = t_.depth();
        const double viaDepth = largest(z, 1) / g;
        add({z.a / g, z.b / g, z.c / g}, viaDepth);
        add({-z.a / g, -z.b / g, (1 - z.c) / g}, viaDepth);
    }
    findRows(s.edgeMargin);
}

void ScanTriangle::findRows(double margin) {
    // The box of centres clipped by every bound, widened by twice its slack: a convex polygon
    // holding every centre a span can keep. Its rounding is far below the slack, and a row more
    // on either side covers the rest. Each clip adds one vertex to the box's four, or more
    // only where rounding makes near-collinear vertices alternate; then every row is kept.
    rowBegin_ = t_.y0;
    rowEnd_ = t_.y1;
    std::array<glm::dvec2, 16> poly, next;
    poly[0] = {t_.x0 + 0.5, t_.y0 + 0.5};
    poly[1] = {t_.x1 + 0.5, t_.y0 + 0.5};
    poly[2] = {t_.x1 + 0.5, t_.y1 + 0.5};
    poly[3] = {t_.x0 + 0.5, t_.y1 + 0.5};
    std::size_t n = 4;
    for (int k = 0; k < boundCount_ && n > 0; ++k) {
        const Plane& f = bounds_[k].f;
        const double keep = margin + 2 * bounds_[k].slack;
        std::size_t m = 0;
        for (std::size_t i = 0; i < n; ++i) {
            if (m + 2 > next.size()) return;
            const glm::dvec2 &a = poly[i], &b = poly[(i + 1) % n];
            const double da = f.at(a.x, a.y) + keep, db = f.at(b.x, b.y) + keep;
            if (da >= 0) next[m++] = a;
            if ((da >= 0) != (db >= 0)) next[m++] = a + (b - a) * (da / (da - db));
        }
        poly = next;
        n = m;
    }
    if (n == 0) {
        rowEnd_ = rowBegin_ - 1;
        return;
    }
    double lo = poly[0].y, hi = poly[0].y;
    for (std::size_t i = 1; i < n; ++i) {
        lo = std::min(lo, poly[i].y);
        hi = std::max(hi, poly[i].y);
    }
    rowBegin_ = std::max(t_.y0, static_cast<int>(std::floor(lo - 0.5)) - 1);
    rowEnd_ = std::min(t_.y1, static_cast<int>(std::ceil(hi - 0.5)) + 1);
}

bool ScanTriangle::span(int y, double margin, int& lo, int& hi) const {
    const double py = y + 0.5;
    double xlo = t_.x0, xhi = t_.x1;
    for (int k = 0; k < boundCount_; ++k) {
        const Plane& f = bounds_[k].f;
        // f > -margin - slack at px = x + 0.5 means a * px > limit; floor and ceil keep one
        // column more than needed.
        const double limit = -margin - bounds_[k].slack - (f.b * py + f.c);
        if (f.a > 0)
            xlo = std::max(xlo, std::floor(limit / f.a - 0.5));
        else if (f.a < 0)
            xhi = std::min(xhi, std::ceil(limit / f.a - 0.5));
        else if (limit >= 0)
            return false;
        if (!(xlo <= xhi)) return false;
    }
    lo = static_cast<int>(xlo);
    hi = static_cast<int>(xhi);
    return true;
}

std::vector<ScanTriangle> prepareTriangles(const ClipTriangles& t, const RasterSettings& s) {
    std::vector<ScanTriangle> out;
    out.reserve(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) out.emplace_back(&t.vertices[3 * i], s);
    return out;
}

}  // namespace glassay::reference::stencil
