// Table 3.19 (glspec21 3.8.6) and the texel code.
#include <gtest/gtest.h>

#include "reference/cubemap/face_selection.hpp"
#include "reference/cubemap/texel_code.hpp"

namespace glassay::reference::cubemap {
namespace {

TEST(FaceSelection, TheLargestMagnitudePicksTheFace) {
    EXPECT_EQ(selectFace({0.9, 0.1, -0.2}), PosX);
    EXPECT_EQ(selectFace({-0.9, 0.1, -0.2}), NegX);
    EXPECT_EQ(selectFace({0.1, 0.5, -0.2}), PosY);
    EXPECT_EQ(selectFace({0.1, -0.5, -0.2}), NegY);
    EXPECT_EQ(selectFace({0.1, 0.5, 0.7}), PosZ);
    EXPECT_EQ(selectFace({0.1, 0.5, -0.7}), NegZ);
}

TEST(FaceSelection, TiesGoToTheFirstAxis) {
    EXPECT_EQ(selectFace({1, 1, 0}), PosX);
    EXPECT_EQ(selectFace({0, -1, 1}), NegY);
    EXPECT_EQ(selectFace({-1, -1, -1}), NegX);
}

// Each row of table 3.19, at a direction with distinct minor components.
TEST(FaceSelection, TableRows) {
    struct Row {
        int face;
        glm::dvec3 dir;
        double sc, tc;
    } rows[] = {
        {PosX, {1, 0.5, 0.25}, -0.25, -0.5}, {NegX, {-1, 0.5, 0.25}, 0.25, -0.5},
        {PosY, {0.25, 1, 0.5}, 0.25, 0.5},   {NegY, {0.25, -1, 0.5}, 0.25, -0.5},
        {PosZ, {0.25, 0.5, 1}, 0.25, -0.5},  {NegZ, {0.25, 0.5, -1}, -0.25, -0.5},
    };
    for (const auto& row : rows) {
        ASSERT_EQ(selectFace(row.dir), row.face) << faceName(row.face);
        const FaceCoords c = faceCoords(row.face, row.dir);
        EXPECT_DOUBLE_EQ(c.sc, row.sc) << faceName(row.face);
        EXPECT_DOUBLE_EQ(c.tc, row.tc) << faceName(row.face);
        EXPECT_DOUBLE_EQ(std::abs(c.ma), 1.0);
        const FaceST st = faceST(row.face, row.dir);
        EXPECT_DOUBLE_EQ(st.s, (row.sc + 1) / 2);
        EXPECT_DOUBLE_EQ(st.t, (row.tc + 1) / 2);
    }
}

TEST(TexelCode, RoundTripsAndSurvivesOneUnit) {
    for (int face = 0; face < 6; ++face)
        for (int level : {0, 3, 7})
            for (int i : {0, 17, 63})
                for (int j : {0, 40, 63}) {
                    const TexelId id{face, level, i, j};
                    auto c = encodeTexel(id);
                    for (int delta : {0, 1}) {
                        std::uint8_t px[4];
                        for (int k = 0; k < 4; ++k) px[k] = c[k] ^ delta;
                        const DecodedTexel d = decodeTexel(px);
                        ASSERT_EQ(d.kind, Decoded::Texel);
                        EXPECT_EQ(d.id, id);
                    }
                }
}

TEST(TexelCode, BackgroundAndStrayColors) {
    const std::uint8_t background[4] = {0, 0, 0, 1};
    EXPECT_EQ(decodeTexel(background).kind, Decoded::Background);
    const std::uint8_t stray[4] = {4, 2, 2, 255};  // red between two codes
    EXPECT_EQ(decodeTexel(stray).kind, Decoded::Invalid);
    const std::uint8_t white[4] = {255, 255, 255, 255};  // blue names face 7
    EXPECT_EQ(decodeTexel(white).kind, Decoded::Invalid);
}

}  // namespace
}  // namespace glassay::reference::cubemap
