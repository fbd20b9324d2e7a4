#include "reference/cubemap/face_selection.hpp"

#include <cmath>

namespace glassay::reference::cubemap {

namespace {

constexpr std::array<std::string_view, kFaceCount> kNames = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};

}  // namespace

std::string_view faceName(int face) {
    return face >= 0 && face < kFaceCount ? kNames[face] : std::string_view("none");
}

FaceST faceST(int face, const glm::dvec3& r) {
    const FaceCoords c = faceCoords(face, r);
    const double m = std::abs(c.ma);
    return {(c.sc / m + 1) / 2, (c.tc / m + 1) / 2};
}

}  // namespace glassay::reference::cubemap
