#include "cases/cubemap/edge_filter_scene.hpp"

#include <fmt/format.h>

#include "cases/cubemap/coded_cube.hpp"
#include "cases/cubemap/glsl_cube.hpp"
#include "harness/reference_memo.hpp"
#include "reference/cubemap/explicit_scene.hpp"
#include "reference/cubemap/face_selection.hpp"

namespace glassay::cases::cubemap {

namespace {

namespace rc = reference::cubemap;

GLint glWrap(rc::CubeWrap w) {
    switch (w) {
        case rc::CubeWrap::ClampToEdge:
            return GL_CLAMP_TO_EDGE;
        case rc::CubeWrap::Repeat:
            return GL_REPEAT;
        case rc::CubeWrap::Clamp:
            return GL_CLAMP;
        case rc::CubeWrap::MirroredRepeat:
            return GL_MIRRORED_REPEAT;
        case rc::CubeWrap::ClampToBorder:
            return GL_CLAMP_TO_BORDER;
    }
    return GL_REPEAT;
}

void uploadCube(const gl::Api& gl, const rc::CubeImages& img, rc::CubeWrap wrap,
                const rc::Rgba8& border) {
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int f = 0; f < rc::kFaceCount; ++f)
        gl.TexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, rgbaFormat(gl), img.size, img.size, 0,
                      GL_RGBA, GL_UNSIGNED_BYTE, img.texels[f].data());
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, glWrap(wrap));
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, glWrap(wrap));
    // ES 1.1 has neither TEXTURE_WRAP_R nor a border color (es_full_spec_1.1 table 3.13).
    if (gl.es()) return;
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, glWrap(wrap));
    const GLfloat color[4] = {border[0] / 255.f, border[1] / 255.f, border[2] / 255.f,
                              border[3] / 255.f};
    gl.TexParameterfv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BORDER_COLOR, color);
}

// The seven cases draw the same scene: the worker's memo keeps what it expects for the next one.
std::shared_ptr<const rc::PixelExpectations> expectScene(CaseContext& ctx,
                                                         const rc::ExplicitScene& scene,
                                                         const rc::SamplePrecision& precision) {
    const MemoKey key = MemoKey("cubemap.expectPixels")
                            .add(ctx.width())
                            .add(ctx.height())
                            .add(scene.triangles)
                            .add(kEdgeFaceSize)
                            .add(precision);
    return ctx.memo().get(
        key,
        [&] {
            return rc::expectPixels(ctx.width(), ctx.height(), scene.triangles, kEdgeFaceSize,
                                    precision);
        },
        [](const rc::PixelExpectations& e) {
            return e.pixels.size() * sizeof(e.pixels[0]) + e.ranges.size() * sizeof(e.ranges[0]) +
                   e.setups.size() * sizeof(e.setups[0]);
        });
}

}  // namespace

std::shared_ptr<const rc::PixelExpectations> drawEdgeScene(CaseContext& ctx, const gl::Texture& tex,
                                                           const rc::CubeImages& img,
                                                           rc::CubeWrap wrap, Seamless seamless,
                                                           const gl::Program* program,
                                                           rc::SamplePrecision& precision) {
    const auto& gl = ctx.gl;
    {
        auto t = ctx.phase(Phase::Setup);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
        uploadCube(gl, img, wrap, rc::kRampBorder);
        setUpCodedDrawing(gl, ctx.width(), ctx.height());
        if (seamless == Seamless::Enable) gl.Enable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
        // ARB_seamless_cubemap_per_texture: the same token as a texture parameter.
        if (seamless == Seamless::PerTexture)
            gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_CUBE_MAP_SEAMLESS, GL_TRUE);
    }
    rc::ExplicitScene scene;
    rc::addExplicitPanel(scene, 0, 0, ctx.width(), ctx.height(), 0);
    precision = queryPrecision(gl);
    {
        auto t = ctx.phase(Phase::Render);
        if (program)
            drawGlslCubeTriangles(ctx, *program, scene.triangles);
        else
            drawExplicitTriangles(gl, scene.triangles);
    }
    auto t = ctx.phase(Phase::Reference);
    return expectScene(ctx, scene, precision);
}

std::string rgbaAt(const core::Image8& img, int x, int y) {
    return fmt::format("{},{},{},{}", img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2),
                       img.at(x, y, 3));
}

std::string intervalText(const rc::ColorInterval& c) {
    std::string s;
    for (int k = 0; k < 4; ++k)
        s += fmt::format("{}{} {:.1f}..{:.1f}", k ? ", " : "", "RGBA"[k], c.lo[k], c.hi[k]);
    return s;
}

}  // namespace glassay::cases::cubemap
