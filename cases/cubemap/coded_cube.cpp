#include "cases/cubemap/coded_cube.hpp"

#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "analysis/cubemap/cube_samples.hpp"
#include "cases/common/portable.hpp"
#include "cases/cubemap/es_arrays.hpp"
#include "reference/cubemap/face_selection.hpp"
#include "reference/cubemap/texel_code.hpp"

namespace glassay::cases::cubemap {

namespace rc = reference::cubemap;

GLint rgbaFormat(const gl::Api& gl) {
    return gl.es() ? GL_RGBA : GL_RGBA8;
}

void uploadCodedCube(const gl::Api& gl, int size, int levels) {
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    std::vector<std::uint8_t> texels;
    for (int face = 0; face < rc::kFaceCount; ++face) {
        for (int level = 0; level < levels; ++level) {
            const int n = std::max(1, size >> level);
            texels.assign(static_cast<size_t>(n) * n * 4, 0);
            // Row j of the image is t index j (glspec21 3.6.4, 3.8.1: the first row is t = 0).
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    const auto c = rc::encodeTexel({face, level, i, j});
                    std::copy(c.begin(), c.end(), texels.begin() + (size_t(j) * n + i) * 4);
                }
            gl.TexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, level, rgbaFormat(gl), n, n, 0,
                          GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
        }
    }
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER,
                     levels > 1 ? GL_NEAREST_MIPMAP_NEAREST : GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    // ES 3 has both (es_spec_3.2 table 21.10): without MAX_LEVEL a partial chain is incomplete.
    if (gl.es() && !gl.shaderOnly()) return;
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, levels - 1);
}

void uploadCoded2D(const gl::Api& gl, int size, int label) {
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    std::vector<std::uint8_t> texels(static_cast<size_t>(size) * size * 4);
    for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
            const auto c = rc::encodeTexel({label, 0, i, j});
            std::copy(c.begin(), c.end(), texels.begin() + (size_t(j) * size + i) * 4);
        }
    gl.TexImage2D(GL_TEXTURE_2D, 0, rgbaFormat(gl), size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                  texels.data());
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

void setUpCodedDrawing(const gl::Api& gl, int width, int height) {
    gl.Disable(GL_DITHER);
    if (gl.shaderOnly()) {  // no fixed function: the GLSL program draws in window pixels
        gl.Viewport(0, 0, width, height);
        return;
    }
    gl.Color4ub(0, 0, 0, 0);
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadIdentity();
    ortho(gl, 0, float(width), 0, float(height), -1, 1);
    gl.MatrixMode(GL_MODELVIEW);
    gl.LoadIdentity();
    gl.Viewport(0, 0, width, height);
    gl.Enable(GL_TEXTURE_CUBE_MAP);
}

void drawExplicitTriangles(const gl::Api& gl, std::span<const rc::CubeTriangle> triangles) {
    size_t k = 0;
    while (k < triangles.size()) {
        const int level = triangles[k].level;
        if (!gl.es()) {
            gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BASE_LEVEL, level);
            gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, level);
        }
        const size_t first = k;
        while (k < triangles.size() && triangles[k].level == level) ++k;
        drawCubeTriangles(gl, triangles.subspan(first, k - first));
    }
}

void drawCubeTriangles(const gl::Api& gl, std::span<const rc::CubeTriangle> triangles) {
    if (gl.es()) {
        TriangleArrays a;
        for (const auto& tri : triangles)
            for (const auto& v : tri.v) {
                a.position.insert(a.position.end(), {float(v.window.x), float(v.window.y)});
                a.texCoord.insert(a.texCoord.end(),
                                  {float(v.coord.x), float(v.coord.y), float(v.coord.z)});
            }
        drawTriangleArrays(gl, a);
        return;
    }
    gl.Begin(GL_TRIANGLES);
    for (const auto& tri : triangles)
        for (const auto& v : tri.v) {
            gl.TexCoord3f(float(v.coord.x), float(v.coord.y), float(v.coord.z));
            gl.Vertex2f(float(v.window.x), float(v.window.y));
        }
    gl.End();
}

