// Decoding a drawing and naming what broke.
#include <gtest/gtest.h>

#include "analysis/cubemap/cube_samples.hpp"
#include "reference/cubemap/explicit_scene.hpp"
#include "reference/cubemap/face_selection.hpp"
#include "reference/cubemap/texel_code.hpp"

namespace glassay::analysis::cubemap {
namespace {

namespace rc = reference::cubemap;

// What a conforming GL draws: the reference's own choice at every pixel. Tests built on it check
// the analysis against the reference, not the reference against the spec: face selection is
// checked against table 3.19 by hand in test_face_selection.cpp.
core::Image8 conforming(const rc::PixelExpectations& e) {
    core::Image8 img(e.width, e.height, 4, 0);
    for (int y = 0; y < e.height; ++y)
        for (int x = 0; x < e.width; ++x) {
            const auto& px = e.at(x, y);
            if (!px.covered) continue;
            const auto& r = e.allowed(px).faces[0];
            const auto c = rc::encodeTexel({r.face, px.level, r.iMin, r.jMin});
            for (int k = 0; k < 4; ++k) img.at(x, y, k) = c[k];
        }
    return img;
}

// A drawing whose texels are changed as a driver bug would: `change` alters a decoded texel's
// id and returns true, which is then encoded back in place, or returns false.
template <class Change>
void recodeTexels(core::Image8& img, Change change) {
    for (std::size_t p = 0; p < img.pixelCount(); ++p) {
        std::uint8_t* px = &img.data[p * 4];
        auto d = rc::decodeTexel(px);
        if (d.kind != rc::Decoded::Texel) continue;
        if (!change(d.id)) continue;
        const auto c = rc::encodeTexel(d.id);
        std::copy(c.begin(), c.end(), px);
    }
}

rc::PixelExpectations scene(std::map<int, glm::dvec3>* ties = nullptr) {
    rc::ExplicitScene s;
    rc::addExplicitPanel(s, 0, 0, 96, 80, 0);
    if (ties)
        for (size_t k = 0; k < s.tieDirections.size(); ++k)
            (*ties)[rc::kTieGroupBase + int(k)] = s.tieDirections[k];
    return rc::expectPixels(96, 80, s.triangles, 16, rc::SamplePrecision{});
}

TEST(CubeSamples, SelfConsistencyTheReferencesOwnChoicesPassAndOneUnitOffStillDoes) {
    std::map<int, glm::dvec3> ties;
    const auto e = scene(&ties);
    auto img = conforming(e);
    EXPECT_TRUE(checkCubeSamples(img, e, "BASE").problems.empty());
    for (auto& v : img.data) v ^= 1;
    const auto c = checkCubeSamples(img, e, "BASE");
    EXPECT_TRUE(c.problems.empty()) << c.problems.front();
    EXPECT_GT(c.ties, 0u);
    const TieRule rule = observeTieRule(c, ties);
    EXPECT_TRUE(rule.problems.empty());
    // allowed.faces[0] is the lowest face index among the tied ones: x before y before z.
    EXPECT_NE(rule.summary.find("x before y before z"), std::string::npos) << rule.summary;
}

TEST(CubeSamples, ASwappedFaceIsNamedWithTheTableRow) {
    const auto e = scene();
    auto img = conforming(e);
    recodeTexels(img, [](rc::TexelId& id) {
        if (id.face > rc::NegX) return false;
        id.face ^= 1;
        return true;
    });
    const auto c = checkCubeSamples(img, e, "BASE");
    ASSERT_FALSE(c.problems.empty());
    EXPECT_NE(c.problems[0].find("sampled where the spec table selects"), std::string::npos)
        << c.problems[0];
    EXPECT_NE(c.problems[0].find("table 3.19"), std::string::npos);
}

TEST(CubeSamples, AMirroredFaceIsCalledMirrored) {
    const auto e = scene();
    auto img = conforming(e);
    recodeTexels(img, [](rc::TexelId& id) {
        if (id.face != rc::NegZ) return false;
        id.i = 15 - id.i;
        return true;
    });
    const auto c = checkCubeSamples(img, e, "BASE");
    ASSERT_FALSE(c.problems.empty());
    EXPECT_NE(c.problems[0].find("face -Z sampled at the wrong texel (s mirrored)"),
              std::string::npos)
        << c.problems[0];
}

TEST(CubeSamples, AnInconsistentTieIsAProblem) {
    std::map<int, glm::dvec3> ties;
    const auto e = scene(&ties);
    auto img = conforming(e);
    // The first tie tile, (+1,+1,+0.5): one pixel from +Y (allowed: it is a tie) and the rest +X.
    bool changed = false;
    for (int y = 0; y < e.height && !changed; ++y)
        for (int x = 0; x < e.width && !changed; ++x) {
            const auto& px = e.at(x, y);
            if (px.group != rc::kTieGroupBase) continue;
            for (const rc::TexelRange& r : e.allowed(px).faces)
                if (r.face == rc::PosY) {
                    const auto c = rc::encodeTexel({rc::PosY, 0, r.iMin, r.jMin});
                    for (int ch = 0; ch < 4; ++ch) img.at(x, y, ch) = c[ch];
                    changed = true;
                }
        }
    ASSERT_TRUE(changed);
    const auto c = checkCubeSamples(img, e, "BASE");
    EXPECT_TRUE(c.problems.empty());
    const TieRule rule = observeTieRule(c, ties);
    ASSERT_EQ(rule.problems.size(), 1u);
    EXPECT_NE(rule.problems[0].find("(+1,+1,+0.5)"), std::string::npos) << rule.problems[0];
}

TEST(CubeSamples, UntexturedPixelsAreReported) {
    const auto e = scene();
    core::Image8 img(e.width, e.height, 4, 0);
    const auto c = checkCubeSamples(img, e, "BASE");
    ASSERT_EQ(c.problems.size(), 1u);
    EXPECT_NE(c.problems[0].find("no cube texel"), std::string::npos);
}

}  // namespace
}  // namespace glassay::analysis::cubemap
