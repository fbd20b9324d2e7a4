#pragma once
// Cube map face selection (glspec21 3.8.6, table 3.19; ARB_texture_cube_map): the major axis of
// the direction (rx ry rz) picks one of six faces, whose sc, tc and ma give the face's (s t).
#include <array>
#include <cmath>
#include <string_view>

#include <glm/vec3.hpp>

namespace glassay::reference::cubemap {

// Faces in the order of their targets, TEXTURE_CUBE_MAP_POSITIVE_X + face.
enum Face : int { PosX = 0, NegX, PosY, NegY, PosZ, NegZ };
inline constexpr int kFaceCount = 6;

std::string_view faceName(int face);  // "+X" ... "-Z"

// One row of table 3.19: sc = scSign * r[scAxis], tc = tcSign * r[tcAxis], ma = r[axis].
struct FaceRow {
    int axis, sign;  // the major axis and its sign
    int scAxis, scSign;
    int tcAxis, tcSign;
};
// Table 3.19, row by row, with x, y, z as axes 0, 1, 2. In the header: every pixel's bound
// reads it six times.
inline constexpr std::array<FaceRow, kFaceCount> kFaceTable = {{
    {0, +1, 2, -1, 1, -1},  // +rx: sc = -rz, tc = -ry
    {0, -1, 2, +1, 1, -1},  // -rx: sc = +rz, tc = -ry
    {1, +1, 0, +1, 2, +1},  // +ry: sc = +rx, tc = +rz
    {1, -1, 0, +1, 2, -1},  // -ry: sc = +rx, tc = -rz
    {2, +1, 0, +1, 1, -1},  // +rz: sc = +rx, tc = -ry
    {2, -1, 0, -1, 1, -1},  // -rz: sc = -rx, tc = -ry
}};
inline const FaceRow& faceRow(int face) {
    return kFaceTable[face];
}
inline int faceOf(int axis, int sign) {
    return axis * 2 + (sign < 0 ? 1 : 0);
}

// The face the table selects where one magnitude is strictly largest; ties (which the spec
// leaves to the implementation) go to the first tied axis in x, y, z order.
inline int selectFace(const glm::dvec3& r) {
    const double ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
    if (ax >= ay && ax >= az) return faceOf(0, r.x < 0 ? -1 : 1);
    if (ay >= az) return faceOf(1, r.y < 0 ? -1 : 1);
    return faceOf(2, r.z < 0 ? -1 : 1);
}

struct FaceCoords {
    double sc, tc, ma;
};
inline FaceCoords faceCoords(int face, const glm::dvec3& r) {
    const FaceRow& row = kFaceTable[face];
    return {row.scSign * r[row.scAxis], row.tcSign * r[row.tcAxis], r[row.axis]};
}

// s = (sc/|ma| + 1)/2 and t = (tc/|ma| + 1)/2 of 3.8.6.
struct FaceST {
    double s, t;
};
FaceST faceST(int face, const glm::dvec3& r);

}  // namespace glassay::reference::cubemap
