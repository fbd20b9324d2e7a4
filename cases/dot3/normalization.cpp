// Keeping light vectors normalized: interpolated between vertices they shorten. Seven bands, each a
// quad whose left and right vertices carry unit light vectors an angle of 0 to 170 degrees apart.
// Interpolated as the primary color they shorten towards the middle (to cos(angle / 2)); looked up
// in a normalization cube map with the interpolated vector as texture coordinates they stay unit
// length to texel precision. The bottom half shows the vectors (REPLACE), the top half lights a
// normal map with them (DOT3_RGB). Both are checked per pixel against the spec; the shortening and
// the lighting error against the per-pixel normalized vector are measured, plotted and reported,
// not judged.
#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "analysis/dot3/vector_quality.hpp"
#include "cases/dot3/bodies.hpp"
#include "cases/dot3/combine_gl.hpp"
#include "cases/dot3/judge.hpp"
#include "cases/dot3/light_vector_view.hpp"
#include "reference/dot3/cube_map.hpp"
#include "reference/dot3/expectation.hpp"
#include "reference/dot3/normal_map.hpp"
#include "reference/dot3/tangent_space.hpp"

namespace glassay::cases::dot3 {

namespace {

constexpr double kAnglesDeg[] = {0, 30, 60, 90, 120, 150, 170};
constexpr int kBands = 7;
constexpr int kNormalMapSize = 64;
constexpr double kBumpiness = 0.3;
// 32 texels a face: directions about 1.8 degrees apart, each normalized before encoding.
constexpr int kCubeSize = 32;

// The window rectangle of band k in the bottom (vectors) or top (lighting) half.
Span bandSpan(int k, bool top, int w, int h) {
    const int y0 = top ? h / 2 : 0, hh = top ? h - h / 2 : h / 2;
    return {0, y0 + k * hh / kBands, w, (k + 1) * hh / kBands - k * hh / kBands};
}
Span halfSpan(bool top, int w, int h) {
    return top ? Span{0, h / 2, w, h - h / 2} : Span{0, 0, w, h / 2};
}

// Band k's left and right unit vectors: symmetric about +Z, kAnglesDeg[k] apart, turned about Z
// by a different angle per band so that all three channels vary.
std::pair<glm::dvec3, glm::dvec3> bandVectors(int k) {
    const double half = glm::radians(kAnglesDeg[k]) / 2, turn = glm::radians(10.0 + 25.0 * k);
    auto turned = [&](double x, double z) {
        return glm::dvec3(x * std::cos(turn), x * std::sin(turn), z);
    };
    return {turned(-std::sin(half), std::cos(half)), turned(std::sin(half), std::cos(half))};
}

// One quad over the band: the left vertices carry the left vector, the right ones the right
// vector, as the primary color (encoded) and as texture coordinates (s, t, r) for the cube map.
ref::Mesh bandMesh(Span s, int k) {
    const auto [a, b] = bandVectors(k);
    const auto ca = ref::encodeLightColor(a), cb = ref::encodeLightColor(b);
    ref::Mesh m = ref::gridMesh(s.x0, s.y0, s.w, s.h, 1, {ca, cb, ca, cb});
    m.texcoords = {a, b, a, b};
    return m;
}

struct Band {
    bool top = false;
    int k = -1;
};
Band bandAt(int y, int w, int h) {
    for (bool top : {false, true})
        for (int k = 0; k < kBands; ++k) {
            const Span s = bandSpan(k, top, w, h);
            if (y >= s.y0 && y < s.y0 + s.h) return {top, k};
        }
    return {};
}

// The light direction at the center of column x normalized there: what a per-pixel normalized
// vector would be (the quality reference).
glm::dvec3 normalizedAt(int k, int x, int w) {
    const auto [a, b] = bandVectors(k);
    const double t = (x + 0.5) / w;
    return glm::normalize((1 - t) * a + t * b);
}

ref::Stage dot3Of(ref::Argument light, ref::Argument normal) {
    ref::Stage s = replaceStage(ref::Source::PrimaryColor);
    s.rgb = ref::Function::Dot3Rgb;
    s.rgbArgs[0] = light;
    s.rgbArgs[1] = normal;
    return s;
}

gl::Texture bindCubeMap(const gl::Api& gl, int unit, const ref::CubeMap& map) {
    gl::Texture tex(gl);
    gl.ActiveTexture(GL_TEXTURE0 + unit);
    gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Storage first, texels after through TexSubImage2D: the faces are filled the way a
    // streaming application fills them, and the cube map feature's faults (which model bugs
    // of the TexImage2D path) stay out of this family's results.
    for (int f = 0; f < 6; ++f) {
        gl.TexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, rgbaInternalFormat(gl), map.size,
                      map.size, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
        gl.TexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, 0, 0, map.size, map.size, GL_RGBA,
                         GL_UNSIGNED_BYTE, map.faces[f].data.data());
    }
    setNearestClampToEdge(gl, GL_TEXTURE_CUBE_MAP);
    // ES 1.1 has no r wrap mode (OES_texture_cube_map adds none); the face selection of table
    // 3.19 never wraps r anyway.
    if (!gl.es()) gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    gl.Enable(GL_TEXTURE_CUBE_MAP);
    return tex;
}

// The shortening and lighting-error figures of the drawn image.
void addQuality(Verdict& v, const core::Image8& actual, const core::Image8& normals, bool cubeMap,
                int w, int h) {
    reports::Plot lengths{cubeMap ? "Light vector length across each band after the "
                                    "normalization cube map (1 = normalized)"
                                  : "Interpolated light vector length across each band "
                                    "(1 = normalized at every pixel)",
                          "position across the quad (0 = left vertex, 1 = right vertex)",
                          "decoded length",
                          {}};
    reports::Plot middle{
        "Shortening at the middle of a band vs the angle between its vertex "
        "vectors",
        "angle between the vertex vectors (degrees)",
        "1 - length at the middle",
        {{cubeMap ? "normalization cube map (measured)" : "interpolated primary color (measured)",
          {}},
         {"interpolation, exact: 1 - cos(angle / 2)", {}}}};
    const int step = std::max(1, w / 64);
    double minLength = 1e9;
    for (int k = 0; k < kBands; ++k) {
        const Span s = bandSpan(k, false, w, h);
        const auto col = analysis::dot3::columnLengths(actual, 0, w, s.y0, s.y0 + s.h);
        reports::Series series{fmt::format("{:.0f} degrees", kAnglesDeg[k]), {}};
        for (int x = 0; x < w; x += step) series.points.push_back({(x + 0.5) / w, col[x]});
        for (double len : col) minLength = std::min(minLength, len);
        lengths.series.push_back(std::move(series));
        const double mid = col[w / 2];
        middle.series[0].points.push_back({kAnglesDeg[k], 1 - mid});
        middle.series[1].points.push_back(
            {kAnglesDeg[k], 1 - std::cos(glm::radians(kAnglesDeg[k]) / 2)});
        v.metrics[fmt::format("light_vector_mid_length_{:.0f}deg", kAnglesDeg[k])] = mid;
    }
    v.metrics["light_vector_min_length"] = minLength;
    v.plots.push_back(std::move(lengths));
    v.plots.push_back(std::move(middle));

    // The top half against DOT3 of the same normal texel with the vector normalized at the pixel.
    core::ImageF ideal(w, h, 1, 0.f);
    const Span top = halfSpan(true, w, h);
    for (int y = top.y0; y < top.y0 + top.h; ++y) {
        const int k = bandAt(y, w, h).k;
        for (int x = 0; x < w; ++x) {
            const ref::ColorInterval n = texelAt(normals, x, y, top);
            auto byteOf = [](ref::Interval i) { return static_cast<int>(std::lround(i.lo * 255)); };
            const glm::dvec3 normal = ref::decodeVector(byteOf(n[0]), byteOf(n[1]), byteOf(n[2]));
            ideal.at(x, y, 0) = static_cast<float>(
                255.0 * std::clamp(glm::dot(normal, normalizedAt(k, x, w)), 0.0, 1.0));
        }
    }
    const auto e = analysis::dot3::redError(actual, ideal, 0, w, top.y0, top.y0 + top.h);
    v.metrics["lighting_error_mean_ulp"] = e.mean;
    v.metrics["lighting_error_max_ulp"] = e.max;
}

// What the bands draw with. Without the cube map: the primary color is the light vector, the
// normal map is on unit 0. With it: unit 0 looks the light vector up in the cube map, unit 1 holds
// the normal map and only passes stage 0's result on.
struct BandSetup {
    BandSetup(bool cubeMap, int w, int h)
        : cubeMap(cubeMap),
          normals(ref::normalMapFromHeights(ref::bumpyHeights(kNormalMapSize, kNormalMapSize),
                                            kBumpiness)),
          cube(cubeMap ? ref::normalizationCubeMap(kCubeSize) : ref::CubeMap{}),
          top(halfSpan(true, w, h)) {
        for (int half = 0; half < 2; ++half)
            for (int k = 0; k < kBands; ++k)
                meshes[half].push_back(bandMesh(bandSpan(k, half, w, h), k));
        const ref::Source light = cubeMap ? ref::Source::Texture : ref::Source::PrimaryColor;
        const ref::Argument normal =
            cubeMap ? ref::Argument{ref::Source::TextureUnit, ref::Operand::SrcColor, 1}
                    : ref::Argument{ref::Source::Texture};
        chains[0] = {replaceStage(light)};
        chains[1] = {dot3Of({light, ref::Operand::SrcColor}, normal)};
        if (cubeMap)
            for (auto& c : chains) c.push_back(pass);
        coords = cubeMap ? std::vector<UnitCoords>{{true, {}}, {false, top}}
                         : std::vector<UnitCoords>{{false, top}};
    }

