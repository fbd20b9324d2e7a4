#include "reference/cubemap/face_selection.hpp"

#include <cmath>

namespace glassay::reference::cubemap {

namespace {

// Table 3.19, row by row, with x, y, z as axes 0, 1, 2.
constexpr std::array<FaceRow, kFaceCount> kTable = {{
    {0, +1, 2, -1, 1, -1},  // +rx: sc = -rz, tc = -ry
    {0, -1, 2, +1, 1, -1},  // -rx: sc = +rz, tc = -ry
    {1, +1, 0, +1, 2, +1},  // +ry: sc = +rx, tc = +rz
    {1, -1, 0, +1, 2, -1},  // -ry: sc = +rx, tc = -rz
    {2, +1, 0, +1, 1, -1},  // +rz: sc = +rx, tc = -ry
    {2, -1, 0, -1, 1, -1},  // -rz: sc = -rx, tc = -ry
}};

constexpr std::array<std::string_view, kFaceCount> kNames = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

}  // namespace

std::string_view faceName(int face) {
    return face >= 0 && face < kFaceCount ? kNames[face] : std::string_view("none");
}

const FaceRow& faceRow(int face) {
    return kTable[face];
}

int faceOf(int axis, int sign) {
    return axis * 2 + (sign < 0 ? 1 : 0);
}

int selectFace(const glm::dvec3& r) {
    const double ax = std::abs(r.x), ay = std::abs(r.y), az = std::abs(r.z);
    if (ax >= ay && ax >= az) return faceOf(0, r.x < 0 ? -1 : 1);
    if (ay >= az) return faceOf(1, r.y < 0 ? -1 : 1);
    return faceOf(2, r.z < 0 ? -1 : 1);
}

FaceCoords faceCoords(int face, const glm::dvec3& r) {
    const FaceRow& row = kTable[face];
    return {row.scSign * r[row.scAxis], row.tcSign * r[row.tcAxis], r[row.axis]};
}

FaceST faceST(int face, const glm::dvec3& r) {
    const FaceCoords c = faceCoords(face, r);
    const double m = std::abs(c.ma);
    return {(c.sc / m + 1) / 2, (c.tc / m + 1) / 2};
}

}  // namespace glassay::reference::cubemap