rc::SamplePrecision queryPrecision(const gl::Api& gl) {
    GLint bits = 0;
    gl.GetIntegerv(GL_SUBPIXEL_BITS, &bits);
    rc::SamplePrecision p;
    p.positionQuantum = 1.0 / double(1 << std::clamp(bits, 0, 16));
    return p;
}

analysis::cubemap::CubeRuleText cubeRuleText(ClientApi api) {
    if (!shaderOnly(api)) return {};
    const bool es = api == ClientApi::Gles3;
    const char* spec = es ? "es_spec_3.2" : "glspec46.core";
    const char* table = es ? "table 8.20" : "table 8.19";
    analysis::cubemap::CubeRuleText t;
    t.faceTable = fmt::format("{} 8.13 {}", spec, table);
    t.texelRule = fmt::format(
        "s = (sc/|ma| + 1)/2, t = (tc/|ma| + 1)/2 of {} 8.13 {}, NEAREST texel of 8.14.2", spec,
        table);
    t.levelRule = fmt::format("{} 8.14.1, 8.14.3", spec);
    // A shader's texture() on an incomplete texture returns (0,0,0,1), never "disabled".
    t.noTexel = fmt::format(
        "the fragment shader's texture() returned no texel, as for a texture that is not "
        "complete; {} 8.17, 11.1.3.5",
        spec);
    t.notATexel = fmt::format("NEAREST returns one texel unchanged, {} 8.14.2 and 11.1.3.5", spec);
    t.tieRule = fmt::format("{} 8.13", spec);
    return t;
}

Verdict judgeCubeDrawing(CaseContext& ctx, const rc::PixelExpectations& expected,
                         const std::map<int, glm::dvec3>& tieGroups, const std::string& levelRule,
                         const std::string& what) {
    const core::Image8 actual = ctx.readColor();
    const analysis::cubemap::CubeRuleText rules = cubeRuleText(ctx.api());
    analysis::cubemap::CubeSampleCheck check;
    analysis::cubemap::TieRule ties;
    {
        auto t = ctx.phase(Phase::Analysis);
        check = analysis::cubemap::checkCubeSamples(actual, expected, levelRule, rules);
        ties = analysis::cubemap::observeTieRule(check, tieGroups, rules);
    }
    ctx.savePng("actual", actual);
    ctx.savePng("decoded_faces", check.decodedFaces);
    ctx.savePng("expected_faces", check.expectedFaces);
    ctx.savePng("error", check.errorMap);

    std::vector<std::string> problems = check.problems;
    problems.insert(problems.end(), ties.problems.begin(), ties.problems.end());
    Verdict v = problems.empty()
                    ? Verdict::pass(fmt::format(
                          "{}: all {} pixels sampled a face and texel that {} allows ({} "
                          "within the tie bound)",
                          what, check.checked,
                          shaderOnly(ctx.api()) ? rules.faceTable : "table 3.19", check.ties))
                    : Verdict::fail(fmt::format("{}", fmt::join(problems, "\n")));
    v.metrics["checked_pixels"] = double(check.checked);
    v.metrics["error_pixels"] = double(check.errors);
    v.metrics["tie_pixels"] = double(check.ties);
    v.metrics["distinct_texels"] = double(check.distinctTexels);
    if (!tieGroups.empty()) {
        v.info["tie_rule"] = ties.summary;
        // The spec leaves ties to the implementation (glspec21 3.8.6): the report's table of
        // implementation choices shows this per driver.
        if (!ties.perKind.empty())
            v.info["choice.cube_tie_rule"] = fmt::format("{} ({})", ties.perKind, ties.summary);
        for (const auto& [k, face] : ties.perDirection) v.info[k] = face;
    }
    return v;
}

}  // namespace glassay::cases::cubemap
