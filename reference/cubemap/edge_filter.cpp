#include "reference/cubemap/edge_filter.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "reference/cubemap/face_selection.hpp"
#include "reference/cubemap/sample_bounds.hpp"

namespace glassay::reference::cubemap {

namespace {

// One bit per cube feature direction: axis a with sign s is bit 2a + (s < 0).
int featureBit(int axis, int sign) {
    return 1 << (2 * axis + (sign < 0 ? 1 : 0));
}

// Zone masks in a fixed order (faces, then edges, then corners) -> colors 60 apart in at least
// one channel, far beyond the one unit the readback may move them.
Rgba8 zoneColor(int mask) {
    static const std::array<int, 64> index = [] {
        std::array<int, 64> idx{};
        idx.fill(-1);
        int n = 0;
        for (int bits = 1; bits <= 3; ++bits)
            for (int m = 1; m < 64; ++m) {
                bool valid = __builtin_popcount(unsigned(m)) == bits;
                for (int a = 0; a < 3; ++a) valid = valid && ((m >> (2 * a)) & 3) != 3;
                if (valid) idx[m] = n++;
            }
        return idx;
    }();
    const int k = std::max(0, index[mask & 63]);
    return {std::uint8_t(20 + 60 * (k % 4)), std::uint8_t(20 + 60 * ((k / 4) % 4)),
            std::uint8_t(20 + 60 * (k / 16)), 255};
}

// The candidate sample positions of one axis: the ends and every texel center (integer u) in
// between. The bilinear weights are affine between texel centers, so a channel's extremes over
// a box of positions lie at these grid points. A pixel's box spans a fraction of a texel: a few
// points, kept on the stack (this runs for every pixel); boxes wider than 14 texels do not occur.
struct GridPoints {
    std::array<double, 16> p;  // the first n are set; not zeroed, it is made per pixel
    int n = 0;
};
// int(std::floor(x)) for the small sample positions here: std::floor is a libm call on the
// x86-64 baseline (no SSE4.1), and this runs a dozen times per pixel.
int floorInt(double x) {
    const int t = static_cast<int>(x);  // toward zero
    return t > x ? t - 1 : t;
}

GridPoints gridPoints(double lo, double hi) {
    GridPoints g;
    g.p[g.n++] = lo;
    for (double k = floorInt(lo) + 1; k < hi && g.n < 15; ++k) g.p[g.n++] = k;
    g.p[g.n++] = hi;
    return g;
}

struct Range {
    double lo, hi;
};

// u = s * size - 1/2 over [sLo, sHi] after the wrap mode's clamp of s (glspec21 3.8.7), widened
// by `slack` but never past where that clamp stops it.
Range sampleRange(double sLo, double sHi, CubeWrap wrap, int size, double slack) {
    double lo = -1e9, hi = 1e9;  // the clamp's range of s
    const double h = 0.5 / size;
    if (wrap == CubeWrap::Clamp) lo = 0, hi = 1;
    if (wrap == CubeWrap::ClampToEdge) lo = h, hi = 1 - h;
    if (wrap == CubeWrap::ClampToBorder) lo = -h, hi = 1 + h;
    auto u = [&](double s) { return s * size - 0.5; };
    return {std::max(u(std::clamp(sLo, lo, hi)) - slack, u(lo)),
            std::min(u(std::clamp(sHi, lo, hi)) + slack, u(hi))};
}

// The texel index i wraps to, or -1 for the border (glspec21 3.8.8).
int wrapIndex(int i, CubeWrap wrap, int size) {
    switch (wrap) {
        case CubeWrap::Repeat:
            return ((i % size) + size) % size;
        case CubeWrap::MirroredRepeat:
            if (i < 0) i = -1 - i;
            if (i >= size) i = 2 * size - 1 - i;
            return std::clamp(i, 0, size - 1);
        case CubeWrap::ClampToEdge:
            return std::clamp(i, 0, size - 1);
        case CubeWrap::Clamp:
        case CubeWrap::ClampToBorder:
            return i < 0 || i >= size ? -1 : i;
    }
    return -1;
}

// The bilinear blend, with fractions (a, b) inside the cell, of its texels t = (i0, j0),
// (i0 + 1, j0), (i0, j0 + 1), (i0 + 1, j0 + 1) (glspec21 3.8.8, LINEAR).
using Texels = std::array<std::array<double, 4>, 4>;
std::array<double, 4> bilinear(double a, double b, const Texels& t) {
    std::array<double, 4> out{};
    for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di) {
            const double w = (di ? a : 1 - a) * (dj ? b : 1 - b);
            const std::array<double, 4>& texel = t[dj * 2 + di];
            for (int c = 0; c < 4; ++c) out[c] += w * texel[c];
        }
    return out;
}

// The extremes of the bilinear blend over the box u x v of sample positions, with the texels
// fetch(i, j) gives. A pixel's box spans a fraction of a texel, so its grid points mostly share
// one cell: the cell's four texels are fetched once for as long as the points stay in it. The
// extremes are kept in locals so that min and max compile to minsd/maxsd, not branches.
template <class Fetch>
ColorInterval blendRange(Range u, Range v, Fetch fetch) {
    const GridPoints gu = gridPoints(u.lo, u.hi), gv = gridPoints(v.lo, v.hi);
    Texels t{};
    int ti = 0, tj = 0;
    auto load = [&](int i0, int j0) {
        t = {fetch(i0, j0), fetch(i0 + 1, j0), fetch(i0, j0 + 1), fetch(i0 + 1, j0 + 1)};
        ti = i0, tj = j0;
    };
    std::array<double, 4> lo{}, hi{};
    for (int a = 0; a < gu.n; ++a) {
        const double pu = gu.p[a];
        const int i0 = floorInt(pu);
        for (int b = 0; b < gv.n; ++b) {
            const double pv = gv.p[b];
            const int j0 = floorInt(pv);
            const bool first = a == 0 && b == 0;
            if (first || i0 != ti || j0 != tj) load(i0, j0);
            const std::array<double, 4> value = bilinear(pu - i0, pv - j0, t);
            if (first) {
                lo = hi = value;
                continue;
            }
            for (int c = 0; c < 4; ++c) {
                lo[c] = std::min(lo[c], value[c]);
                hi[c] = std::max(hi[c], value[c]);
            }
        }
    }
    ColorInterval out;
    out.lo = lo, out.hi = hi, out.empty = false;
    return out;
}

// Texel (i, j) of `face`, or for one index beyond the face the neighbouring face's texel that
// holds the direction of its center.
Rgba8 seamlessTexel(const CubeImages& img, int face, int i, int j) {
    const int n = img.size;
    if (i >= 0 && i < n && j >= 0 && j < n) return img.at(face, i, j);
    const FaceRow& row = faceRow(face);
    glm::dvec3 r(0);
    r[row.axis] = row.sign;
    r[row.scAxis] = row.scSign * (2 * (i + 0.5) / n - 1);
    r[row.tcAxis] = row.tcSign * (2 * (j + 0.5) / n - 1);
    const int g = selectFace(r);
    const FaceST st = faceST(g, r);
    return img.at(g, std::clamp(int(std::floor(st.s * n)), 0, n - 1),
                  std::clamp(int(std::floor(st.t * n)), 0, n - 1));
}

// One face a pixel's direction may select and the range of its LINEAR sample position (u, v)
// there, in texels.
struct FaceSamples {
    int face;
    Range u, v;
};
struct PixelFaceSamples {
    int count = 0;
    std::array<FaceSamples, 6> faces;  // the first `count` are set; made per pixel
    const FaceSamples* begin() const { return faces.data(); }
    const FaceSamples* end() const { return faces.data() + count; }
};

// Every face a direction within px.eps of px.direction can select, with its sample ranges under
// `wrap`'s clamp on a face `size` texels wide.
PixelFaceSamples faceSamples(const CubeSample& px, CubeWrap wrap, int size, double relative,
                             double weightSlack) {
    const FaceSTRanges st = faceSTRanges(px.direction, px.eps, relative);
    PixelFaceSamples out;
    for (int k = 0; k < st.count; ++k) {
        const FaceSTRange& f = st.faces[k];
        out.faces[out.count++] = {f.face, sampleRange(f.sLo, f.sHi, wrap, size, weightSlack),
                                  sampleRange(f.tLo, f.tHi, wrap, size, weightSlack)};
    }
    return out;
}

}  // namespace

