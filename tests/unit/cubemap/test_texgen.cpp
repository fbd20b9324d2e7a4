// Per-vertex texgen of glspec21 2.11.4 and the sphere map's area split.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "reference/cubemap/texgen_sphere.hpp"

namespace glassay::reference::cubemap {
namespace {

TEST(Texgen, ReflectionOfTheViewRayAtTheSphereFrontGoesBackToTheEye) {
    const glm::dmat4 mv = glm::translate(glm::dmat4(1), glm::dvec3(0, 0, -3));
    // The vertex nearest the eye: u = (0,0,-1), n = (0,0,1): r = u - 2n(n.u) = (0,0,1).
    const glm::dvec3 r = texgenCoord(CubeTexgen::ReflectionMap, mv, {0, 0, 1}, {0, 0, 1}, false);
    EXPECT_NEAR(r.x, 0, 1e-12);
    EXPECT_NEAR(r.z, 1, 1e-12);
}

TEST(Texgen, UnnormalizedNormalsEnterTheFormulaAsTheyAre) {
    const glm::dmat4 mv =
        glm::scale(glm::translate(glm::dmat4(1), glm::dvec3(0, 0, -3)), glm::dvec3(0.5));
    // nf = (0,0,1) / 0.5 = (0,0,2); u = (0,0,-1): r = u - 2 nf (nf.u) = (0,0,-1) + 8 (0,0,1).
    const glm::dvec3 r = texgenCoord(CubeTexgen::ReflectionMap, mv, {0, 0, 1}, {0, 0, 1}, false);
    EXPECT_NEAR(r.z, 7, 1e-12);
    const glm::dvec3 rn = texgenCoord(CubeTexgen::ReflectionMap, mv, {0, 0, 1}, {0, 0, 1}, true);
    EXPECT_NEAR(rn.z, 1, 1e-12);
    const glm::dvec3 n = texgenCoord(CubeTexgen::NormalMap, mv, {0, 0, 1}, {0, 0, 1}, false);
    EXPECT_NEAR(n.z, 2, 1e-12);
}

TEST(Texgen, SphereMapIsCarriedAsPlusZFaceCoordinates) {
    const glm::dmat4 mv = glm::translate(glm::dmat4(1), glm::dvec3(0, 0, -3));
    // At the front vertex r = (0,0,1): m = 4, s = t = 1/2 -> direction (0, 0, 1).
    const glm::dvec3 d = texgenCoord(CubeTexgen::SphereMap, mv, {0, 0, 1}, {0, 0, 1}, false);
    EXPECT_NEAR(d.x, 0, 1e-12);
    EXPECT_NEAR(d.y, 0, 1e-12);
    EXPECT_EQ(d.z, 1);
}

TEST(Texgen, SphereMapAreasAreTheTalksFortyFortyTwenty) {
    const SphereMapAreas a = sphereMapAreas();
    EXPECT_NEAR(a.front, std::acos(-1.0) / 8, 1e-12);
    EXPECT_NEAR(a.back, std::acos(-1.0) / 8, 1e-12);
    EXPECT_NEAR(a.front + a.back + a.unused, 1, 1e-12);
    EXPECT_NEAR(a.unused, 0.2146, 1e-4);
}

TEST(Texgen, OnlyFrontFacesAreKeptAndWoundCounterClockwise) {
    const SphereMesh mesh = tessellatedSphere(8, 16);
    SphereView view;
    view.modelview = glm::translate(glm::dmat4(1), glm::dvec3(0, 0, -3));
    view.half = 1.2;
    const TexgenSphere s = texgenSphereTriangles(mesh, view, CubeTexgen::NormalMap, 64, 64);
    ASSERT_FALSE(s.triangles.empty());
    EXPECT_LT(s.triangles.size(), mesh.triangles.size());
    for (const auto& t : s.triangles) {
        const auto a = t.v[0].window, b = t.v[1].window, c = t.v[2].window;
        EXPECT_GT((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y), 0);
        for (const auto& v : t.v) EXPECT_GE(v.coord.z, -1e-9);  // normals toward the viewer
    }
}

}  // namespace
}  // namespace glassay::reference::cubemap
