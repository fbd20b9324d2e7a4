// 2D homogeneous rasterization agrees with the ordinary projected triangle when every vertex is
// in front of the eye, and with the near-clipped polygon when one is behind it.
#include <gtest/gtest.h>

#include <vector>

#include "reference/stencil/homogeneous_triangle.hpp"

namespace glassay::reference::stencil {
namespace {

constexpr int kW = 64, kH = 48;

glm::dvec2 window(const glm::dvec4& c) {
    return {(c.x / c.w + 1) * 0.5 * kW, (c.y / c.w + 1) * 0.5 * kH};
}

double cross2(glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) {
    return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// Point in convex polygon of either orientation.
bool inside(const std::vector<glm::dvec2>& poly, glm::dvec2 p) {
    int pos = 0, neg = 0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const double c = cross2(poly[i], poly[(i + 1) % poly.size()], p);
        pos += c > 0;
        neg += c < 0;
    }
    return pos == 0 || neg == 0;
}

TEST(HomogeneousTriangle, MatchesTheProjectedTriangleInFrontOfTheEye) {
    const glm::vec4 v[3] = {
        {-0.8f, -0.7f, 0.1f, 1.0f}, {1.6f, -0.4f, 0.5f, 2.0f}, {0.2f, 2.1f, 2.0f, 3.0f}};
    const HomogeneousTriangle t(v, kW, kH);
    ASSERT_FALSE(t.degenerate());
    const std::vector<glm::dvec2> poly = {window(v[0]), window(v[1]), window(v[2])};
    EXPECT_GT(t.determinant(), 0);  // counter-clockwise on screen
    EXPECT_GT(cross2(poly[0], poly[1], poly[2]), 0);
    for (int y = 0; y < kH; ++y) {
        for (int x = 0; x < kW; ++x) {
            const glm::dvec2 p(x + 0.5, y + 0.5);
            const auto& e = t.edges();
            const double d = std::min({e[0].at(p.x, p.y), e[1].at(p.x, p.y), e[2].at(p.x, p.y)});
            if (std::abs(d) < 1e-9) continue;
            EXPECT_EQ(d > 0, inside(poly, p)) << x << "," << y;
            if (d > 0) {
                EXPECT_GE(x, t.x0);
                EXPECT_LE(x, t.x1);
                EXPECT_GE(y, t.y0);
                EXPECT_LE(y, t.y1);
            }
        }
    }
    // Window depth at a vertex's own position is its z/w.
    const glm::dvec2 p0 = window(v[0]);
    EXPECT_NEAR(t.depth().at(p0.x, p0.y), 0.5 * 0.1 + 0.5, 1e-9);
    // The edge planes are distances in pixels: unit gradient.
    for (const auto& e : t.edges()) EXPECT_NEAR(e.gradient(), 1, 1e-12);
}

TEST(HomogeneousTriangle, CoversWhatNearClippingLeaves) {
    // One vertex behind the eye (w < 0): the GL clips it away; what remains is the polygon
    // clipped at w = epsilon (glspec21 2.12), which is what must be covered.
    const glm::dvec4 v[3] = {{-0.5, -0.5, 0.2, 1.0}, {0.6, -0.3, 0.3, 1.5}, {0.1, 0.4, -2.0, -1.0}};
    const glm::vec4 vf[3] = {glm::vec4(v[0]), glm::vec4(v[1]), glm::vec4(v[2])};
    const HomogeneousTriangle t(vf, kW, kH);
    std::vector<glm::dvec2> poly;
    const double eps = 1e-7;
    for (int i = 0; i < 3; ++i) {
        const glm::dvec4 a(vf[i]), b(vf[(i + 1) % 3]);
        if (a.w > eps) poly.push_back(window(a));
        if ((a.w > eps) != (b.w > eps)) {
            const double s = (a.w - eps) / (a.w - b.w);
            poly.push_back(window(a + s * (b - a)));
        }
    }
    ASSERT_EQ(poly.size(), 4u);
    int covered = 0;
    for (int y = 0; y < kH; ++y) {
        for (int x = 0; x < kW; ++x) {
            const glm::dvec2 p(x + 0.5, y + 0.5);
            const auto& e = t.edges();
            const double d = std::min({e[0].at(p.x, p.y), e[1].at(p.x, p.y), e[2].at(p.x, p.y)});
            if (std::abs(d) < 1e-6) continue;
            EXPECT_EQ(d > 0, inside(poly, p)) << x << "," << y;
            covered += d > 0;
        }
    }
    EXPECT_GT(covered, 100);
}

TEST(HomogeneousTriangle, ZeroAreaIsDegenerate) {
    const glm::vec4 v[3] = {{0, 0, 0, 1}, {0.5f, 0.5f, 0, 1}, {1, 1, 0, 1}};
    EXPECT_TRUE(HomogeneousTriangle(v, kW, kH).degenerate());
}

}  // namespace
}  // namespace glassay::reference::stencil