const char* wrapName(CubeWrap w) {
    switch (w) {
        case CubeWrap::ClampToEdge:
            return "CLAMP_TO_EDGE";
        case CubeWrap::Repeat:
            return "REPEAT";
        case CubeWrap::Clamp:
            return "CLAMP";
        case CubeWrap::MirroredRepeat:
            return "MIRRORED_REPEAT";
        case CubeWrap::ClampToBorder:
            return "CLAMP_TO_BORDER";
    }
    return "?";
}

CubeImages rampCube(int size) {
    CubeImages img;
    img.size = size;
    for (int f = 0; f < kFaceCount; ++f)
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i)
                img.texels[f].push_back({std::uint8_t(20 + 210 * i / (size - 1)),
                                         std::uint8_t(20 + 210 * j / (size - 1)),
                                         std::uint8_t(20 + 40 * f), 255});
    return img;
}

int zoneOf(int face, int i, int j, int size) {
    i = std::clamp(i, 0, size - 1), j = std::clamp(j, 0, size - 1);
    const FaceRow& row = faceRow(face);
    // s = 0 is sc = -|ma|: the edge toward r[scAxis] of sign -scSign (table 3.19).
    int mask = featureBit(row.axis, row.sign);
    if (i < kSeamBand) mask |= featureBit(row.scAxis, -row.scSign);
    if (i >= size - kSeamBand) mask |= featureBit(row.scAxis, row.scSign);
    if (j < kSeamBand) mask |= featureBit(row.tcAxis, -row.tcSign);
    if (j >= size - kSeamBand) mask |= featureBit(row.tcAxis, row.tcSign);
    return mask;
}

