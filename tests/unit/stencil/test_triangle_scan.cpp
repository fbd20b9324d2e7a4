// The row spans only skip work: every centre of a triangle's box that the distance test keeps
// is visited, with the same depth and distance, whatever the triangle (behind the eye, crossing
// w = 0, at infinity, sliver-thin); and the banded count equals the whole-image one.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <utility>

#include "reference/stencil/scenes.hpp"
#include "reference/stencil/techniques.hpp"
#include "reference/stencil/triangle_scan.hpp"

namespace glassay::reference::stencil {
namespace {

using Visits = std::map<std::pair<int, int>, std::pair<double, double>>;

// The test at every centre of the box, as the reference did before it had spans: a refactoring
// guard (the spans against the code they replaced), not a spec oracle; the coverage rule itself is
// checked against an independent point-in-triangle test of the projected triangle in
// test_homogeneous_triangle.cpp.
Visits everyCentre(const HomogeneousTriangle& t, const RasterSettings& s) {
    Visits v;
    const double g = t.depth().gradient();
    for (int y = t.y0; y <= t.y1; ++y) {
        for (int x = t.x0; x <= t.x1; ++x) {
            const double px = x + 0.5, py = y + 0.5;
            const double z = t.depth().at(px, py);
            const auto& e = t.edges();
            double d = std::min({e[0].at(px, py), e[1].at(px, py), e[2].at(px, py)});
            if (!s.depthClamp && g > 0) d = std::min({d, z / g, (1 - z) / g});
            if (d > -s.edgeMargin) v[{x, y}] = {z, d};
        }
    }
    return v;
}

Visits scanned(const ScanTriangle& t, const RasterSettings& s) {
    Visits v;
    t.scanRows(s, 0, s.height, [&](int x, int y, double z, double d) { v[{x, y}] = {z, d}; });
    return v;
}

TEST(TriangleScan, RefactoringGuardSpansVisitExactlyTheCentresThePerPixelTestKept) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-2, 2), w(-1, 2);
    std::size_t visited = 0;
    for (int i = 0; i < 3000; ++i) {
        glm::vec4 v[3];
        for (glm::vec4& c : v) {
            const float cw = i % 7 == 0 ? 0.0f : w(rng);
            c = {u(rng) * std::abs(cw), u(rng) * std::abs(cw), u(rng) * std::abs(cw), cw};
        }
        if (i % 5 == 0) v[2] = v[0] + (v[1] - v[0]) * 0.5f + glm::vec4(1e-4f, 0, 0, 0);  // sliver
        const RasterSettings s{57 + i % 11, 43 + i % 5, edgeMarginFor(i % 9), i % 2 == 0, true};
        const ScanTriangle t(v, s);
        if (t.degenerate()) continue;
        const Visits all = everyCentre(t.triangle(), s);
        visited += all.size();
        ASSERT_EQ(scanned(t, s), all) << "triangle " << i;
    }
    EXPECT_GT(visited, 100000u);  // the triangles cover something
}

TEST(TriangleScan, BandedCrossingsEqualTheWholeImage) {
    constexpr int kW = 131, kH = 77;  // bands of 15 rows, the last short
    const SceneSpec spec = groundSphereBoxScenes(true)[1];
    const ShadowScene g = buildShadowScene(spec, {true, Extrusion::Infinite}, kW, kH);
    const RasterSettings s{kW, kH, edgeMarginFor(4), false, true};
    const Crossings whole = countCrossings(g.volumes, sceneDepth(g.scene, s), s);
    Crossings banded = whole;
    for (auto* v : {&banded.frontPass, &banded.backPass, &banded.frontFail, &banded.backFail})
        std::fill(v->begin(), v->end(), 0xFFFF);
    std::fill(banded.flags.begin(), banded.flags.end(), 0xFF);
    crossingsByBand(g.scene, s, g.volumes, s, [&](const Crossings& c, int y0) {
        const std::size_t at = static_cast<std::size_t>(y0) * kW;
        std::copy(c.frontPass.begin(), c.frontPass.end(), banded.frontPass.begin() + at);
        std::copy(c.backPass.begin(), c.backPass.end(), banded.backPass.begin() + at);
        std::copy(c.frontFail.begin(), c.frontFail.end(), banded.frontFail.begin() + at);
        std::copy(c.backFail.begin(), c.backFail.end(), banded.backFail.begin() + at);
        std::copy(c.flags.begin(), c.flags.end(), banded.flags.begin() + at);
    });
    EXPECT_EQ(banded.frontPass, whole.frontPass);
    EXPECT_EQ(banded.backPass, whole.backPass);
    EXPECT_EQ(banded.frontFail, whole.frontFail);
    EXPECT_EQ(banded.backFail, whole.backFail);
    EXPECT_EQ(banded.flags, whole.flags);
    const ExpectedStencil a = expectedStencil(whole, Technique::ZFailWrapping),
                          b = expectedStencil(g.scene, s, g.volumes, s, Technique::ZFailWrapping);
    EXPECT_EQ(a.stencil.data, b.stencil.data);
    EXPECT_EQ(a.excluded.data, b.excluded.data);
    EXPECT_EQ(a.edgePixels, b.edgePixels);
    EXPECT_EQ(a.depthPixels, b.depthPixels);
}

}  // namespace
}  // namespace glassay::reference::stencil
