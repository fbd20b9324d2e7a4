// Smooth versus flat shading of the light vector for every polygon primitive. Six panels (one
// per Begin mode: TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN, QUADS, QUAD_STRIP, POLYGON) whose
// vertices carry different encoded light vectors; stage 0 shows them (REPLACE(PRIMARY_COLOR)).
// FLAT: each polygon carries the vector of the vertex table 2.12 names for its mode (2.14.7).
// SMOOTH: triangles interpolate barycentrically (3.5.1 equation 3.8); a polygon with more than
// three edges only has to give a convex combination of its vertices' values (3.5.1), so there the
// bound is each channel's range over the polygon's vertices.
#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "cases/dot3/bodies.hpp"
#include "cases/dot3/combine_gl.hpp"
#include "cases/dot3/judge.hpp"
#include "cases/dot3/light_vector_view.hpp"
#include "core/hash.hpp"
#include "reference/dot3/expectation.hpp"
#include "reference/dot3/tangent_space.hpp"

namespace glassay::cases::dot3 {

namespace {

constexpr GLenum kModes[] = {GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN,
                             GL_QUADS,     GL_QUAD_STRIP,     GL_POLYGON};
constexpr const char* kModeNames[] = {"TRIANGLES", "TRIANGLE_STRIP", "TRIANGLE_FAN",
                                      "QUADS",     "QUAD_STRIP",     "POLYGON"};
constexpr int kPanelColumns = 3, kPanelRows = 2, kStripPairs = 5;
// OpenGL ES 1.1 draws the first row only: it has no QUADS, QUAD_STRIP or POLYGON
// (es_full_spec_1.1 2.6.1), so its second row stays clear.
constexpr int kEsPanels = 3;

// One panel: the vertices in the order they are sent, and the reference's triangles with, per
// triangle, its flat-shading vertex (table 2.12) and the polygon it belongs to.
struct Panel {
    std::vector<glm::dvec2> vertices;
    std::vector<std::array<int, 4>> colors;
    ref::Mesh mesh;
    std::vector<std::vector<int>> polygonOf;  // per triangle: the vertices of its polygon
};

// A distinct unit light vector per vertex, encoded: directions on the upper hemisphere.
std::array<int, 4> vertexVector(int panel, int v) {
    const std::uint32_t h = core::lowbias32(static_cast<std::uint32_t>(panel * 64 + v + 500));
    const double a = (h & 0xFFFF) / 65535.0 * 6.283185307179586,
                 z = 0.15 + (h >> 16) / 65535.0 * 0.8;
    const double r = std::sqrt(1 - z * z);
    return ref::encodeLightColor({r * std::cos(a), r * std::sin(a), z});
}

Panel buildPanel(int p, Span s) {
    Panel out;
    auto X = [&](double f) { return s.x0 + std::round(f * s.w); };
    auto Y = [&](double f) { return s.y0 + std::round(f * s.h); };
    const GLenum mode = kModes[p];
    auto poly = [&](std::vector<int> vs, int provoking) {
        // A convex polygon cut into a fan from its first vertex.
        for (std::size_t k = 1; k + 1 < vs.size(); ++k) {
            out.mesh.triangles.push_back({vs[0], vs[k], vs[k + 1]});
            out.mesh.provoking.push_back(provoking);
            out.polygonOf.push_back(vs);
        }
    };
    if (mode == GL_TRIANGLE_FAN || mode == GL_POLYGON) {
        // A convex fan of 7 vertices: the first at the bottom middle, the rest on an arc.
        out.vertices.push_back({X(0.5), Y(0.08)});
        for (int k = 0; k < 6; ++k) {
            const double a = 3.141592653589793 * (0.05 + 0.9 * k / 5.0);
            out.vertices.push_back({X(0.5 - 0.45 * std::cos(a)), Y(0.08 + 0.84 * std::sin(a))});
        }
        if (mode == GL_POLYGON) {
            poly({0, 1, 2, 3, 4, 5, 6}, 0);  // vertex 1 (table 2.12)
        } else {
            for (int j = 0; j < 5; ++j) poly({0, j + 1, j + 2}, j + 2);  // vertex i + 2
        }
    } else {
        // Pairs of bottom/top vertices left to right, as a strip sends them.
        std::vector<glm::dvec2> pairs;
        for (int k = 0; k < kStripPairs; ++k) {
            const double fx = 0.05 + 0.9 * k / (kStripPairs - 1);
            pairs.push_back({X(fx), Y(0.1 + 0.08 * (k % 2))});
            pairs.push_back({X(fx), Y(0.9 - 0.06 * (k % 3))});
        }
        const int n = static_cast<int>(pairs.size());
        if (mode == GL_TRIANGLE_STRIP || mode == GL_QUAD_STRIP) {
            out.vertices = pairs;
            for (int j = 0; mode == GL_TRIANGLE_STRIP && j + 2 < n; ++j)
                poly({j, j + 1, j + 2}, j + 2);  // vertex i + 2
            for (int j = 0; mode == GL_QUAD_STRIP && 2 * j + 3 < n; ++j)
                poly({2 * j, 2 * j + 2, 2 * j + 3, 2 * j + 1}, 2 * j + 3);  // vertex 2i + 2
        } else if (mode == GL_QUADS) {
            for (int j = 0; 2 * j + 3 < n; j += 2) {  // separate quads from every other cell
                const int base = static_cast<int>(out.vertices.size());
                for (int k : {2 * j, 2 * j + 2, 2 * j + 3, 2 * j + 1})
                    out.vertices.push_back(pairs[k]);
                poly({base, base + 1, base + 2, base + 3}, base + 3);  // vertex 4i
            }
        } else {  // TRIANGLES: each strip cell as two independent triangles
            for (int j = 0; j + 2 < n; j += 2) {
                for (int t = 0; t < 2; ++t) {
                    const int base = static_cast<int>(out.vertices.size());
                    for (int k : {j + t, j + 1 + t, j + 2 + t}) out.vertices.push_back(pairs[k]);
                    poly({base, base + 1, base + 2}, base + 2);  // vertex 3i
                }
            }
        }
    }
    for (int v = 0; v < static_cast<int>(out.vertices.size()); ++v)
        out.colors.push_back(vertexVector(p, v));
    out.mesh.positions = out.vertices;
    out.mesh.colors = out.colors;
    return out;
}

void drawPanel(const gl::Api& gl, const Panel& p, GLenum mode) {
    std::vector<GLfloat> pos;
    std::vector<GLubyte> col;
    for (std::size_t v = 0; v < p.vertices.size(); ++v) {
        pos.insert(pos.end(),
                   {static_cast<GLfloat>(p.vertices[v].x), static_cast<GLfloat>(p.vertices[v].y)});
        for (int c : p.colors[v]) col.push_back(static_cast<GLubyte>(c));
    }
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.VertexPointer(2, GL_FLOAT, 0, pos.data());
    gl.EnableClientState(GL_COLOR_ARRAY);
    gl.ColorPointer(4, GL_UNSIGNED_BYTE, 0, col.data());
    gl.DrawArrays(mode, 0, static_cast<GLsizei>(p.vertices.size()));
    gl.DisableClientState(GL_COLOR_ARRAY);
    gl.DisableClientState(GL_VERTEX_ARRAY);
}

Span panelSpan(int p, int w, int h) {
    const int c = p % kPanelColumns, r = p / kPanelColumns;
    const int x0 = c * w / kPanelColumns, y0 = r * h / kPanelRows;
    return {x0, y0, (c + 1) * w / kPanelColumns - x0, (r + 1) * h / kPanelRows - y0};
}
int panelAt(int x, int y, int w, int h) {
    for (int p = 0; p < 6; ++p) {
        const Span s = panelSpan(p, w, h);
        if (x >= s.x0 && x < s.x0 + s.w && y >= s.y0 && y < s.y0 + s.h) return p;
    }
    return -1;
}

// The primary color a conforming GL may give pixel (x, y) of panel p: the hull over every
// triangle whose closure holds the center (a shared edge may go to either polygon).
std::optional<ref::ColorInterval> colorAt(const Panel& p, std::span<const ref::Barycentric> all,
                                          bool flat, bool polygonal) {
    if (all.empty()) return std::nullopt;
    ref::ColorInterval out{};
    for (std::size_t i = 0; i < all.size(); ++i) {
        ref::ColorInterval c = ref::interpolatedColor(p.mesh, all[i], flat);
        if (!flat && polygonal) {  // any convex combination of the polygon's vertices
            const auto& vs = p.polygonOf[all[i].triangle];
            for (int ch = 0; ch < 4; ++ch) {
                c[ch] = ref::Interval::byte(p.colors[vs[0]][ch]);
                for (int v : vs) c[ch] = ref::hull(c[ch], ref::Interval::byte(p.colors[v][ch]));
            }
        }
        for (int ch = 0; ch < 4; ++ch) out[ch] = i ? ref::hull(out[ch], c[ch]) : c[ch];
    }
    return out;
}

}  // namespace

Verdict primitivePanels(CaseContext& ctx, bool flat) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    std::vector<Panel> panels;
    for (int p = 0; p < 6; ++p) panels.push_back(buildPanel(p, panelSpan(p, w, h)));
    const int drawn = gl.es() ? kEsPanels : 6;
    const LightVectorView view;
    const core::Image8 actual = view.render(ctx, flat, [&] {
        for (int p = 0; p < drawn; ++p) drawPanel(gl, panels[p], kModes[p]);
    });
    core::ByteBounds bounds;
    {
        auto t = ctx.phase(Phase::Reference);
        // The panels tile the framebuffer in columns and rows: panelAt from a column and a row
        // found once per x and per y.
        std::vector<int> panelColumn(static_cast<std::size_t>(w), -1),
            panelRow(static_cast<std::size_t>(h), -1);
        for (int p = 0; p < 6; ++p) {
            const Span s = panelSpan(p, w, h);
            for (int x = s.x0; x < s.x0 + s.w; ++x) panelColumn[x] = p % kPanelColumns;
            for (int y = s.y0; y < s.y0 + s.h; ++y) panelRow[y] = p / kPanelColumns;
        }
        std::vector<ref::MeshIndex> located;  // each panel's mesh over its panel
        for (int k = 0; k < 6; ++k) {
            const Span s = panelSpan(k, w, h);
            located.emplace_back(panels[k].mesh, s.x0, s.y0, s.w, s.h);
        }
        bounds = ref::expectChain(w, h,
                                  [&](int x, int y) {
                                      ref::PixelSetup p;
                                      const int k = panelRow[y] * kPanelColumns + panelColumn[x];
                                      if (k < 0 || k >= drawn) return p;
                                      const bool polygonal = kModes[k] == GL_QUADS ||
                                                             kModes[k] == GL_QUAD_STRIP ||
                                                             kModes[k] == GL_POLYGON;
                                      const auto all = located[k].all(x, y);
                                      const auto c = colorAt(panels[k], all, flat, polygonal);
                                      if (!c) return p;
                                      p = view.pixel(*c);
                                      p.mayKeepClear = located[k].onOuterEdge(x, y);
                                      return p;
                                  },
                                  {});
    }
    Judgement j;
    j.rule = flat ? "with ShadeModel(FLAT) each polygon of TRIANGLES, TRIANGLE_STRIP, "
                    "TRIANGLE_FAN, QUADS, QUAD_STRIP and POLYGON carries the encoded light vector "
                    "of the vertex table 2.12 names (3i, i+2, i+2, 4i, 2i+2, 1)"
                  : "with ShadeModel(SMOOTH) the encoded light vectors of every polygon mode "
                    "interpolate: barycentrically on triangles, as a convex combination of the "
                    "vertices on quads and polygons";
    j.section = flat ? "glspec21 2.14.7 and table 2.12"
                     : "glspec21 3.5.1 (equation 3.8; polygons with more than three edges)";
    if (gl.es()) {
        j.rule = flat ? "with ShadeModel(FLAT) each triangle of TRIANGLES, TRIANGLE_STRIP and "
                        "TRIANGLE_FAN carries the encoded light vector of the vertex table 2.10 "
                        "names (3i, i+2, i+2); the second row, where desktop GL draws QUADS, "
                        "QUAD_STRIP and POLYGON, stays clear"
                      : "with ShadeModel(SMOOTH) the encoded light vectors of TRIANGLES, "
                        "TRIANGLE_STRIP and TRIANGLE_FAN interpolate barycentrically; the second "
                        "row (no quads or polygons on ES 1.1) stays clear";
        j.esSection = flat ? "es_full_spec_1.1 2.12.6 and table 2.10; 2.6.1 (primitive types)"
                           : "es_full_spec_1.1 3.5.1 equation 3.6; 2.6.1 (primitive types)";
    }
    j.drawnAt = [&](int x, int y) {
        const int k = panelAt(x, y, w, h);
        return k < 0 || k >= drawn
                   ? std::string("nothing")
                   : fmt::format("the {} panel (DrawArrays mode {})", kModeNames[k], kModeNames[k]);
    };
    return judge(ctx, actual, bounds, j);
}

}  // namespace glassay::cases::dot3
