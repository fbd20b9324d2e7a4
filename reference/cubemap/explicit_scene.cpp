#include "reference/cubemap/explicit_scene.hpp"

#include <cstdio>

#include "reference/cubemap/face_selection.hpp"

namespace glassay::reference::cubemap {

namespace {

// Two triangles over a pixel rectangle whose corners carry c00 (bottom left), c10, c01, c11.
// With c11 = c10 + c01 - c00 the coordinates are affine over the rectangle, so both triangles
// interpolate the same plane and the diagonal is invisible.
void addQuad(ExplicitScene& s, int x0, int y0, int x1, int y1, glm::dvec3 c00, glm::dvec3 c10,
             glm::dvec3 c01, glm::dvec3 c11, int level, int group) {
    const CubeVertex a{{x0, y0}, c00}, b{{x1, y0}, c10}, c{{x0, y1}, c01}, d{{x1, y1}, c11};
    s.triangles.push_back({{a, b, d}, level, group});
    s.triangles.push_back({{a, d, c}, level, group});
}

}  // namespace

const std::vector<glm::dvec3>& tieDirections() {
    static const std::vector<glm::dvec3> d = {
        {1, 1, 0.5}, {-1, -1, 0.25}, {1, -1, -0.5}, {-1, 1, -0.75},  // |x| = |y|
        {1, 0.5, 1}, {-1, 0.25, -1}, {1, -0.5, -1}, {-1, -0.75, 1},  // |x| = |z|
        {0.5, 1, 1}, {0.25, -1, -1}, {-0.5, 1, -1}, {-0.75, -1, 1},  // |y| = |z|
        {1, 1, 1},   {-1, -1, -1},   {1, -1, 1},    {-1, 1, -1},     // all three
    };
    return d;
}

void addExplicitPanel(ExplicitScene& scene, int x0, int y0, int w, int h, int level) {
    if (scene.tieDirections.empty()) scene.tieDirections = tieDirections();
    // The bottom fifth holds the tie strip, the rest a 3 x 2 grid of face tiles.
    const int stripH = h / 5, faceH = h - stripH;
    for (int face = 0; face < kFaceCount; ++face) {
        const int col = face % 3, row = face / 3;
        const int tx0 = x0 + w * col / 3, tx1 = x0 + w * (col + 1) / 3;
        const int ty0 = y0 + stripH + faceH * row / 2, ty1 = y0 + stripH + faceH * (row + 1) / 2;
        const FaceRow& fr = faceRow(face);
        // Window x runs along the face's sc, window y along its tc, each over +-reach.
        glm::dvec3 center(0), ds(0), dt(0);
        center[fr.axis] = fr.sign;
        ds[fr.scAxis] = fr.scSign * kFaceTileReach;
        dt[fr.tcAxis] = fr.tcSign * kFaceTileReach;
        addQuad(scene, tx0, ty0, tx1, ty1, center - ds - dt, center + ds - dt, center - ds + dt,
                center + ds + dt, level, face);
    }
    const auto& ties = scene.tieDirections;
    const int n = static_cast<int>(ties.size());
    for (int k = 0; k < n; ++k) {
        const int tx0 = x0 + w * k / n, tx1 = x0 + w * (k + 1) / n;
        if (tx1 == tx0 || stripH == 0) continue;
        const glm::dvec3 d = ties[k];
        addQuad(scene, tx0, y0, tx1, y0 + stripH, d, d, d, d, level, kTieGroupBase + k);
    }
}

FaceAxes faceAxes(int face) {
    const FaceRow& fr = faceRow(face);
    FaceAxes a;
    a.sc[fr.scAxis] = fr.scSign;
    a.tc[fr.tcAxis] = fr.tcSign;
    return a;
}

void addCentralPanel(ExplicitScene& scene, int x0, int y0, int w, int h, int level) {
    for (int face = 0; face < kFaceCount; ++face) {
        const int col = face % 3, row = face / 3;
        const int tx0 = x0 + w * col / 3, tx1 = x0 + w * (col + 1) / 3;
        const int ty0 = y0 + h * row / 2, ty1 = y0 + h * (row + 1) / 2;
        const FaceAxes axes = faceAxes(face);
        glm::dvec3 center(0);
        center[faceRow(face).axis] = faceRow(face).sign;
        const glm::dvec3 ds = axes.sc * kCentralReach, dt = axes.tc * kCentralReach;
        addQuad(scene, tx0, ty0, tx1, ty1, center - ds - dt, center + ds - dt, center - ds + dt,
                center + ds + dt, level, face);
    }
}

std::string formatDirection(const glm::dvec3& d) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "(%+g,%+g,%+g)", d.x, d.y, d.z);
    return buf;
}

}  // namespace glassay::reference::cubemap
