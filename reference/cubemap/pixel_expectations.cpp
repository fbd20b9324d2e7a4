#include "reference/cubemap/pixel_expectations.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "reference/cubemap/face_selection.hpp"

namespace glassay::reference::cubemap {

namespace {

using Key = std::pair<std::pair<double, double>, std::pair<double, double>>;

Key edgeKey(glm::dvec2 a, glm::dvec2 b) {
    std::pair<double, double> p{a.x, a.y}, q{b.x, b.y};
    if (q < p) std::swap(p, q);
    return {p, q};
}

TriangleSetup setUp(const CubeTriangle& t, int width, int height, const SamplePrecision& p,
                    const std::vector<Key>& sortedEdges) {
    TriangleSetup s{};
    s.tri = t;
    s.area2 = 0;
    s.extent = std::max(width, height);
    const glm::dvec2 a = t.v[0].window, b = t.v[1].window, c = t.v[2].window;
    s.area2 = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    for (int k = 0; k < 3; ++k) {
        const glm::dvec2 p0 = t.v[k].window, p1 = t.v[(k + 1) % 3].window;
        const auto same = std::equal_range(sortedEdges.begin(), sortedEdges.end(), edgeKey(p0, p1));
        s.outerEdge[k] = same.second - same.first < 2;
        s.edgeLength[k] = std::hypot(p1.x - p0.x, p1.y - p0.y);
    }
    if (s.area2 == 0) return s;
    auto plane = [&](double fa, double fb, double fc, double& dx, double& dy) {
        dx = ((fb - fa) * (c.y - a.y) - (fc - fa) * (b.y - a.y)) / s.area2;
        dy = ((fc - fa) * (b.x - a.x) - (fb - fa) * (c.x - a.x)) / s.area2;
    };
    s.perspective = t.v[0].w != 1 || t.v[1].w != 1 || t.v[2].w != 1;
    if (s.perspective) {
        plane(1 / t.v[0].w, 1 / t.v[1].w, 1 / t.v[2].w, s.dDdx, s.dDdy);
        for (int comp = 0; comp < 3; ++comp)
            plane(t.v[0].coord[comp] / t.v[0].w, t.v[1].coord[comp] / t.v[1].w,
                  t.v[2].coord[comp] / t.v[2].w, s.dNdx[comp], s.dNdy[comp]);
    }
    for (int comp = 0; comp < 3; ++comp) {
        const double fa = t.v[0].coord[comp], fb = t.v[1].coord[comp], fc = t.v[2].coord[comp];
        s.dAdx[comp] = ((fb - fa) * (c.y - a.y) - (fc - fa) * (b.y - a.y)) / s.area2;
        s.dAdy[comp] = ((fc - fa) * (b.x - a.x) - (fb - fa) * (c.x - a.x)) / s.area2;
        const double grad = std::abs(s.dAdx[comp]) + std::abs(s.dAdy[comp]);
        const double mag = std::max({std::abs(fa), std::abs(fb), std::abs(fc)});
        // Snapping every vertex by up to one quantum in x and y moves the value at a fixed pixel
        // by at most 2 quanta of gradient; float evaluation of a plane a0 + x dA/dx + y dA/dy
        // anywhere in the window costs `relative` of the largest term.
        s.eps[comp] =
            grad * 2 * p.positionQuantum + p.relative * (mag + grad * std::max(width, height));
    }
    return s;
}

// Distance in pixels from q to the edge opposite vertex k, from its weight: w * 2A / |edge|.
double edgeDistance(const TriangleSetup& s, const glm::dvec3& w, int opposite) {
    const int edge = (opposite + 1) % 3;  // edge (k+1, k+2) is opposite vertex k
    return w[opposite] * std::abs(s.area2) / s.edgeLength[edge];
}

// The pixels of row y, within [xa, xb], that can lie within `margin` of the triangle: a
// conservative span from each edge's distance as an affine function of x (widened by 0.01 pixel
// and one pixel each side, far beyond rounding), so that the exact test runs only inside it.
// False when the row has none.
bool rowSpan(const TriangleSetup& s, int y, double margin, int& xa, int& xb) {
    const double qy = y + 0.5, reach = margin + 0.01, sign = s.area2 > 0 ? 1 : -1;
    double lo = xa, hi = xb;
    for (int k = 0; k < 3; ++k) {
        // The weight of vertex k vanishes on the edge through the other two (barycentric).
        const glm::dvec2 a = s.tri.v[(k + 1) % 3].window, b = s.tri.v[(k + 2) % 3].window;
        const double length = s.edgeLength[(k + 1) % 3];
        const double c0 = ((b.x - a.x) * (qy - a.y) + a.x * (b.y - a.y)) * sign / length;
        const double c1 = -(b.y - a.y) * sign / length;  // distance = c0 + c1 * (x + 0.5)
        if (c1 > 0) lo = std::max(lo, std::floor((-reach - c0) / c1 - 0.5) - 1);
        if (c1 < 0) hi = std::min(hi, std::ceil((-reach - c0) / c1 - 0.5) + 1);
        if (c1 == 0 && c0 < -reach) return false;
    }
    if (!(lo <= hi)) return false;
    xa = static_cast<int>(lo), xb = static_cast<int>(hi);
    return true;
}

bool sameBits(const glm::dvec3& a, const glm::dvec3& b) {
    return std::memcmp(&a, &b, sizeof a) == 0;
}

// Fills in what a pixel expects from the triangle that decides it. The allowed set is a function
// of (direction, the triangle's bound, level): the previous pixel's is kept, and reused by a
// pixel of the same inputs (every pixel of a constant tile).
class Decider {
  public:
    Decider(PixelExpectations& out, const SampleFunction* sampleOf)
        : out_(out), sampleOf_(sampleOf) {
        out_.ranges.reserve(out_.pixels.size() + 16);
        if (sampleOf_) out_.computed.resize(out_.pixels.size());
    }
    void decide(PixelExpect& px, size_t idx, const TriangleSetup& s, const glm::dvec3& w) {
        const CubeSample sample =
            sampleOf_ ? (*sampleOf_)(px.triangle, s, w) : sampleAt(s, out_.precision, w);
        if (sampleOf_) out_.computed[idx] = sample;
        px.level = std::int8_t(s.tri.level);
        px.group = s.tri.group;
        px.tableFace = std::int8_t(selectFace(sample.direction));
        const bool same = last_ && sameBits(sample.direction, lastDirection_) &&
                          sameBits(sample.eps, lastEps_) && s.tri.level == last_->tri.level;
        if (!same) {
            first_ = static_cast<int>(out_.ranges.size());
            count_ = appendAllowedSamples(sample.direction, sample.eps, out_.size(px),
                                          out_.precision.relative, out_.ranges);
        }
        px.firstRange = first_;
        px.rangeCount = std::uint8_t(count_);
        px.tie = count_ > 1;
        lastDirection_ = sample.direction;
        lastEps_ = sample.eps;
        last_ = &s;
    }

