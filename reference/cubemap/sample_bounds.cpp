#include "reference/cubemap/sample_bounds.hpp"

#include <algorithm>
#include <cmath>

#include "reference/cubemap/face_selection.hpp"

namespace glassay::reference::cubemap {

namespace {

struct Interval {
    double lo, hi;
};

// q = sc / |ma| over sc in [sc - e, sc + e] and |ma| in [m.lo, m.hi] (m.lo > 0): the extremes lie
// at the corners. The division itself adds `relative` of |q| + 1 (s = (q + 1) / 2 is computed
// from it, so its absolute error matters).
Interval quotient(double sc, double e, Interval m, double relative) {
    const double c[4] = {(sc - e) / m.lo, (sc - e) / m.hi, (sc + e) / m.lo, (sc + e) / m.hi};
    Interval q{*std::min_element(c, c + 4), *std::max_element(c, c + 4)};
    q.lo -= relative * (std::abs(q.lo) + 1);
    q.hi += relative * (std::abs(q.hi) + 1);
    return q;
}

// NEAREST with CLAMP_TO_EDGE: i = floor(s * size) clamped to [0, size - 1].
int texelIndex(double q, int size) {
    const double u = (q + 1) / 2 * size;
    if (!(u > 0)) return 0;  // also catches -inf
    if (u >= size) return size - 1;
    return static_cast<int>(std::floor(u));
}

}  // namespace

FaceSTRanges faceSTRanges(const glm::dvec3& r, const glm::dvec3& eps, double relative) {
    // The smallest value the largest magnitude can take.
    double floorOfMax = 0;
    for (int a = 0; a < 3; ++a) floorOfMax = std::max(floorOfMax, std::abs(r[a]) - eps[a]);
    FaceSTRanges out;
    for (int face = 0; face < kFaceCount; ++face) {
        const FaceRow& row = faceRow(face);
        const double ma = row.sign * r[row.axis];  // positive when the sign matches
        const double e = eps[row.axis];
        if (ma + e < floorOfMax || ma + e <= 0) continue;  // never the major axis, or wrong sign
        const Interval m{std::max(ma - e, 1e-300), ma + e};
        const FaceCoords c = faceCoords(face, r);
        const Interval qs = quotient(c.sc, eps[row.scAxis], m, relative);
        const Interval qt = quotient(c.tc, eps[row.tcAxis], m, relative);
        out.faces[out.count++] = {face, (qs.lo + 1) / 2, (qs.hi + 1) / 2, (qt.lo + 1) / 2,
                                  (qt.hi + 1) / 2};
    }
    return out;
}

AllowedSamples allowedSamples(const glm::dvec3& r, const glm::dvec3& eps, int size,
                              double relative) {
    const FaceSTRanges st = faceSTRanges(r, eps, relative);
    AllowedSamples out;
    for (int k = 0; k < st.count; ++k) {
        const FaceSTRange& f = st.faces[k];
        out.faces[out.count++] = {f.face, texelIndex(2 * f.sLo - 1, size),
                                  texelIndex(2 * f.sHi - 1, size), texelIndex(2 * f.tLo - 1, size),
                                  texelIndex(2 * f.tHi - 1, size)};
    }
    return out;
}

}  // namespace glassay::reference::cubemap
