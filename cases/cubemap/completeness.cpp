// A cube map that is not cube complete (faces of different sizes or internal formats) or, under a
// mipmap filter, not mipmap cube complete, samples as if texture mapping were disabled: every
// fragment keeps its primary color (glspec21 3.8.10, Effects of Completeness on Texture
// Application). Unlike 2D, this holds for cube maps whatever the filter.
#include <cstdlib>
#include <vector>

#include <fmt/format.h>

#include "cases/cubemap/coded_cube.hpp"
#include "cases/cubemap/requirements.hpp"
#include "harness/gl/objects.hpp"
#include "harness/registry.hpp"
#include "reference/cubemap/explicit_scene.hpp"

namespace glassay::cases::cubemap {

namespace {

namespace rc = reference::cubemap;

constexpr int kSize = 16;
// A primary color that is no texel code (red 201 lies between codes): where it reads back, the
// texture was not applied. RGBA8 reads it back exactly, or one unit off (harmless-readback-ulp).
constexpr std::uint8_t kPrimary[4] = {201, 103, 55, 255};

enum class Breakage { FaceSize, FaceFormat, MipLevel };

// Uploads a coded cube to the bound cube map and breaks it as `breakage` says; returns how, in
// the words of the verdict.
std::string uploadBrokenCube(const gl::Api& gl, Breakage breakage) {
    const int levels = breakage == Breakage::MipLevel ? 5 : 1;
    uploadCodedCube(gl, kSize, levels);
    std::vector<std::uint8_t> texels(kSize * kSize * 4, 0x80);
    switch (breakage) {
        case Breakage::FaceSize:
            gl.TexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, rgbaFormat(gl), kSize / 2, kSize / 2,
                          0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
            return fmt::format("level 0 of -Y is {0}x{0}, the other faces {1}x{1}", kSize / 2,
                               kSize);
        case Breakage::FaceFormat:
            // ES 1.1 has base formats only, internalformat equal to format (es_full_spec_1.1
            // 3.7.1): RGB there.
            if (gl.es()) {
                gl.TexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_RGB, kSize, kSize, 0, GL_RGB,
                              GL_UNSIGNED_BYTE, texels.data());
                return "level 0 of -Z has internal format RGB, the other faces RGBA";
            }
            gl.TexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_RGB8, kSize, kSize, 0, GL_RGBA,
                          GL_UNSIGNED_BYTE, texels.data());
            return "level 0 of -Z has internal format RGB8, the other faces RGBA8";
        case Breakage::MipLevel:
            break;
    }
    // Level 2 of +Z twice its size: that face alone is not mipmap complete.
    gl.TexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 2, rgbaFormat(gl), kSize / 2, kSize / 2, 0,
                  GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
    return fmt::format(
        "level 2 of +Z is {0}x{0} where a mipmap needs {1}x{1}, with NEAREST_MIPMAP_NEAREST",
        kSize / 2, kSize / 4);
}

// The pixels that do not keep the primary color, the first of them and an error image of them.
struct Textured {
    std::size_t count = 0;
    int firstX = -1, firstY = -1;
    core::Image8 error;
};

Textured findTextured(const core::Image8& actual) {
    Textured t{0, -1, -1, core::Image8(actual.width, actual.height, 3, 0)};
    for (int y = 0; y < actual.height; ++y)
        for (int x = 0; x < actual.width; ++x) {
            bool same = true;
            for (int c = 0; c < 4; ++c)
                same = same && std::abs(actual.at(x, y, c) - kPrimary[c]) <= 1;
            if (same) continue;
            if (t.count++ == 0) t.firstX = x, t.firstY = y;
            for (int c = 0; c < 3; ++c) t.error.at(x, y, c) = 255;
        }
    return t;
}