  private:
    PixelExpectations& out_;
    const SampleFunction* sampleOf_;
    const TriangleSetup* last_ = nullptr;
    glm::dvec3 lastDirection_{0}, lastEps_{0};
    int first_ = 0, count_ = 0;
};

}  // namespace

TriangleSetup interpolationSetup(const CubeTriangle& t, int width, int height,
                                 const SamplePrecision& precision) {
    return setUp(t, width, height, precision, {});
}

PixelExpectations expectPixels(int width, int height, std::span<const CubeTriangle> triangles,
                               int baseSize, const SamplePrecision& precision) {
    return expectPixels(width, height, triangles, baseSize, precision, nullptr);
}

PixelExpectations expectPixels(int width, int height, std::span<const CubeTriangle> triangles,
                               int baseSize, const SamplePrecision& precision,
                               const SampleFunction& sampleOf) {
    PixelExpectations out;
    out.width = width, out.height = height, out.baseSize = baseSize, out.precision = precision;
    out.pixels.resize(size_t(width) * height);
    std::vector<Key> edges;
    edges.reserve(triangles.size() * 3);
    for (const auto& t : triangles)
        for (int k = 0; k < 3; ++k)
            edges.push_back(edgeKey(t.v[k].window, t.v[(k + 1) % 3].window));
    std::sort(edges.begin(), edges.end());
    out.setups.reserve(triangles.size());  // stable: the decider keeps a pointer to the last
    Decider decider(out, sampleOf ? &sampleOf : nullptr);
    // A pixel inside a triangle belongs to the first such triangle, and is decided there. One
    // just outside every triangle (within the snapping margin, where coverage may differ from the
    // exact triangle) takes the plane of the first triangle it lies near, extended to it: it is
    // decided once every triangle has had its chance to claim it.
    const double margin = 2 * precision.positionQuantum;
    std::vector<bool> claimed(out.pixels.size(), false);
    for (const auto& t : triangles) {
        const int index = static_cast<int>(out.setups.size());
        out.setups.push_back(setUp(t, width, height, precision, edges));
        const TriangleSetup& s = out.setups.back();
        if (s.area2 == 0) continue;
        double x0 = width, x1 = 0, y0 = height, y1 = 0;
        for (const auto& v : t.v) {
            x0 = std::min(x0, v.window.x), x1 = std::max(x1, v.window.x);
            y0 = std::min(y0, v.window.y), y1 = std::max(y1, v.window.y);
        }
        const int xa = std::max(0, int(std::floor(x0 - 1))), xb = std::min(width - 1, int(x1 + 1));
        const int ya = std::max(0, int(std::floor(y0 - 1))), yb = std::min(height - 1, int(y1 + 1));
        for (int y = ya; y <= yb; ++y) {
            int x0 = xa, x1 = xb;
            if (!rowSpan(s, y, margin, x0, x1)) continue;
            for (int x = x0; x <= x1; ++x) {
                const size_t idx = size_t(y) * width + x;
                if (claimed[idx]) continue;
                const glm::dvec3 w = barycentric(s, x, y);
                bool inside = true, nearOuter = false, withinMargin = true;
                for (int k = 0; k < 3; ++k) {
                    const double d = edgeDistance(s, w, k);
                    inside = inside && d >= 0;
                    withinMargin = withinMargin && d >= -margin;
                    nearOuter = nearOuter || (s.outerEdge[(k + 1) % 3] && d < margin);
                }
                if (!withinMargin) continue;
                PixelExpect& px = out.pixels[idx];
                if (inside) {
                    claimed[idx] = true;
                    px.covered = true;
                    px.triangle = index;
                    px.mayBeEmpty = nearOuter;
                    decider.decide(px, idx, s, w);
                } else if (!px.covered) {
                    px.covered = true;
                    px.triangle = index;
                    px.mayBeEmpty = true;
                }
            }
        }
    }
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const size_t idx = size_t(y) * width + x;
            PixelExpect& px = out.pixels[idx];
            if (!px.covered || claimed[idx]) continue;
            const TriangleSetup& s = out.setups[size_t(px.triangle)];
            decider.decide(px, idx, s, barycentric(s, x, y));
        }
    return out;
}

}  // namespace glassay::reference::cubemap
