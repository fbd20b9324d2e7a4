#include "reference/cubemap/perspective_scene.hpp"

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/mat4x4.hpp>

#include "reference/cubemap/explicit_scene.hpp"
#include "reference/cubemap/face_selection.hpp"

namespace glassay::reference::cubemap {

PerspectiveScene perspectiveScene(int width, int height) {
    PerspectiveScene s;
    // The GL gets float matrices and positions: the reference uses exactly those values.
    s.projection = glm::dmat4(
        glm::mat4(glm::frustum(-1.0, 1.0, -1.0, 1.0, kPerspectiveNear, kPerspectiveFar)));
    // A floor from 2 to 9 units in front of the eye: P(a, b) = origin + a U + b V.
    const glm::dvec3 origin(0, -1, -2), U(1.6, 0, 0), V(0, 2.3, -7);
    auto vertex = [&](double a, double b, const glm::dvec3& coord) {
        const glm::dvec3 eye = glm::dvec3(glm::vec3(origin + a * U + b * V));
        const glm::dvec4 clip = s.projection * glm::dvec4(eye, 1);
        s.eyePositions.push_back(eye);
        // Viewport 0, 0, width, height (glspec21 2.11.1).
        return CubeVertex{
            {(clip.x / clip.w + 1) * width / 2, (clip.y / clip.w + 1) * height / 2}, coord, clip.w};
    };
    // Tiles 3 x 2 over a in [-1, 1], b in [0, 1], with gaps: neighbouring tiles carry unrelated
    // coordinates, so no pixel may be in doubt between two of them.
    constexpr double kGap = 0.03;
    for (int face = 0; face < kFaceCount; ++face) {
        const int col = face % 3, row = face / 3;
        const double a0 = -1 + 2.0 * col / 3 + kGap, a1 = -1 + 2.0 * (col + 1) / 3 - kGap;
        const double b0 = row / 2.0 + kGap, b1 = (row + 1) / 2.0 - kGap;
        const FaceRow& fr = faceRow(face);
        glm::dvec3 center(0), ds(0), dt(0);
        center[fr.axis] = fr.sign;
        ds[fr.scAxis] = fr.scSign * kFaceTileReach;
        dt[fr.tcAxis] = fr.tcSign * kFaceTileReach;
        // Affine in (a, b): both triangles of a tile lie on one plane of coordinates.
        const CubeVertex p00 = vertex(a0, b0, center - ds - dt),
                         p10 = vertex(a1, b0, center + ds - dt);
        const CubeVertex p01 = vertex(a0, b1, center - ds + dt),
                         p11 = vertex(a1, b1, center + ds + dt);
        s.eyePositions.resize(s.eyePositions.size() - 4);
        auto add = [&](const CubeVertex& x, const CubeVertex& y, const CubeVertex& z, double ax,
                       double bx, double ay, double by, double az, double bz) {
            s.triangles.push_back({{x, y, z}, 0, face});
            for (auto [a, b] : {std::pair{ax, bx}, std::pair{ay, by}, std::pair{az, bz}})
                s.eyePositions.push_back(glm::dvec3(glm::vec3(origin + a * U + b * V)));
        };
        add(p00, p10, p11, a0, b0, a1, b0, a1, b1);
        add(p00, p11, p01, a0, b0, a1, b1, a0, b1);
    }
    return s;
}

}  // namespace glassay::reference::cubemap
