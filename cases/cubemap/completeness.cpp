// A cube map that is not cube complete (faces of different sizes or internal formats) or, under a
// mipmap filter, not mipmap cube complete, samples as if texture mapping were disabled: every
// fragment keeps its primary color (glspec21 3.8.10, Effects of Completeness on Texture
// Application). Unlike 2D, this holds for cube maps whatever the filter.
#include <cstdlib>
#include <vector>

#include <fmt/format.h>

#include "cases/all_cases.hpp"
#include "cases/cubemap/coded_cube.hpp"
#include "harness/gl/objects.hpp"
#include "reference/cubemap/explicit_scene.hpp"

namespace glassay::cases {

namespace {

namespace rc = reference::cubemap;

const std::vector<Requirement> kCubeMaps = {{{1, 3}, {}}, {{1, 0}, {"GL_ARB_texture_cube_map"}}};
constexpr int kSize = 16;
// A primary color that is no texel code (red 201 lies between codes): where it reads back, the
// texture was not applied. RGBA8 reads it back exactly, or one unit off (harmless-readback-ulp).
constexpr std::uint8_t kPrimary[4] = {201, 103, 55, 255};

enum class Breakage { FaceSize, FaceFormat, MipLevel };

Verdict incompleteCube(CaseContext& ctx, Breakage breakage) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    gl::Texture tex(gl);
    rc::ExplicitScene scene;
    std::string what;
    {
        auto t = ctx.phase(Phase::Setup);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
        const int levels = breakage == Breakage::MipLevel ? 5 : 1;
        cubemap::uploadCodedCube(gl, kSize, levels);
        std::vector<std::uint8_t> texels(kSize * kSize * 4, 0x80);
        switch (breakage) {
            case Breakage::FaceSize:
                gl.TexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, GL_RGBA8, kSize / 2, kSize / 2, 0,
                              GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
                what = fmt::format("level 0 of -Y is {0}x{0}, the other faces {1}x{1}", kSize / 2,
                                   kSize);
                break;
            case Breakage::FaceFormat:
                gl.TexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_RGB8, kSize, kSize, 0, GL_RGBA,
                              GL_UNSIGNED_BYTE, texels.data());
                what = "level 0 of -Z has internal format RGB8, the other faces RGBA8";
                break;
            case Breakage::MipLevel:
                // Level 2 of +Z twice its size: that face alone is not mipmap complete.
                gl.TexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 2, GL_RGBA8, kSize / 2, kSize / 2, 0,
                              GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
                what = fmt::format(
                    "level 2 of +Z is {0}x{0} where a mipmap needs {1}x{1}, with "
                    "NEAREST_MIPMAP_NEAREST",
                    kSize / 2, kSize / 4);
                break;
        }
        cubemap::setUpCodedDrawing(gl, w, h);
        gl.Color4ub(kPrimary[0], kPrimary[1], kPrimary[2], kPrimary[3]);
        rc::addExplicitPanel(scene, 0, 0, w, h, 0);
        // Keep the levels as uploaded: drawExplicitTriangles sets BASE = MAX = 0, which would
        // hide a broken level 2.
        for (auto& tri : scene.triangles) tri.level = -1;
    }
    {
        auto t = ctx.phase(Phase::Render);
        gl.Begin(GL_TRIANGLES);
        for (const auto& tri : scene.triangles)
            for (const auto& v : tri.v) {
                gl.TexCoord3f(float(v.coord.x), float(v.coord.y), float(v.coord.z));
                gl.Vertex2f(float(v.window.x), float(v.window.y));
            }
        gl.End();
    }
    const core::Image8 actual = ctx.readColor();
    std::size_t textured = 0;
    int fx = -1, fy = -1;
    core::Image8 error(w, h, 3, 0);
    {
        auto t = ctx.phase(Phase::Analysis);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                bool same = true;
                for (int c = 0; c < 4; ++c)
                    same = same && std::abs(actual.at(x, y, c) - kPrimary[c]) <= 1;
                if (same) continue;
                if (textured++ == 0) fx = x, fy = y;
                for (int c = 0; c < 3; ++c) error.at(x, y, c) = 255;
            }
    }
    ctx.savePng("actual", actual);
    ctx.savePng("error", error);
    Verdict v = textured == 0
                    ? Verdict::pass(fmt::format(
                          "{}: all {} pixels keep the primary color, as with texturing disabled",
                          what, actual.pixelCount()))
                    : Verdict::fail(fmt::format(
                          "{} of {} pixels do not keep the primary color (first at {},{}: RGBA "
                          "{},{},{},{}) although {}: a texture that is not {}cube complete must "
                          "act as if texture mapping were disabled; glspec21 3.8.10",
                          textured, actual.pixelCount(), fx, fy, actual.at(fx, fy, 0),
                          actual.at(fx, fy, 1), actual.at(fx, fy, 2), actual.at(fx, fy, 3), what,
                          breakage == Breakage::MipLevel ? "mipmap " : ""));
    v.metrics["textured_pixels"] = double(textured);
    return v;
}

}  // namespace

void addCubemapCompleteness(Registry& r) {
    r.add({"cubemap.completeness.face_size_mismatch",
           "A face whose base level differs in size makes the cube map incomplete: texturing "
           "acts as disabled",
           kCubeMaps},
          [](CaseContext& ctx) { return incompleteCube(ctx, Breakage::FaceSize); });
    r.add({"cubemap.completeness.face_format_mismatch",
           "A face whose base level has another internal format makes the cube map incomplete",
           kCubeMaps},
          [](CaseContext& ctx) { return incompleteCube(ctx, Breakage::FaceFormat); });
    r.add({"cubemap.completeness.face_mip_level_wrong_size",
           "Under a mipmap filter, one face's wrongly sized level makes the cube map mipmap "
           "incomplete",
           kCubeMaps},
          [](CaseContext& ctx) { return incompleteCube(ctx, Breakage::MipLevel); });
}

}  // namespace glassay::cases
