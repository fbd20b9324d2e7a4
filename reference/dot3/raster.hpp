#pragma once
// Where each pixel center falls in a triangle mesh, and the values the GL interpolates there
// (glspec21 3.5.1, equation 3.8: perspective-correct with the vertices' clip w, all w equal to 1
// for an orthographic projection), or the provoking vertex's value with flat shading (2.14.7,
// table 2.12).
#include <algorithm>
#include <array>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "reference/dot3/interval.hpp"
#include "reference/dot3/precision.hpp"

namespace glassay::reference::dot3 {

// Vertices in window coordinates, independent triangles (GL_TRIANGLES: vertex 3i provokes).
struct Mesh {
    std::vector<glm::dvec2> positions;
    std::vector<std::array<int, 4>> colors;  // bytes per vertex (Color4ub)
    std::vector<std::array<int, 3>> triangles;
    // Optional, per vertex: clip w (empty: all 1, an orthographic projection) and texture
    // coordinates (s, t, r) for cases whose coordinates are not a function of the position.
    std::vector<double> clipW;
    std::vector<glm::dvec3> texcoords;
    // Optional, per triangle: the vertex whose colors flat shading uses (empty: the third, as for
    // independent triangles). Strips, fans, quads and polygons cut into triangles set it per
    // table 2.12.
    std::vector<int> provoking;
};

// How a smooth datum is interpolated: eq. 3.8 (what glspec21 3.5.1 demands of every attribute but
// depth, appendix J.5), or linearly in window coordinates (what GL versions before 2.1 allowed
// for colors under PERSPECTIVE_CORRECTION_HINT; identical when all w are equal).
enum class Interpolation { PerspectiveCorrect, ScreenLinear };

struct Barycentric {
    int triangle = -1;
    double a = 0, b = 0, c = 0;
};

// The triangle holding the center of pixel (x, y) and its barycentric coordinates. On an edge two
// triangles share, either may be returned: their interpolated values agree there.
std::optional<Barycentric> locate(const Mesh& mesh, int x, int y);

// Every triangle whose closure holds the center of pixel (x, y): two or more where the center
// lies on a shared edge or vertex.
std::vector<Barycentric> locateAll(const Mesh& mesh, int x, int y);

// The weights equation 3.8 gives the vertices: (a / wa, b / wb, c / wc) / (a / wa + b / wb + c /
// wc); `at` itself without clip w or for ScreenLinear.
Barycentric dataWeights(const Mesh& mesh, const Barycentric& at, Interpolation how);

// The primary color at the pixel: exact interpolation widened by kInterpolationSlack, or the
// provoking vertex's bytes when `flat`.
ColorInterval interpolatedColor(const Mesh& mesh, const Barycentric& at, bool flat,
                                Interpolation how = Interpolation::PerspectiveCorrect);

// The texture coordinates (s, t, r) at the pixel (eq. 3.8), widened by kInterpolationSlack.
std::array<Interval, 3> interpolatedTexcoord(const Mesh& mesh, const Barycentric& at,
                                             Interpolation how = Interpolation::PerspectiveCorrect);

// Whether the center of pixel (x, y) lies on an edge of exactly one triangle of the mesh (an
// outer edge, where producing the fragment is the rasterizer's choice).
bool onOuterEdge(const Mesh& mesh, int x, int y);

// The primary color a conforming rasterizer may give pixel (x, y), or nothing where no triangle
// covers it. On a shared edge exactly one of the triangles produces the fragment and the GL does
// not say which (3.5.1): with flat shading their provoking colors differ, so the result is the
// hull over every candidate triangle.
std::optional<ColorInterval> primaryColorAt(const Mesh& mesh, int x, int y, bool flat,
                                            Interpolation how = Interpolation::PerspectiveCorrect);

// The same hull over triangles already located at the pixel (locateAll's result).
std::optional<ColorInterval> primaryColorOf(const Mesh& mesh, std::span<const Barycentric> all,
                                            bool flat,
                                            Interpolation how = Interpolation::PerspectiveCorrect);

// The triangles holding one pixel center, in mesh order: locateAll's answer without a heap
// allocation for the usual one to three.
class Located {
  public:
    void push_back(const Barycentric& b) {
        if (n_ < kInline)
            inline_[n_] = b;
        else
            spill(b);
        ++n_;
    }
    const Barycentric* data() const { return n_ <= kInline ? inline_.data() : spill_.data(); }
    std::size_t size() const { return static_cast<std::size_t>(n_); }
    bool empty() const { return n_ == 0; }
    const Barycentric* begin() const { return data(); }
    const Barycentric* end() const { return data() + n_; }
    const Barycentric& operator[](std::size_t i) const { return data()[i]; }
    operator std::span<const Barycentric>() const { return {data(), size()}; }

