#pragma once
// Cube map face selection (glspec21 3.8.6, table 3.19; ARB_texture_cube_map): the major axis of
// the direction (rx ry rz) picks one of six faces, whose sc, tc and ma give the face's (s t).
#include <array>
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
const FaceRow& faceRow(int face);
int faceOf(int axis, int sign);

// The face the table selects where one magnitude is strictly largest; ties (which the spec
// leaves to the implementation) go to the first tied axis in x, y, z order.
int selectFace(const glm::dvec3& r);

struct FaceCoords {
    double sc, tc, ma;
};
FaceCoords faceCoords(int face, const glm::dvec3& r);

// s = (sc/|ma| + 1)/2 and t = (tc/|ma| + 1)/2 of 3.8.6.
struct FaceST {
    double s, t;
};
FaceST faceST(int face, const glm::dvec3& r);

}  // namespace glassay::reference::cubemap
