// reflect() per fragment: the highp bound covers float evaluation and perturbed varyings, and
// every pixel's direction is reflect(normalize(p), normalize(n)) of the perspective-correct
// interpolation of both varyings.
#include <gtest/gtest.h>

#include <random>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "reference/cubemap/fragment_reflect.hpp"

namespace glassay::reference::cubemap {
namespace {

glm::dvec3 exactReflect(const glm::dvec3& p, const glm::dvec3& n) {
    return glm::reflect(glm::normalize(p), glm::normalize(n));
}

TEST(FragmentReflect, BoundCoversFloatEvaluation) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-3, 3);
    for (int k = 0; k < 20000; ++k) {
        const glm::vec3 p(u(rng), u(rng), u(rng) - 4), n(u(rng), u(rng), u(rng));
        if (glm::length(n) < 0.1f) continue;
        const glm::vec3 r = glm::reflect(glm::normalize(p), glm::normalize(n));
        const double err = glm::length(glm::dvec3(r) - exactReflect(p, n));
        EXPECT_LE(err, reflectBound(p, 0, n, 0)) << k;
    }
    // Well below the 1 part in 10^5 of interpolation: highp is not what limits the check.
    EXPECT_LT(reflectBound({0, 0, -3}, 0, {0, 0.6, 0.8}, 0), 1e-5);
}

TEST(FragmentReflect, BoundCoversPerturbedVaryings) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < 20000; ++k) {
        const glm::dvec3 p(u(rng), u(rng), u(rng) - 2), n(u(rng), u(rng), u(rng));
        if (glm::length(n) < 0.2) continue;
        const double dp = 0.05 * std::abs(u(rng)), dn = 0.05 * std::abs(u(rng));
        const glm::dvec3 ep = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng))) * dp;
        const glm::dvec3 en = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng))) * dn;
        const double moved = glm::length(exactReflect(p + ep, n + en) - exactReflect(p, n));
        EXPECT_LE(moved, reflectBound(p, dp, n, dn)) << k;
    }
}

TEST(FragmentReflect, PixelsReflectThePerspectiveCorrectVaryings) {
    SphereMesh mesh;  // one triangle facing the eye and away from the origin (the "centre")
    mesh.positions = {{-1, -1, 1}, {1, -1, 1}, {0, 1, -0.5}};
    mesh.normals = {{-0.3, 0, 1}, {0.4, -0.2, 1}, {0, 0.5, 0.7}};
    mesh.triangles = {{0, 1, 2}};
    const glm::dmat4 mv = glm::translate(glm::dmat4(1), glm::dvec3(0, 0, -3));
    const glm::dmat4 proj = glm::perspective(glm::radians(60.0), 1.0, 0.5, 20.0);
    const ReflectScene scene = fragmentReflectScene(mesh, mv, proj, glm::dmat3(1), 1, 64, 64);
    ASSERT_EQ(scene.triangles.size(), 1u);
    const FragmentReflectPixels px = expectFragmentReflect(64, 64, scene, 32, {});
    const ReflectTriangle& t = scene.triangles[0];
    int checked = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            const PixelExpect& e = px.pixels.at(x, y);
            if (!e.covered || e.mayBeEmpty) continue;
            // Barycentrics of the pixel centre in window space, then equation 13.7.
            const glm::dvec2 q(x + 0.5, y + 0.5), a = t[0].window, b = t[1].window, c = t[2].window;
            const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
            const double wa = ((b.x - q.x) * (c.y - q.y) - (c.x - q.x) * (b.y - q.y)) / area;
            const double wb = ((c.x - q.x) * (a.y - q.y) - (a.x - q.x) * (c.y - q.y)) / area;
            const double wc = 1 - wa - wb;
            const double d = wa / t[0].w + wb / t[1].w + wc / t[2].w;
            auto interp = [&](auto member) {
                return (wa * (t[0].*member) / t[0].w + wb * (t[1].*member) / t[1].w +
                        wc * (t[2].*member) / t[2].w) /
                       d;
            };
            const glm::dvec3 r =
                exactReflect(interp(&ReflectVertex::position), interp(&ReflectVertex::normal));
            const CubeSample s = px.pixels.sample(x, y);
            EXPECT_NEAR(glm::length(s.direction - r), 0, 1e-9) << x << "," << y;
            EXPECT_GT(s.eps.x, 0);
            ++checked;
        }
    EXPECT_GT(checked, 200);
    EXPECT_LT(px.ambiguous, std::size_t(checked));
}

}  // namespace
}  // namespace glassay::reference::cubemap
