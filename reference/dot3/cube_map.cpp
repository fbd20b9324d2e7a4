#include "reference/dot3/cube_map.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

#include "reference/dot3/normal_map.hpp"
#include "reference/dot3/raster.hpp"

namespace glassay::reference::dot3 {

namespace {

// Table 3.19: for each face, the major axis and the sc and tc each as a signed component.
struct FaceAxes {
    int major;
    double majorSign;
    int sAxis;
    double sSign;
    int tAxis;
    double tSign;
};
constexpr FaceAxes kFaces[6] = {
    {0, +1, 2, -1, 1, -1},  // +X: sc = -rz, tc = -ry
    {0, -1, 2, +1, 1, -1},  // -X: sc = +rz, tc = -ry
    {1, +1, 0, +1, 2, +1},  // +Y: sc = +rx, tc = +rz
    {1, -1, 0, +1, 2, -1},  // -Y: sc = +rx, tc = -rz
    {2, +1, 0, +1, 1, -1},  // +Z: sc = +rx, tc = -ry
    {2, -1, 0, -1, 1, -1},  // -Z: sc = -rx, tc = -ry
};

double minAbs(Interval v) {
    return (v.lo <= 0 && v.hi >= 0) ? 0.0 : std::min(std::abs(v.lo), std::abs(v.hi));
}
double maxAbs(Interval v) {
    return std::max(std::abs(v.lo), std::abs(v.hi));
}

// The range of (sign * x / |m| + 1) / 2 over the box, x and m independent, m of one sign: x / m
// is monotone in each for the other fixed, so the corners bound it.
Interval faceCoordinate(Interval x, double sign, Interval m) {
    Interval r{1e300, -1e300};
    for (double xv : {x.lo, x.hi})
        for (double mv : {m.lo, m.hi}) {
            const double v = (sign * xv / std::abs(mv) + 1.0) * 0.5;
            r = {std::min(r.lo, v), std::max(r.hi, v)};
        }
    return r;
}

}  // namespace

glm::dvec3 cubeDirection(int face, double s, double t) {
    const FaceAxes& f = kFaces[face];
    glm::dvec3 d(0.0);
    d[f.major] = f.majorSign;
    d[f.sAxis] = f.sSign * (2.0 * s - 1.0);
    d[f.tAxis] = f.tSign * (2.0 * t - 1.0);
    return d;
}

CubeMap normalizationCubeMap(int size) {
    CubeMap m;
    m.size = size;
    for (int face = 0; face < 6; ++face) {
        core::Image8 img(size, size, 4, 255);
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                const glm::dvec3 d =
                    glm::normalize(cubeDirection(face, (i + 0.5) / size, (j + 0.5) / size));
                for (int c = 0; c < 3; ++c) img.at(i, j, c) = encodeSigned(d[c]);
            }
        m.faces[face] = std::move(img);
    }
    return m;
}

ColorInterval cubeNearest(const CubeMap& map, const std::array<Interval, 3>& r) {
    ColorInterval out{};
    bool any = false;
    for (int face = 0; face < 6; ++face) {
        const FaceAxes& f = kFaces[face];
        const Interval m = r[f.major];
        // Selectable: the major component may have this sign and a magnitude no smaller than
        // either other component's.
        if (f.majorSign > 0 ? m.hi <= 0 : m.lo >= 0) continue;
        if (maxAbs(m) < minAbs(r[(f.major + 1) % 3]) || maxAbs(m) < minAbs(r[(f.major + 2) % 3]))
            continue;
        // Restricted to the sign of this face; never zero where this face can win (the box
        // holds no zero vector).
        const Interval ms = f.majorSign > 0 ? Interval{std::max(m.lo, 1e-12), m.hi}
                                            : Interval{m.lo, std::min(m.hi, -1e-12)};
        const Interval s = faceCoordinate(r[f.sAxis], f.sSign, ms),
                       t = faceCoordinate(r[f.tAxis], f.tSign, ms);
        const TexelRange rt = nearestTexelRange(t, map.size), rs = nearestTexelRange(s, map.size);
        for (int ty = rt.lo; ty <= rt.hi; ++ty)
            for (int tx = rs.lo; tx <= rs.hi; ++tx)
                for (int c = 0; c < 4; ++c) {
                    const Interval v = Interval::byte(map.faces[face].at(tx, ty, c));
                    out[c] = any ? hull(out[c], v) : v;
                    if (c == 3) any = true;
                }
    }
    if (!any) throw std::invalid_argument("no cube map face can be selected");
    return out;
}

}  // namespace glassay::reference::dot3
