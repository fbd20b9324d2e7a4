// The shader-only APIs in-process: OpenGL ES 3 and core-profile contexts, GLSL programs built or
// refused with their log, and the stencil read back both ways on each.
#include <gtest/gtest.h>

#include "harness/backend/backend.hpp"
#include "harness/case.hpp"
#include "harness/gl/info.hpp"
#include "harness/gl/objects.hpp"
#include "harness/gl/program.hpp"

namespace glassay {
namespace {

struct Loaded {
    std::unique_ptr<backend::Backend> backend;
    std::unique_ptr<backend::Context> context;
    gl::Api api;
    gl::Info info;
};

Loaded load(bool egl, ClientApi api) {
    Loaded l;
    l.backend = egl ? backend::openEgl(std::nullopt) : backend::openOsmesa();
    l.context = l.backend->createContext(api);
    l.api.load(l.context->loader(), l.context->loaderData(), api);
    l.info = gl::queryInfo(l.api);
    return l;
}

struct Where {
    bool egl;
    ClientApi api;
};

class ShaderContexts : public ::testing::TestWithParam<Where> {};

std::string header(ClientApi api) {
    return api == ClientApi::Gles3 ? "#version 300 es\nprecision highp float;\n"
                                   : "#version 330 core\n";
}

TEST_P(ShaderContexts, MakeTheApiAskedFor) {
    const Loaded l = load(GetParam().egl, GetParam().api);
    EXPECT_EQ(l.info.api, GetParam().api);
    EXPECT_FALSE(l.info.glslVersion.empty());
    if (GetParam().api == ClientApi::Gles3) {
        EXPECT_GE(l.info.version, (gl::Version{3, 0})) << l.info.versionString;
        EXPECT_EQ(l.info.versionString.rfind("OpenGL ES 3", 0), 0u) << l.info.versionString;
    } else {
        EXPECT_GE(l.info.version, (gl::Version{3, 3})) << l.info.versionString;
        EXPECT_FALSE(l.info.compatibilityProfile);
    }
    EXPECT_FALSE(l.info.limits.contains("MAX_TEXTURE_UNITS"));  // fixed function only
    EXPECT_TRUE(l.info.precisions.contains("fragment.mediump_float"));
    EXPECT_EQ(l.api.GetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_P(ShaderContexts, AnInvalidShaderComesBackWithItsStageAndLog) {
    const Loaded l = load(GetParam().egl, GetParam().api);
    const std::string h = header(GetParam().api);
    const gl::ProgramBuild bad = gl::buildProgram(
        l.api, h + "in vec2 p;\nvoid main() { gl_Position = vec4(p, 0.0, 1.0); }\n",
        h + "out vec4 c;\nvoid main() { c = undeclared; }\n", {"p"});
    EXPECT_FALSE(bad);
    EXPECT_EQ(bad.failedStage, "fragment shader");
    EXPECT_NE(bad.log.find("undeclared"), std::string::npos) << bad.log;
}

// Stencil values 0..255 in 16x16 tiles written through scissored clears; both readbacks must
// return them, and the colour method must leave the program and stencil state as they were.
TEST_P(ShaderContexts, StencilReadsTheSameThroughColourAndReadPixels) {
    const Loaded l = load(GetParam().egl, GetParam().api);
    gl::CaseFramebuffer fbo(l.api, 256, 16);
    ASSERT_EQ(fbo.status(), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
    fbo.bind();
    l.api.Viewport(0, 0, 256, 16);
    l.api.Enable(GL_SCISSOR_TEST);
    for (int v = 0; v < 256; v += 1) {
        l.api.Scissor(v, 0, 1, 16);
        l.api.ClearStencil(v);
        l.api.Clear(GL_STENCIL_BUFFER_BIT);
    }
    l.api.Disable(GL_SCISSOR_TEST);
    l.api.StencilFuncSeparate(GL_BACK, GL_GREATER, 7, 0x0F);
    CaseContext ctx(l.api, l.info, 256, 16, "", "", ImagePolicy::None);
    ASSERT_TRUE(ctx.readsStencilPixels()) << "Mesa's ES 3 exposes NV_read_stencil";
    const core::Image8 direct = ctx.readStencilPixels();
    const core::Image8 colour = ctx.readStencilThroughColor();
    for (int x = 0; x < 256; ++x) {
        EXPECT_EQ(direct.data[static_cast<std::size_t>(x)], x);
        EXPECT_EQ(colour.data[static_cast<std::size_t>(x)], x);
    }
    GLint backFunc = 0, backRef = 0, program = -1;
    l.api.GetIntegerv(GL_STENCIL_BACK_FUNC, &backFunc);
    l.api.GetIntegerv(GL_STENCIL_BACK_REF, &backRef);
    l.api.GetIntegerv(GL_CURRENT_PROGRAM, &program);
    EXPECT_EQ(backFunc, GL_GREATER);
    EXPECT_EQ(backRef, 7);
    EXPECT_EQ(program, 0);
    EXPECT_EQ(l.api.GetError(), static_cast<GLenum>(GL_NO_ERROR));
}

INSTANTIATE_TEST_SUITE_P(Apis, ShaderContexts,
                         ::testing::Values(Where{true, ClientApi::Gles3},
                                           Where{true, ClientApi::GlCore},
                                           Where{false, ClientApi::GlCore}),
                         [](const auto& info) {
                             return std::string(info.param.egl ? "egl_" : "osmesa_") +
                                    std::string(toString(info.param.api));
                         });

}  // namespace
}  // namespace glassay
