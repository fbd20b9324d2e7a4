#include "reference/cubemap/fragment_reflect.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <glm/geometric.hpp>

namespace glassay::reference::cubemap {

namespace {

constexpr double kUlp = 2 * kHighpUnit;  // an ULP is at most 2^-23 of the value it rounds

// Higham's gamma_n: a sum of n products in correctly rounded float, in any order (or fused,
// which 4.7.1 also allows), is within gamma_n of the sum of the products' magnitudes.
constexpr double gamma(int n) {
    return n * kHighpUnit / (1 - n * kHighpUnit);
}

// The largest of |a|, |b| per component.
glm::dvec3 maxAbs(const glm::dvec3& a, const glm::dvec3& b) {
    return glm::max(glm::abs(a), glm::abs(b));
}

// The window position of eye point e under `projection` into a width x height viewport, its
// clip w, and the float error of computing it: clip = P e (gamma_4 per row), x/w (2.5 ULP, 4.7.1
// for division), then the viewport's multiply and add (es_spec_3.2 12.5.1).
struct Projected {
    glm::dvec2 window;
    double w, error;
};
Projected project(const glm::dmat4& projection, const glm::dvec3& e, int width, int height) {
    const glm::dvec4 eye(e, 1), clip = projection * eye;
    double rowAbs[4] = {0, 0, 0, 0};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) rowAbs[i] += std::abs(projection[j][i] * eye[j]);
    Projected out{
        {(clip.x / clip.w + 1) * width / 2, (clip.y / clip.w + 1) * height / 2}, clip.w, 0};
    for (int i = 0; i < 2; ++i) {
        const double ndc = clip[i] / clip.w;
        const double ndcError =
            gamma(4) * (rowAbs[i] + std::abs(ndc) * rowAbs[3]) / std::abs(clip.w) +
            2.5 * kUlp * std::abs(ndc);
        out.error = std::max(
            out.error, (ndcError + 2 * kUlp * (std::abs(ndc) + 1)) * std::max(width, height) / 2);
    }
    return out;
}

}  // namespace

double normalizeError() {
    // normalize(x) = x / length(x), length(x) = sqrt(dot(x, x)), sqrt inherited from
    // 1.0 / inversesqrt() (GLSL ES 3.20 8.5, 4.7.1): dot of three positive products (gamma_3,
    // halved by the square root), inversesqrt 2 ULP, 1.0 / b 2.5 ULP, x / b 2.5 ULP, each
    // relative to every component alike, so relative to the unit vector.
    return std::sqrt(1 + gamma(3)) * (1 + 2 * kUlp) * (1 + 2.5 * kUlp) * (1 + 2.5 * kUlp) - 1;
}

// |x/|x| - y/|y|| <= 2 |x - y| / (|x| + |y|) (the Dunkl-Williams inequality of an inner product
// space), so a vector known to within d of x has a direction within 2d / (2|x| - d) of x's.
double directionError(double length, double d) {
    return d < length ? std::min(2 * d / (2 * length - d), 2.0) : 2.0;
}

double reflectBound(const glm::dvec3& p, double dp, const glm::dvec3& n, double dn) {
    const double nE = normalizeError();
    // I: the computed normalize(p), within eu of p/|p|. N'': n'/|n'| of the interpolated n'
    // exactly, within eDir of n/|n|; N': the computed normalize(n'), within nE of N''.
    const double eu = directionError(glm::length(p), dp) + nE;
    const double eDir = directionError(glm::length(n), dn), en = eDir + nE;
    // reflect(I, N) = I - 2 dot(N, I) N (8.5); |I| = |N| = 1 for the exact operands.
    // In I: I -> (Id - 2 N' N'^T) I has norm max(1, 2 |N'|^2 - 1) <= 2 (1 + en)^2 - 1.
    // In N between unit vectors at angle a: 2 |N''N''^T - N N^T| = 2 sin a <= 2 |N'' - N|.
    // From N'' to N': 2 |(N'.I) N' - (N''.I) N''| <= 2 nE (|N'| + 1).
    const double moved = eu * (2 * (1 + en) * (1 + en) - 1) + 2 * eDir + 2 * nE * (2 + nE);
    // Its own rounding, per component for |I| <= 1 + eu, |N| <= 1 + en: dot (gamma_3 of
    // |N||I|, doubled and times |N_i|), k N_i rounded (k = 2 dot exactly, |k N_i| <= 2), then
    // the subtraction (|I_i| + |k N_i| <= 3).
    const double scale = (1 + eu) * (1 + en) * (1 + en);
    const double rounding = (2 * gamma(3) + 2 * kHighpUnit + 3 * kHighpUnit) * scale;
    return moved + std::sqrt(3.0) * rounding;
}

