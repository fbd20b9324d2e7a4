#include "reference/cubemap/sample_bounds.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "reference/cubemap/face_selection.hpp"

namespace glassay::reference::cubemap {

namespace {

struct Interval {
    double lo, hi;
};

// q = sc / |ma| over sc in [sc - e, sc + e] and |ma| in [m.lo, m.hi] (m.lo > 0): the extremes lie
// at the corners. Division is monotonic, so where m.lo <= m.hi the smallest is sc - e over the
// larger |ma| when sc - e >= 0 (else over the smaller), the largest likewise: two divisions of
// four, on every pixel. The division itself adds `relative` of |q| + 1 (s = (q + 1) / 2 is
// computed from it, so its absolute error matters).
Interval quotient(double sc, double e, Interval m, double relative) {
    const double lo = sc - e, hi = sc + e;
    Interval q;
    if (m.lo <= m.hi) {
        q = {lo / (lo >= 0 ? m.hi : m.lo), hi / (hi >= 0 ? m.lo : m.hi)};
    } else {  // |ma| + e below the 1e-300 floor of m.lo
        const double c[4] = {lo / m.lo, lo / m.hi, hi / m.lo, hi / m.hi};
        q = {*std::min_element(c, c + 4), *std::max_element(c, c + 4)};
    }
    q.lo -= relative * (std::abs(q.lo) + 1);
    q.hi += relative * (std::abs(q.hi) + 1);
    return q;
}

// NEAREST with CLAMP_TO_EDGE: i = floor(s * size) clamped to [0, size - 1].
int texelIndex(double q, int size) {
    const double u = (q + 1) / 2 * size;
    if (!(u > 0)) return 0;  // also catches -inf
    if (u >= size) return size - 1;
    return static_cast<int>(u);  // u > 0: truncation is floor, without a libm call
}

}  // namespace

FaceSTRanges faceSTRanges(const glm::dvec3& rv, const glm::dvec3& epsv, double relative) {
    // Components by runtime axis through pointers: glm's operator[] is a switch, per pixel.
    const double* r = glm::value_ptr(rv);
    const double* eps = glm::value_ptr(epsv);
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
        const double sc = row.scSign * r[row.scAxis], tc = row.tcSign * r[row.tcAxis];
        const Interval qs = quotient(sc, eps[row.scAxis], m, relative);
        const Interval qt = quotient(tc, eps[row.tcAxis], m, relative);
        out.faces[out.count++] = {face, (qs.lo + 1) / 2, (qs.hi + 1) / 2, (qt.lo + 1) / 2,
                                  (qt.hi + 1) / 2};
    }
    return out;
}

namespace {

template <class Add>
int forEachAllowed(const glm::dvec3& r, const glm::dvec3& eps, int size, double relative, Add add) {
    const FaceSTRanges st = faceSTRanges(r, eps, relative);
    for (int k = 0; k < st.count; ++k) {
        const FaceSTRange& f = st.faces[k];
        auto index = [&](double st) { return std::int16_t(texelIndex(2 * st - 1, size)); };
        add(TexelRange{std::int16_t(f.face), index(f.sLo), index(f.sHi), index(f.tLo),
                       index(f.tHi)});
    }
    return st.count;
}

}  // namespace

AllowedSamples allowedSamples(const glm::dvec3& r, const glm::dvec3& eps, int size,
                              double relative) {
    AllowedSamples out;
    forEachAllowed(r, eps, size, relative,
                   [&](const TexelRange& t) { out.faces[out.count++] = t; });
    return out;
}

int appendAllowedSamples(const glm::dvec3& r, const glm::dvec3& eps, int size, double relative,
                         std::vector<TexelRange>& out) {
    return forEachAllowed(r, eps, size, relative, [&](const TexelRange& t) { out.push_back(t); });
}

}  // namespace glassay::reference::cubemap