CubeImages zoneCube(int size) {
    CubeImages img;
    img.size = size;
    for (int f = 0; f < kFaceCount; ++f)
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i)
                img.texels[f].push_back(zoneColor(zoneOf(f, i, j, size)));
    return img;
}

void ColorInterval::join(const ColorInterval& o) {
    if (o.empty) return;
    for (int c = 0; c < 4; ++c) {
        lo[c] = empty ? o.lo[c] : std::min(lo[c], o.lo[c]);
        hi[c] = empty ? o.hi[c] : std::max(hi[c], o.hi[c]);
    }
    empty = false;
}

FaceTexels::FaceTexels(const CubeImages& img, bool seamless, CubeWrap wrap, const Rgba8& border)
    : img_(&img), seamless_(seamless), wrap_(wrap), border_(border) {
    const int side = img.size + 2 * kPad;
    table_.resize(size_t(kFaceCount) * side * side);
    for (int f = 0; f < kFaceCount; ++f)
        for (int j = -kPad; j < img.size + kPad; ++j)
            for (int i = -kPad; i < img.size + kPad; ++i) {
                const Rgba8 t = texel(f, i, j);
                table_[(size_t(f) * side + size_t(j + kPad)) * side + size_t(i + kPad)] = {
                    double(t[0]), double(t[1]), double(t[2]), double(t[3])};
            }
}

FaceTexels FaceTexels::wrapped(const CubeImages& img, CubeWrap wrap, const Rgba8& border) {
    return FaceTexels(img, false, wrap, border);
}

