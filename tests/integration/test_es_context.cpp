// The backends in-process: OpenGL ES 1.1 contexts through EGL, their entry points and the
// harness framebuffer, and OSMesa's refusal.
#include <gtest/gtest.h>

#include "harness/backend/backend.hpp"
#include "harness/gl/info.hpp"
#include "harness/gl/objects.hpp"

namespace glassay {
namespace {

struct Loaded {
    std::unique_ptr<backend::Backend> backend;
    std::unique_ptr<backend::Context> context;
    gl::Api api;
    gl::Info info;
};

Loaded loadEs() {
    Loaded l;
    l.backend = backend::openEgl(std::nullopt);
    l.context = l.backend->createContext(ClientApi::Gles1);
    l.api.load(l.context->loader(), l.context->loaderData(), ClientApi::Gles1);
    l.info = gl::queryInfo(l.api);
    return l;
}

TEST(EsContext, EglMakesAnEsCmContextWithItsOwnEntryPoints) {
    const Loaded l = loadEs();
    EXPECT_EQ(l.info.api, ClientApi::Gles1);
    EXPECT_EQ(l.info.versionString.rfind("OpenGL ES-CM 1.1", 0), 0u) << l.info.versionString;
    EXPECT_EQ(l.info.versionText(), "OpenGL ES 1.1");
    EXPECT_FALSE(l.info.compatibilityProfile);
    EXPECT_TRUE(l.info.glslVersion.empty());
    // ES 1.1's own calls resolve; desktop's ES-only fields stay null on a desktop context.
    EXPECT_NE(l.api.Orthof, nullptr);
    EXPECT_NE(l.api.TexEnvx, nullptr);
    EXPECT_NE(l.api.GenFramebuffers, nullptr);
    EXPECT_EQ(l.api.GetError(), static_cast<GLenum>(GL_NO_ERROR));  // queryInfo left none
    EXPECT_TRUE(l.info.limits.contains("MAX_TEXTURE_UNITS"));
    EXPECT_FALSE(l.info.limits.contains("MAX_TEXTURE_IMAGE_UNITS"));  // not an ES 1.1 query
}

TEST(EsContext, TheHarnessFramebufferIsCompleteWithEightStencilBits) {
    const Loaded l = loadEs();
    ASSERT_TRUE(l.info.has("GL_OES_packed_depth_stencil"));
    gl::CaseFramebuffer fbo(l.api, 64, 32);
    ASSERT_EQ(fbo.status(), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
    fbo.bind();
    GLint stencil = 0, depth = 0;
    l.api.GetIntegerv(GL_STENCIL_BITS, &stencil);
    l.api.GetIntegerv(GL_DEPTH_BITS, &depth);
    EXPECT_EQ(stencil, 8);
    EXPECT_EQ(depth, 24);
    EXPECT_EQ(l.api.GetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(EsContext, OsmesaSaysEsIsNotAvailableOnThisBackend) {
    auto osmesa = backend::openOsmesa();
    try {
        osmesa->createContext(ClientApi::Gles1);
        FAIL() << "OSMesa made an ES context";
    } catch (const backend::ApiUnavailable& e) {
        EXPECT_NE(std::string(e.what()).find("not available on this backend"), std::string::npos);
    }
    EXPECT_NE(osmesa->createContext(ClientApi::Gl), nullptr);
}

}  // namespace
}  // namespace glassay