    bool cubeMap;
    core::Image8 normals;
    ref::CubeMap cube;
    Span top;
    std::vector<ref::Mesh> meshes[2];  // per half, one per band
    ref::Stage pass = replaceStage(ref::Source::Previous);
    std::vector<ref::Stage> chains[2];  // per half
    std::vector<UnitCoords> coords;
};

core::Image8 renderBands(CaseContext& ctx, const BandSetup& b) {
    const auto& gl = ctx.gl;
    auto t = ctx.phase(Phase::Render);
    windowProjection(gl, ctx.width(), ctx.height());
    gl::Texture cubeTex = b.cubeMap ? bindCubeMap(gl, 0, b.cube) : gl::Texture(gl);
    gl::Texture normalTex = bindTexture(gl, b.cubeMap ? 1 : 0, b.normals);
    if (b.cubeMap) applyStage(gl, 1, b.pass);
    for (int half = 0; half < 2; ++half) {
        applyStage(gl, 0, b.chains[half][0]);
        for (const auto& m : b.meshes[half]) drawMesh(gl, m, b.coords);
    }
    return ctx.readColor();
}

core::ByteBounds bandBounds(const BandSetup& b, int w, int h) {
    std::vector<ref::MeshIndex> located[2];  // each band's mesh over its band
    for (int half = 0; half < 2; ++half)
        for (int k = 0; k < kBands; ++k) {
            const Span s = bandSpan(k, half, w, h);
            located[half].emplace_back(b.meshes[half][k], s.x0, s.y0, s.w, s.h);
        }
    std::vector<Band> bandOfRow;  // bandAt per row, not per pixel
    for (int y = 0; y < h; ++y) bandOfRow.push_back(bandAt(y, w, h));
    const ref::NearestTexels normalTexels(b.normals, b.top, w, h);
    return ref::expectChain(w, h,
                            [&](int x, int y) {
                                ref::PixelSetup p;
                                const Band band = bandOfRow[y];
                                if (band.k < 0) return p;
                                const ref::Mesh& m = b.meshes[band.top][band.k];
                                const auto at = located[band.top][band.k].locate(x, y);
                                if (!at) return p;
                                p.stages = &b.chains[band.top];
                                p.fragment.primary = ref::interpolatedColor(m, *at, false);
                                const ref::ColorInterval n = normalTexels.at(x, y);
                                if (b.cubeMap) {
                                    p.fragment.textures[0] =
                                        ref::cubeNearest(b.cube, ref::interpolatedTexcoord(m, *at));
                                    p.fragment.textures[1] = n;
                                } else {
                                    p.fragment.textures[0] = n;
                                }
                                return p;
                            },
                            {});
}

Judgement bandJudgement(bool cubeMap, int w, int h) {
    Judgement j;
    j.rule = cubeMap
                 ? "light vectors looked up in a normalization cube map (unit 0, NEAREST, the "
                   "interpolated vertex vectors as (s, t, r)) give the texel of the selected face "
                   "(bottom: REPLACE(TEXTURE); top: DOT3_RGB(TEXTURE, TEXTURE1 normal map))"
                 : "smooth-shaded light vectors in the primary color interpolate at pixel centers "
                   "(bottom: REPLACE(PRIMARY_COLOR); top: DOT3_RGB(PRIMARY_COLOR, TEXTURE normal "
                   "map))";
    j.section = cubeMap ? "glspec21 3.8.6 and table 3.19 (face and face coordinates), 3.8.8 "
                          "(NEAREST), 3.8.13 tables 3.23-3.24; ARB_texture_env_crossbar"
                        : "glspec21 3.5.1 equation 3.8; 3.8.13 tables 3.23-3.24";
    j.esSection = cubeMap ? "OES_texture_cube_map (face selection as glspec 3.8.6 table 3.19); "
                            "es_full_spec_1.1 3.7.8 (NEAREST), 3.7.12 tables 3.17-3.18; "
                            "OES_texture_env_crossbar (extension pack, chapter 2)"
                          : "es_full_spec_1.1 3.5.1 equation 3.6; 3.7.12 tables 3.17-3.18";
    j.drawnAt = [w, h](int, int y) {
        const Band b = bandAt(y, w, h);
        return fmt::format("{} half, band {} (vertex vectors {:.0f} degrees apart)",
                           b.top ? "top (DOT3 lighting)" : "bottom (vectors)", b.k,
                           kAnglesDeg[b.k]);
    };
    return j;
}

}  // namespace

Verdict vectorBands(CaseContext& ctx, bool cubeMap) {
    const int w = ctx.width(), h = ctx.height();
    const BandSetup setup(cubeMap, w, h);
    const core::Image8 actual = renderBands(ctx, setup);
    core::ByteBounds bounds;
    {
        auto t = ctx.phase(Phase::Reference);
        bounds = bandBounds(setup, w, h);
    }
    Verdict v = judge(ctx, actual, bounds, bandJudgement(cubeMap, w, h));
    addQuality(v, actual, setup.normals, cubeMap, w, h);
    return v;
}

}  // namespace glassay::cases::dot3