ReflectScene fragmentReflectScene(const SphereMesh& mesh, const glm::dmat4& modelview,
                                  const glm::dmat4& projection, const glm::dmat3& normalMatrix,
                                  double normalScale, int width, int height) {
    std::vector<ReflectVertex> verts;
    verts.reserve(mesh.positions.size());
    ReflectScene out;
    for (size_t k = 0; k < mesh.positions.size(); ++k) {
        // The GL's attributes are floats: the reference starts from the same values.
        const glm::dvec4 object(glm::dvec3(glm::vec3(mesh.positions[k])), 1);
        const glm::dvec3 normal(glm::vec3(mesh.normals[k] * normalScale));
        ReflectVertex v;
        v.position = glm::dvec3(modelview * object);
        v.normal = normalMatrix * normal;
        // modelview * vec4(p, 1): gamma_4 of each row's magnitudes; normalMatrix * n: gamma_3.
        for (int i = 0; i < 3; ++i) {
            double pAbs = 0, nAbs = 0;
            for (int j = 0; j < 4; ++j) pAbs += std::abs(modelview[j][i] * object[j]);
            for (int j = 0; j < 3; ++j) nAbs += std::abs(normalMatrix[j][i] * normal[j]);
            v.positionError[i] = gamma(4) * pAbs;
            v.normalError[i] = gamma(3) * nAbs;
        }
        const Projected q = project(projection, v.position, width, height);
        v.window = q.window, v.w = q.w;
        out.windowError = std::max(out.windowError, q.error);
        verts.push_back(v);
    }
    const glm::dvec3 center(modelview * glm::dvec4(0, 0, 0, 1));
    for (auto t : mesh.triangles) {
        // Wound outward (the mesh is convex about its centre), a triangle faces the eye exactly
        // when its window image is counter-clockwise: then its front faces tile the silhouette.
        const glm::dvec3 e0 = verts[t[0]].position, e1 = verts[t[1]].position,
                         e2 = verts[t[2]].position;
        if (glm::dot(glm::cross(e1 - e0, e2 - e0), (e0 + e1 + e2) / 3.0 - center) < 0)
            std::swap(t[1], t[2]);
        const glm::dvec2 a = verts[t[0]].window, b = verts[t[1]].window, c = verts[t[2]].window;
        const double area2 = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        if (!(area2 > 0)) continue;
        out.triangles.push_back({verts[t[0]], verts[t[1]], verts[t[2]]});
        out.drawn.push_back(t);
    }
    return out;
}

FragmentReflectPixels expectFragmentReflect(int width, int height, const ReflectScene& scene,
                                            int baseSize, SamplePrecision precision) {
    precision.positionQuantum += scene.windowError;
    // The position varying drives coverage; the normal is a second attribute of the same
    // triangles, interpolated with the same weights and w.
    std::vector<CubeTriangle> positions;
    std::vector<TriangleSetup> normals;
    std::vector<std::pair<glm::dvec3, glm::dvec3>> vertexErrors;  // max over the vertices
    positions.reserve(scene.triangles.size());
    for (const ReflectTriangle& t : scene.triangles) {
        CubeTriangle p, n;
        glm::dvec3 pe(0), ne(0);
        for (int k = 0; k < 3; ++k) {
            p.v[k] = {t[k].window, t[k].position, t[k].w};
            n.v[k] = {t[k].window, t[k].normal, t[k].w};
            pe = maxAbs(pe, t[k].positionError), ne = maxAbs(ne, t[k].normalError);
        }
        positions.push_back(p);
        normals.push_back(interpolationSetup(n, width, height, precision));
        vertexErrors.push_back({pe, ne});
    }
    const SamplePrecision& pr = precision;
    auto sampleOf = [&](int index, const TriangleSetup& s, const glm::dvec3& w) {
        // Both varyings at the pixel centre and their bounds: the interpolation's (snapping,
        // 1 part in 10^5; perspective-correct) plus the vertex shader's, which interpolation (a
        // convex combination) does not enlarge.
        const CubeSample p = sampleAt(s, pr, w);
        const CubeSample n = sampleAt(normals[size_t(index)], pr, w);
        const auto& [pe, ne] = vertexErrors[size_t(index)];
        const glm::dvec3 r = glm::reflect(glm::normalize(p.direction), glm::normalize(n.direction));
        const double bound = reflectBound(p.direction, glm::length(p.eps + pe), n.direction,
                                          glm::length(n.eps + ne));
        return CubeSample{r, glm::dvec3(bound)};
    };
    FragmentReflectPixels out;
    out.pixels = expectPixels(width, height, positions, baseSize, precision, sampleOf);
    std::vector<double> bounds;
    for (size_t k = 0; k < out.pixels.pixels.size(); ++k) {
        const PixelExpect& px = out.pixels.pixels[k];
        if (!px.covered) continue;
        bounds.push_back(out.pixels.computed[k].eps.x);
        const AllowedView allowed = out.pixels.allowed(px);
        bool several = allowed.count() > 1;
        for (const TexelRange& r : allowed.faces)
            several = several || r.iMin != r.iMax || r.jMin != r.jMax;
        out.ambiguous += several ? 1 : 0;
    }
    if (!bounds.empty()) {
        std::nth_element(bounds.begin(), bounds.begin() + bounds.size() / 2, bounds.end());
        out.medianBound = bounds[bounds.size() / 2];
        out.maxBound = *std::max_element(bounds.begin(), bounds.end());
    }
    return out;
}

}  // namespace glassay::reference::cubemap