  private:
    static constexpr int kInline = 3;
    void spill(const Barycentric& b);
    std::array<Barycentric, kInline> inline_{};
    std::vector<Barycentric> spill_;  // all of them, once there are more than kInline
    int n_ = 0;
};

// locateAll for every pixel of a window rectangle, prepared once: each triangle tests only the
// pixel centers of its bounding box, instead of every pixel testing every triangle. The answers
// (and their order) are locateAll's. Keeps a reference to `mesh`.
class MeshIndex {
  public:
    MeshIndex(const Mesh& mesh, int x0, int y0, int width, int height);

    // Pixels outside the rectangle throw std::out_of_range.
    Located all(int x, int y) const;
    std::optional<Barycentric> locate(int x, int y) const;
    std::optional<ColorInterval> primaryColorAt(
        int x, int y, bool flat, Interpolation how = Interpolation::PerspectiveCorrect) const;
    bool onOuterEdge(int x, int y) const;
    const Mesh& mesh() const { return mesh_; }

  private:
    const Mesh& mesh_;
    int x0_, y0_, width_, height_;
    // Per pixel (row-major) the triangles holding its center, as indices: their barycentric
    // coordinates are computed again when asked (the same arithmetic, so the same values),
    // which keeps the index small; first touching memory costs more here than that arithmetic.
    std::vector<int> start_;  // where each pixel's triangles begin in triangles_
    std::vector<int> triangles_;
    std::vector<double> area_;  // per triangle, as inTriangle computes it
};

// A w x h quad of window coordinates from (x0, y0) cut into n x n cells of two triangles each,
// vertices rounded to whole pixels (so no subpixel snapping moves them);
// colors per grid vertex (row-major, (n+1)^2 entries).
Mesh gridMesh(int x0, int y0, int w, int h, int n,
              const std::vector<std::array<int, 4>>& vertexColors);

// Texels NEAREST may pick for normalized coordinate `s` on a texture of `size` texels with
// CLAMP_TO_EDGE (3.8.8): one, or two when s lies within kTexelTolerance of a texel boundary.
std::vector<int> nearestTexels(double s, int size);
inline constexpr double kTexelTolerance = 1e-3;  // in texels
// The same for every s in an interval: the texels from the lowest to the highest possible.
std::vector<int> nearestTexels(Interval s, int size);
// Both as the range [lo, hi] they always are, without allocating (the per-pixel form).
struct TexelRange {
    int lo = 0, hi = 0;
};
// Inline, with floor from precision.hpp (the library's to the bit): they run for every texture
// of every pixel.
inline TexelRange nearestTexelRange(double s, int size) {
    const double t = s * size;
    const int i = static_cast<int>(exactRounding::floor(t));
    // i - 1 and i + 1 join i within kTexelTolerance of a boundary; clamping keeps them adjacent.
    const int lo = t - i < kTexelTolerance ? i - 1 : i;
    const int hi = i + 1 - t < kTexelTolerance ? i + 1 : i;
    return {std::clamp(lo, 0, size - 1), std::clamp(hi, 0, size - 1)};
}
inline TexelRange nearestTexelRange(Interval s, int size) {
    return {std::clamp(static_cast<int>(exactRounding::floor(s.lo * size - kTexelTolerance)), 0,
                       size - 1),
            std::clamp(static_cast<int>(exactRounding::floor(s.hi * size + kTexelTolerance)), 0,
                       size - 1)};
}

}  // namespace glassay::reference::dot3
