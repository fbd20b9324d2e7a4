// The API dimension: what an id says about its API, and how rows reach several APIs.
#include <gtest/gtest.h>

#include <vector>

#include "harness/gl/client_api.hpp"
#include "harness/registry.hpp"

namespace glassay {
namespace {

TEST(ClientApi, DesktopIdsHaveNoPrefixAndEsIdsTheirApisName) {
    EXPECT_EQ(idPrefix(ClientApi::Gl), "");
    EXPECT_EQ(idPrefix(ClientApi::Gles1), "gles1.");
    EXPECT_EQ(clientApiOfId("cubemap.explicit.faces_16"), ClientApi::Gl);
    EXPECT_EQ(clientApiOfId("gles1.cubemap.explicit.faces_16"), ClientApi::Gles1);
    EXPECT_EQ(idWithoutApi("gles1.cubemap.explicit.faces_16"), "cubemap.explicit.faces_16");
    EXPECT_EQ(idWithoutApi("cubemap.explicit.faces_16"), "cubemap.explicit.faces_16");
    EXPECT_EQ(idPrefix(ClientApi::Gles3), "gles3.");
    EXPECT_EQ(idPrefix(ClientApi::GlCore), "glcore.");
    EXPECT_EQ(clientApiOfId("glcore.stencil.zpass.basic"), ClientApi::GlCore);
    EXPECT_EQ(idWithoutApi("gles3.cubemap.sampler.faces"), "cubemap.sampler.faces");
}

TEST(ClientApi, EsAndShaderOnlyAreTwoDifferentQuestions) {
    EXPECT_FALSE(isEs(ClientApi::Gl));
    EXPECT_TRUE(isEs(ClientApi::Gles1));
    EXPECT_TRUE(isEs(ClientApi::Gles3));
    EXPECT_FALSE(isEs(ClientApi::GlCore));
    EXPECT_FALSE(shaderOnly(ClientApi::Gl));
    EXPECT_FALSE(shaderOnly(ClientApi::Gles1));
    EXPECT_TRUE(shaderOnly(ClientApi::Gles3));
    EXPECT_TRUE(shaderOnly(ClientApi::GlCore));
    EXPECT_EQ(specName(ClientApi::Gles3), "OpenGL ES");
    EXPECT_EQ(specName(ClientApi::GlCore), "OpenGL");
}

TEST(ClientApi, NamesRoundTripAndUnknownOnesAreNone) {
    for (ClientApi a : kClientApis) EXPECT_EQ(clientApiFromString(toString(a)), a);
    EXPECT_FALSE(clientApiFromString("gles2"));
    EXPECT_FALSE(clientApiFromString(""));
    EXPECT_EQ(knownClientApis(), "gl, gles1, gles3, glcore");
}

struct TwoApiRow {
    const char* name;
    std::string id() const { return std::string("stencil.rows.") + name; }
    std::string description() const { return "a row on both APIs"; }
    Requirements requirements() const { return requirements(ClientApi::Gl); }
    std::vector<ClientApi> apis() const { return {ClientApi::Gl, ClientApi::Gles1}; }
    Requirements requirements(ClientApi api) const {
        return api == ClientApi::Gl ? glVersion(1, 4) : extension("GL_OES_stencil_wrap");
    }
};

struct DesktopRow {
    std::string id() const { return "stencil.rows.desktop"; }
    std::string description() const { return "a row of desktop GL"; }
    Requirements requirements() const { return {}; }
};

TEST(ClientApi, AMultiApiRowIsRegisteredOncePerApiWithItsOwnRequirements) {
    Registry r;
    constexpr TwoApiRow kRows[] = {{"a"}, {"b"}};
    addRows(r, kRows, [](CaseContext&, const TwoApiRow&) { return Verdict::pass(); });
    constexpr DesktopRow kDesktop[] = {{}};
    addRows(r, kDesktop, [](CaseContext&, const DesktopRow&) { return Verdict::pass(); });
    std::vector<std::string> ids;
    for (const Case& c : r.all()) ids.push_back(c.info.id);
    EXPECT_EQ(ids,
              (std::vector<std::string>{"stencil.rows.a", "gles1.stencil.rows.a", "stencil.rows.b",
                                        "gles1.stencil.rows.b", "stencil.rows.desktop"}));
    const Case* es = r.find("gles1.stencil.rows.a");
    ASSERT_NE(es, nullptr);
    EXPECT_EQ(es->info.api, ClientApi::Gles1);
    EXPECT_EQ(es->feature(), "stencil");
    EXPECT_EQ(es->info.requiresAnyOf, extension("GL_OES_stencil_wrap"));
    EXPECT_EQ(r.find("stencil.rows.a")->info.requiresAnyOf, glVersion(1, 4));
}

TEST(ClientApi, SelectionByApiKeepsRegistryOrder) {
    Registry r;
    constexpr TwoApiRow kRows[] = {{"a"}, {"b"}};
    addRows(r, kRows, [](CaseContext&, const TwoApiRow&) { return Verdict::pass(); });
    const std::vector<ClientApi> es = {ClientApi::Gles1};
    std::vector<std::string> ids;
    for (const Case* c : r.select({}, es)) ids.push_back(c->info.id);
    EXPECT_EQ(ids, (std::vector<std::string>{"gles1.stencil.rows.a", "gles1.stencil.rows.b"}));
    const std::vector<std::string> glob = {"*.rows.b"};
    EXPECT_EQ(r.select(glob).size(), 2u);  // both APIs' b
}

TEST(ClientApi, AnIdWhosePrefixContradictsItsApiIsAGlassayBug) {
    Registry r;
    auto pass = [](CaseContext&) { return Verdict::pass(); };
    EXPECT_THROW(r.add({"gles1.stencil.a.b", "d", {}, ClientApi::Gl}, pass), std::logic_error);
    EXPECT_THROW(r.add({"stencil.a.b", "d", {}, ClientApi::Gles1}, pass), std::logic_error);
    EXPECT_THROW(r.add({"gles1.texture.a.b", "d", {}, ClientApi::Gles1}, pass), std::logic_error);
    EXPECT_NO_THROW(r.add({"gles1.stencil.a.b", "d", {}, ClientApi::Gles1}, pass));
}

}  // namespace
}  // namespace glassay
