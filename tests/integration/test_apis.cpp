// --api end to end: unknown names, an API the backend cannot make, and runs split by API.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "glassay_process.hpp"

namespace glassay::testing {
namespace {

std::size_t countLines(const std::string& text, const std::string& part) {
    std::size_t n = 0;
    for (std::size_t at = 0; (at = text.find(part, at)) != std::string::npos; at += part.size())
        ++n;
    return n;
}

TEST(Apis, AnUnknownApiNameExits2WithTheKnownNames) {
    for (const char* command : {"run", "list", "info", "bench"}) {
        const Finished f = runGlassay({command, "--api", "gl,gles9"});
        EXPECT_EQ(f.exitCode, 2) << command;
        EXPECT_EQ(f.err, "glassay: --api gles9: unknown API (known: gl, gles1, gles3, glcore)\n")
            << command;
    }
}

// OSMesa makes desktop contexts of both profiles and no ES ones: by default a run takes gl and
// glcore, and describes the ES APIs as unavailable.
TEST(Apis, OsmesaRunsTheDesktopApisUnlessAsked) {
    const auto j = runForResults("apis-osmesa-default", {"--filter", "*stencil.volume.zpass_*"});
    std::set<std::string> apis;
    for (const auto& c : j["cases"]) apis.insert(c["api"].get<std::string>());
    EXPECT_EQ(apis, (std::set<std::string>{"gl", "glcore"}));
    EXPECT_EQ(j["environment"]["api"], "gl");
    // Every API is described: the ES ones as unavailable, with the reason.
    for (const auto& a : j["environment"]["apis"]) {
        const bool es = a["api"] == "gles1" || a["api"] == "gles3";
        EXPECT_EQ(a.value("available", true), !es) << a.dump();
        if (a["api"] == "glcore") {
            EXPECT_NE(a["gl_version"].get<std::string>().find("Core Profile"), std::string::npos);
        }
    }
}

TEST(Apis, AnApiTheBackendCannotMakeIsSaidOnceAndItsCasesAreSkipped) {
    const auto dir = freshDir("apis-osmesa-gles1");
    const Finished f = runGlassay(
        {"run", "--api", "gl,gles1", "--filter", "*stencil.limits.*", "--out", dir.string()});
    EXPECT_EQ(f.exitCode, 0) << f.err;
    EXPECT_EQ(countLines(f.err, "gles1: not available on this backend"), 1u) << f.err;
    const auto j = readJson(dir / "results.json");
    std::size_t es = 0;
    for (const auto& c : j["cases"]) {
        if (c["api"] != "gles1") continue;
        ++es;
        EXPECT_EQ(c["status"], "skip") << c["id"];
        EXPECT_NE(c["message"].get<std::string>().find("not available on this backend"),
                  std::string::npos);
    }
    EXPECT_GT(es, 0u);
    const auto& apis = j["environment"]["apis"];
    ASSERT_EQ(apis.size(), 2u);
    EXPECT_EQ(apis[1]["api"], "gles1");
    EXPECT_EQ(apis[1]["available"], false);
}

TEST(Apis, EglRunsEveryApiAndRunsSplitByApiMergeIntoOne) {
    const std::vector<std::string> filter = {"--backend", "egl", "--filter", "*stencil.limits.*"};
    auto with = [&](std::vector<std::string> more) {
        more.insert(more.begin(), filter.begin(), filter.end());
        return more;
    };
    const auto both = runForResults("apis-egl-both", filter);
    EXPECT_EQ(both["environment"]["apis"].size(), 4u);
    EXPECT_TRUE(std::any_of(both["cases"].begin(), both["cases"].end(),
                            [](const auto& c) { return c["api"] == "gles1"; }));
    const auto gl = freshDir("apis-egl-gl"), es = freshDir("apis-egl-gles1"),
               merged = freshDir("apis-egl-merged");
    runForResults("apis-egl-gl", with({"--api", "gl"}));
    runForResults("apis-egl-gles1", with({"--api", "gles1"}));
    const Finished m = runGlassay({"merge", gl.string(), es.string(), "--out", merged.string()});
    ASSERT_LE(m.exitCode, 1) << m.err;
    const auto j = readJson(merged / "results.json");
    EXPECT_EQ(j["cases"].size(), both["cases"].size());
    EXPECT_EQ(j["environment"]["api"], "gl");
    EXPECT_EQ(j["environment"]["apis"].size(), 2u);  // the two runs asked for gl and gles1
}

}  // namespace
}  // namespace glassay::testing