Verdict judge(const core::Image8& actual, const Textured& t, const std::string& what,
              Breakage breakage, bool es) {
    const int fx = t.firstX, fy = t.firstY;
    Verdict v = t.count == 0
                    ? Verdict::pass(fmt::format(
                          "{}: all {} pixels keep the primary color, as with texturing disabled",
                          what, actual.pixelCount()))
                    : Verdict::fail(fmt::format(
                          "{} of {} pixels do not keep the primary color (first at {},{}: RGBA "
                          "{},{},{},{}) although {}: a texture that is not {}cube complete must "
                          "act as if texture mapping were disabled; {}",
                          t.count, actual.pixelCount(), fx, fy, actual.at(fx, fy, 0),
                          actual.at(fx, fy, 1), actual.at(fx, fy, 2), actual.at(fx, fy, 3), what,
                          breakage == Breakage::MipLevel ? "mipmap " : "",
                          es ? "OES_texture_cube_map, 3.8.1 (cube complete) and 3.8.5 (mipmap "
                               "cube complete)"
                             : "glspec21 3.8.10"));
    v.metrics["textured_pixels"] = double(t.count);
    return v;
}

// Binds `tex` and fills it broken as `breakage` says, then sets up one panel of explicit (s t r)
// over the framebuffer in the primary color; returns how the cube is broken.
std::string setUpBrokenCube(CaseContext& ctx, const gl::Texture& tex, Breakage breakage,
                            rc::ExplicitScene& scene) {
    const auto& gl = ctx.gl;
    auto t = ctx.phase(Phase::Setup);
    gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
    std::string what = uploadBrokenCube(gl, breakage);
    setUpCodedDrawing(gl, ctx.width(), ctx.height());
    gl.Color4ub(kPrimary[0], kPrimary[1], kPrimary[2], kPrimary[3]);
    rc::addExplicitPanel(scene, 0, 0, ctx.width(), ctx.height(), 0);
    // Keep the levels as uploaded: drawExplicitTriangles sets BASE = MAX = 0, which would hide a
    // broken level 2.
    for (auto& tri : scene.triangles) tri.level = -1;
    return what;
}

Verdict incompleteCube(CaseContext& ctx, Breakage breakage) {
    gl::Texture tex(ctx.gl);
    rc::ExplicitScene scene;
    const std::string what = setUpBrokenCube(ctx, tex, breakage, scene);
    {
        auto t = ctx.phase(Phase::Render);
        drawCubeTriangles(ctx.gl, scene.triangles);
    }
    const core::Image8 actual = ctx.readColor();
    Textured textured;
    {
        auto t = ctx.phase(Phase::Analysis);
        textured = findTextured(actual);
    }
    ctx.savePng("actual", actual);
    ctx.savePng("error", textured.error);
    return judge(actual, textured, what, breakage, ctx.gl.es());
}

struct CompletenessCase {
    const char* name;
    const char* what;
    Breakage breakage;

    std::string id() const { return std::string("cubemap.completeness.") + name; }
    std::string description() const { return what; }
    Requirements requirements() const { return cubeMaps(); }
    // Cube completeness on ES 1.1: OES_texture_cube_map, 3.8.1 and 3.8.5 (mipmap cube complete).
    std::vector<ClientApi> apis() const { return apisOf(true); }
    Requirements requirements(ClientApi a) const {
        return a == ClientApi::Gl ? requirements() : esCubeMaps();
    }
};

constexpr CompletenessCase kCompleteness[] = {
    {"face_size_mismatch",
     "A face whose base level differs in size makes the cube map incomplete: texturing acts as "
     "disabled",
     Breakage::FaceSize},
    {"face_format_mismatch",
     "A face whose base level has another internal format makes the cube map incomplete",
     Breakage::FaceFormat},
    {"face_mip_level_wrong_size",
     "Under a mipmap filter, one face's wrongly sized level makes the cube map mipmap incomplete",
     Breakage::MipLevel},
};

}  // namespace

void addCompleteness(Registry& r) {
    addRows(r, kCompleteness, [](CaseContext& ctx, const CompletenessCase& row) {
        return incompleteCube(ctx, row.breakage);
    });
}

}  // namespace glassay::cases::cubemap
