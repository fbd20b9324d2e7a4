// The reference's crossing counts against facts about closed volumes: along a whole eye ray a
// closed volume is entered as often as it is left, so z-pass and z-fail agree wherever the eye is
// outside every volume, differ by one per volume around the eye otherwise, and both say "in
// shadow" exactly where the segment from the scene point to the light hits an occluder.
#include <gtest/gtest.h>

#include <optional>

#include "reference/stencil/crossings.hpp"
#include "reference/stencil/scenes.hpp"
#include "reference/stencil/techniques.hpp"

namespace glassay::reference::stencil {
namespace {

constexpr int kW = 96, kH = 96;

struct Counted {
    ShadowScene geometry;
    SceneDepth depth;
    Crossings crossings;
};

Counted count(const SceneSpec& spec, VolumeOptions options, bool depthClamp) {
    Counted c;
    c.geometry = buildShadowScene(spec, options, kW, kH);
    const RasterSettings s{kW, kH, edgeMarginFor(8), depthClamp, true};
    c.depth = sceneDepth(c.geometry.scene, s);
    c.crossings = countCrossings(c.geometry.volumes, c.depth, s);
    return c;
}

int zpass(const Crossings& c, std::size_t p) {
    return c.frontPass[p] - c.backPass[p];
}
int zfail(const Crossings& c, std::size_t p) {
    return c.backFail[p] - c.frontFail[p];
}

// Moller-Trumbore: the parameter along o + t d where it meets the triangle, if it does.
std::optional<double> hit(glm::dvec3 o, glm::dvec3 d, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(d, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-14) return std::nullopt;
    const glm::dvec3 s = o - a;
    const double u = glm::dot(s, p) / det;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(d, q) / det;
    if (u < 0 || v < 0 || u + v > 1) return std::nullopt;
    return glm::dot(e2, q) / det;
}

TEST(Crossings, ZPassAndZFailAgreeWithTheEyeOutside) {
    for (const SceneSpec& spec : groundSphereBoxScenes()) {
        const Counted c = count(spec, {true, Extrusion::Finite}, true);
        std::size_t compared = 0, shadowed = 0;
        for (std::size_t p = 0; p < c.crossings.pixelCount(); ++p) {
            if (c.crossings.flags[p]) continue;
            ++compared;
            shadowed += zfail(c.crossings, p) != 0;
            ASSERT_EQ(zpass(c.crossings, p), zfail(c.crossings, p)) << "pixel " << p;
            ASSERT_GE(zfail(c.crossings, p), 0);
        }
        EXPECT_GT(compared, 0.97 * kW * kH);
        EXPECT_GT(shadowed, 0.02 * kW * kH);  // the scene has shadows to speak of
    }
}

TEST(Crossings, InfiniteExtrusionAgreesWithFinite) {
    for (std::size_t i = 0; i < 2; ++i) {
        const Counted finite = count(groundSphereBoxScenes()[i], {true, Extrusion::Finite}, true);
        const Counted infinite =
            count(groundSphereBoxScenes(true)[i], {true, Extrusion::Infinite}, false);
        for (std::size_t p = 0; p < finite.crossings.pixelCount(); ++p) {
            if (finite.crossings.flags[p] || infinite.crossings.flags[p]) continue;
            ASSERT_EQ(zfail(finite.crossings, p), zfail(infinite.crossings, p)) << "pixel " << p;
        }
    }
}

TEST(Crossings, ZPassIsOffByOneWithTheEyeInsideAVolume) {
    const Counted c = count(eyeInsideScenes()[0], {true, Extrusion::Finite}, true);
    std::size_t compared = 0, shadowed = 0;
    for (std::size_t p = 0; p < c.crossings.pixelCount(); ++p) {
        if (c.crossings.flags[p]) continue;
        ++compared;
        shadowed += zfail(c.crossings, p) != 0;
        ASSERT_EQ(zpass(c.crossings, p), zfail(c.crossings, p) - 1) << "pixel " << p;
    }
    EXPECT_GT(compared, 0.97 * kW * kH);
    EXPECT_GT(shadowed, 0.02 * kW * kH);
}

TEST(Crossings, ZFailShadowIsWhereTheSegmentToTheLightHitsAnOccluder) {
    for (const SceneSpec& spec : groundSphereBoxScenes()) {
        const Counted c = count(spec, {true, Extrusion::Finite}, true);
        const glm::dmat4 inv =
            glm::inverse(projectionMatrix(spec.view, 1.0) * viewMatrix(spec.view));
        std::size_t disagree = 0, compared = 0;
        for (int y = 0; y < kH; ++y) {
            for (int x = 0; x < kW; ++x) {
                const std::size_t p = static_cast<std::size_t>(y) * kW + x;
                if (c.crossings.flags[p]) continue;
                // The eye ray through the pixel centre and the nearest scene surface on it.
                const glm::dvec4 far =
                    inv * glm::dvec4(2 * (x + 0.5) / kW - 1, 2 * (y + 0.5) / kH - 1, 1, 1);
                const glm::dvec3 dir = glm::dvec3(far) / far.w - spec.view.eye;
                double tNear = 1e300;
                std::vector<const Mesh*> meshes = {&spec.ground};
                for (const Mesh& m : spec.occluders) meshes.push_back(&m);
                for (const Mesh* m : meshes)
                    for (const auto& t : m->triangles)
                        if (auto h = hit(spec.view.eye, dir, m->vertices[t.x], m->vertices[t.y],
                                         m->vertices[t.z]);
                            h && *h > 0)
                            tNear = std::min(tNear, *h);
                const glm::dvec3 point = spec.view.eye + tNear * dir;
                bool blocked = false;
                for (const Mesh& m : spec.occluders)
                    for (const auto& t : m.triangles)
                        if (auto h = hit(point, spec.light - point, m.vertices[t.x],
                                         m.vertices[t.y], m.vertices[t.z]);
                            h && *h > 1e-6 && *h < 1)
                            blocked = true;
                ++compared;
                disagree += blocked != inShadow(c.crossings, p);
            }
        }
        // A point on the terminator of the sphere may be counted either way by the two methods
        // (the volume starts on the occluder's surface); allow those few.
        EXPECT_LE(disagree, compared / 1000) << disagree << " of " << compared;
    }
}

}  // namespace
}  // namespace glassay::reference::stencil