FaceTexels FaceTexels::seamless(const CubeImages& img) {
    return FaceTexels(img, true, CubeWrap::ClampToBorder, {});
}

Rgba8 FaceTexels::texel(int face, int i, int j) const {
    if (seamless_) return seamlessTexel(*img_, face, i, j);
    i = wrapIndex(i, wrap_, img_->size), j = wrapIndex(j, wrap_, img_->size);
    return i < 0 || j < 0 ? border_ : img_->at(face, i, j);
}

ColorInterval linearWithoutSeamless(const FaceTexels& texels, CubeWrap wrap, const CubeSample& px,
                                    double relative, double weightSlack) {
    ColorInterval out;
    for (const FaceSamples& f : faceSamples(px, wrap, texels.size(), relative, weightSlack))
        out.join(blendRange(f.u, f.v, [&](int i, int j) { return texels.at(f.face, i, j); }));
    return out;
}

ColorInterval linearWithoutSeamless(const CubeImages& img, CubeWrap wrap, const Rgba8& border,
                                    const CubeSample& px, double relative, double weightSlack) {
    return linearWithoutSeamless(FaceTexels::wrapped(img, wrap, border), wrap, px, relative,
                                 weightSlack);
}

ColorInterval linearSeamlessExact(const FaceTexels& texels, const CubeSample& px, double relative,
                                  double weightSlack) {
    const int n = texels.size();
    ColorInterval out;
    // Seamless LINEAR first applies CLAMP_TO_BORDER (ARB_seamless_cube_map).
    for (const FaceSamples& f :
         faceSamples(px, CubeWrap::ClampToBorder, n, relative, weightSlack)) {
        const Range &u = f.u, &v = f.v;
        const bool outU = floorInt(u.lo) < 0 || floorInt(u.hi) + 1 >= n;
        const bool outV = floorInt(v.lo) < 0 || floorInt(v.hi) + 1 >= n;
        if (outU && outV) return {};  // a corner: the fourth texel is the implementation's
        out.join(blendRange(u, v, [&](int i, int j) { return texels.at(f.face, i, j); }));
    }
    return out;
}

ColorInterval linearSeamlessExact(const CubeImages& img, const CubeSample& px, double relative,
                                  double weightSlack) {
    return linearSeamlessExact(FaceTexels::seamless(img), px, relative, weightSlack);
}

SeamlessExpect linearSeamless(const CubeImages& zones, const CubeSample& px, double relative,
                              double weightSlack) {
    const int n = zones.size;
    SeamlessExpect out;
    std::uint64_t seen = 0;  // one bit per zone mask (zoneOf gives 6 bits)
    int anyFace = -1, anyI = 0, anyJ = 0;
    // Seamless LINEAR first applies CLAMP_TO_BORDER (ARB_seamless_cube_map).
    for (const FaceSamples& f :
         faceSamples(px, CubeWrap::ClampToBorder, n, relative, weightSlack)) {
        const Range &u = f.u, &v = f.v;
        for (int i = floorInt(u.lo); i <= floorInt(u.hi) + 1; ++i)
            for (int j = floorInt(v.lo); j <= floorInt(v.hi) + 1; ++j) {
                // A texel beyond the edge comes from the neighbouring face, at the same place
                // along the shared edge: it lies in the zone of the edge texel it adjoins.
                seen |= std::uint64_t(1) << zoneOf(f.face, i, j, n);
                anyFace = f.face, anyI = i, anyJ = j;
                const bool outI = i < 0 || i >= n, outJ = j < 0 || j >= n;
                out.crossesEdge = out.crossesEdge || outI || outJ;
                out.crossesCorner = out.crossesCorner || (outI && outJ);
            }
    }
    if (std::popcount(seen) == 1) {
        out.checked = true;
        out.color = zones.at(anyFace, std::clamp(anyI, 0, n - 1), std::clamp(anyJ, 0, n - 1));
    }
    return out;
}

}  // namespace glassay::reference::cubemap
