#pragma once
// A triangle set up once for the reference's per-pixel passes (crossings.cpp): its planes,
// facing and depth tolerance, and per row the span of pixel centres that can come within the
// edge margin of it. Only centres inside the span are tested, each with exactly the arithmetic
// of a test at every centre of the triangle's box, so skipping the rest changes no result.
#include <algorithm>
#include <array>
#include <vector>

#include "reference/stencil/crossings.hpp"
#include "reference/stencil/homogeneous_triangle.hpp"

namespace glassay::reference::stencil {

class ScanTriangle {
  public:
    ScanTriangle(const glm::vec4* clip, const RasterSettings& s);

    const HomogeneousTriangle& triangle() const { return t_; }
    bool degenerate() const { return t_.degenerate(); }
    bool front() const { return front_; }
    // depthTolerance of the triangle (0 when degenerate).
    double tolerance() const { return tol_; }

    // Columns [lo, hi] of row y outside which every centre lies at distance <= -margin from
    // the rasterized part (its edges and, without depth clamp, the near and far lines); false
    // when no centre of the row can be within the margin. Clipped to the triangle's box.
    bool span(int y, double margin, int& lo, int& hi) const;

    // Calls visit(x, y, z, dist) for every centre of rows [yBegin, yEnd) of the box with
    // distance > -margin: dist is the signed distance in pixels, z the unclamped window depth.
    template <class Visit>
    void scanRows(const RasterSettings& s, int yBegin, int yEnd, Visit&& visit) const {
        const int y0 = std::max(yBegin, rowBegin_), y1 = std::min(yEnd - 1, rowEnd_);
        const auto& e = t_.edges();
        const Plane& depth = t_.depth();
        const bool clipsDepth = !s.depthClamp && depthGradient_ > 0;
        for (int y = y0; y <= y1; ++y) {
            int lo, hi;
            if (!span(y, s.edgeMargin, lo, hi)) continue;
            const double py = y + 0.5;
            for (int x = lo; x <= hi; ++x) {
                const double px = x + 0.5;
                const double z = depth.at(px, py);
                double d = std::min({e[0].at(px, py), e[1].at(px, py), e[2].at(px, py)});
                if (clipsDepth) d = std::min({d, z / depthGradient_, (1 - z) / depthGradient_});
                if (d <= -s.edgeMargin) continue;
                visit(x, y, z, d);
            }
        }
    }

  private:
    void findRows(double margin);

    // One of the linear functions whose minimum is the distance, in pixels, with the slack
    // that widens its spans so that rounding in either evaluation cannot drop a centre: 1e-9
    // of the largest magnitude it takes over the viewport, far above double's 1e-16.
    struct Bound {
        Plane f;
        double slack = 0;
    };

    HomogeneousTriangle t_;
    bool front_ = false;
    double tol_ = 0, depthGradient_ = 0;
    std::array<Bound, 5> bounds_;
    int boundCount_ = 0;
    // Rows of the box that can hold a span, inclusive: most triangles crossing w = 0 have the
    // whole viewport as their box and far fewer rows.
    int rowBegin_ = 0, rowEnd_ = -1;
};

// Every triangle of `t`, degenerate ones included so that indices match.
std::vector<ScanTriangle> prepareTriangles(const ClipTriangles& t, const RasterSettings& s);

}  // namespace glassay::reference::stencil
