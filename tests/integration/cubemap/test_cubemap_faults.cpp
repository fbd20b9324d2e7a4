// Every cubemap fault fails at least one cubemap case, the one it targets among them, and no case
// of another feature; the harmless one-unit readback change fails nothing.
#include <gtest/gtest.h>

#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "glassay_process.hpp"

namespace glassay::testing {
namespace {

struct FaultCase {
    const char* fault;
    const char* failingCase;  // a case that must fail under it
    const char* messagePart;  // what that case's message must say
    // The Gallium driver to prove it on, where the case passes without the fault: llvmpipe
    // itself filters every cube map with CLAMP_TO_EDGE (docs/findings.md).
    const char* driver = nullptr;
    // The case fails without the fault too, on both drivers (a Mesa deviation, docs/findings.md):
    // the fault must then change the failure into its own, which the clean run does not show.
    bool failsClean = false;
};

void PrintTo(const FaultCase& fc, std::ostream* os) {
    *os << fc.fault;
}

// One per rule the family checks.
const FaultCase kFaults[] = {
    {"cube-faces-swapped-x", "cubemap.explicit.faces_16",
     "face +X sampled where the spec table selects -X"},
    {"cube-mip-levels-opposite-face", "cubemap.explicit.mip_levels_32", "table 3.19"},
    {"cube-neg-z-sc-sign", "cubemap.explicit.faces_16",
     "face -Z sampled at the wrong texel (s "
     "mirrored)"},
    {"cube-pos-y-transposed", "cubemap.explicit.faces_16", "(s and t transposed)"},
    {"cube-ties-inconsistent", "cubemap.explicit.faces_16", "tie rule must be deterministic"},
    {"texgen-reflection-no-factor-2", "cubemap.texgen.reflection_front", "REFLECTION_MAP"},
    {"texgen-normal-map-eye-position", "cubemap.texgen.normal_map_rotated",
     "face -Z sampled where the spec table selects +Z"},
    {"texgen-sphere-map-without-plus-one", "cubemap.spheremap.front",
     "the sphere map sampled the wrong texel"},
    {"cube-completeness-by-pos-x", "cubemap.completeness.face_size_mismatch",
     "must act as if texture mapping were disabled"},
    {"cube-wrap-forced-clamp-to-edge", "cubemap.edge_filter.repeat",
     "it is what WRAP CLAMP_TO_EDGE gives", "softpipe"},
    {"cube-seamless-ignored", "cubemap.edge_filter.seamless_blend",
     "blended across the edge from the neighbouring face"},
    {"cube-seamless-as-repeat", "cubemap.edge_filter.seamless_blend",
     "blended across the edge from the neighbouring face"},
    {"cube-seamless-always", "cubemap.edge_filter.clamp_to_edge",
     "lie outside the interval of their face filtered as its own 2D image"},
    {"cube-coords-affine", "cubemap.explicit.perspective_16", "table 3.19"},
    {"cube-proxy-accepts-any-size", "cubemap.limits.max_size_face_definable",
     "twice MAX_CUBE_MAP_TEXTURE_SIZE, is accepted by the proxy"},
};

// The same faults on OpenGL ES 1.1 (EGL), where ES can express the targeted case: glTexImage2D
// and glTexParameteri are ES's own, and the per-vertex faults reach ES's client arrays
// (glDrawArrays) and glTexGeniOES texgen. Not here: cube-mip-levels-opposite-face (ES 1.1 has
// no TEXTURE_BASE_LEVEL / MAX_LEVEL to force a level, so no mip_levels case),
// texgen-sphere-map-without-plus-one (no SPHERE_MAP), the seamless faults (no seamless switch)
// and cube-proxy-accepts-any-size (no proxy textures).
const FaultCase kEsFaults[] = {
    {"cube-faces-swapped-x", "gles1.cubemap.explicit.faces_16",
     "face +X sampled where the spec table selects -X"},
    {"cube-neg-z-sc-sign", "gles1.cubemap.explicit.faces_16",
     "face -Z sampled at the wrong texel (s mirrored)"},
    {"cube-pos-y-transposed", "gles1.cubemap.explicit.faces_16", "(s and t transposed)"},
    {"cube-ties-inconsistent", "gles1.cubemap.explicit.faces_16", "tie rule must be deterministic"},
    {"texgen-reflection-no-factor-2", "gles1.cubemap.texgen.reflection_front", "REFLECTION_MAP"},
    // Mesa's glTexGeniOES sets only S's mode, so NORMAL_MAP_OES fails clean on ES.
    {"texgen-normal-map-eye-position", "gles1.cubemap.texgen.normal_map_rotated",
     "face -Z sampled where the spec table selects +Z", nullptr, true},
    {"cube-completeness-by-pos-x", "gles1.cubemap.completeness.face_size_mismatch",
     "must act as if texture mapping were disabled"},
    {"cube-wrap-forced-clamp-to-edge", "gles1.cubemap.edge_filter.repeat",
     "it is what WRAP CLAMP_TO_EDGE gives", "softpipe"},
};

const std::vector<std::string> kEsArgs = {"--backend", "egl", "--api", "gles1"};

std::vector<std::string> run(const std::string& name, const std::vector<std::string>& filters,
                             const Env& env, nlohmann::json* out = nullptr,
                             const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args = {"--jobs", "2", "--retries", "0"};
    args.insert(args.end(), extra.begin(), extra.end());
    for (const auto& f : filters) args.insert(args.end(), {"--filter", f});
    const auto j = runForResults(name, args, env);
    if (out) *out = j;
    std::vector<std::string> notPassing;
    for (const auto& c : j["cases"])
        if (c["status"] != "pass" && c["status"] != "skip")
            notPassing.push_back(c["id"].get<std::string>());
    return notPassing;
}

// The fault fails its case (and, on `driver`, the case passes without it).
// `dirPrefix` keeps each API's run directories apart (ctest runs tests side by side).
void expectFaultFailsItsCase(const FaultCase& fc, const std::vector<std::string>& extra,
                             const std::string& dirPrefix = "") {
    nlohmann::json j, clean;
    Env env = withFaults(fc.fault), cleanEnv;
    if (fc.driver) {
        env.push_back({"GALLIUM_DRIVER", fc.driver});
        cleanEnv.push_back({"GALLIUM_DRIVER", fc.driver});
    }
    nlohmann::json cleanCase;
    if (fc.failsClean) {
        run(dirPrefix + fc.fault + "-clean", {fc.failingCase}, cleanEnv, &clean, extra);
        cleanCase = findCase(clean, fc.failingCase);
        ASSERT_FALSE(cleanCase.is_null()) << fc.failingCase;
    }
    // Without the fault the case does not fail, so the fault is what fails it (on llvmpipe
    // HarmlessReadbackUlpChangesNoCubemapVerdict checks that from its clean run).
    if (fc.driver) {
        run(dirPrefix + fc.fault + "-clean", {fc.failingCase}, cleanEnv, &clean, extra);
        const auto cleanCase = findCase(clean, fc.failingCase);
        ASSERT_FALSE(cleanCase.is_null()) << fc.failingCase;
        EXPECT_NE(cleanCase["status"], "fail") << fc.failingCase << " fails without " << fc.fault;
    }
    const auto failing = run(dirPrefix + fc.fault, {fc.failingCase}, env, &j, extra);
    // Only the case it targets is run here (time); FailNoCaseOfAnotherFeature runs the rest.
    EXPECT_FALSE(failing.empty()) << fc.fault << " failed no cubemap case";
    const auto c = findCase(j, fc.failingCase);
    ASSERT_FALSE(c.is_null()) << fc.failingCase;
    EXPECT_EQ(c["status"], "fail") << fc.fault << ": " << c["message"];
    if (fc.failsClean) {
        // On a driver that already fails the case, the fault's own failure (messagePart, what a
        // conforming driver shows under it) is mixed with the driver's: it must change the verdict.
        EXPECT_NE(c["message"], cleanCase["message"]) << fc.fault << " changes nothing";
        return;
    }
    EXPECT_NE(c["message"].get<std::string>().find(fc.messagePart), std::string::npos)
        << c["message"];
}

class CubemapFault : public ::testing::TestWithParam<FaultCase> {};

TEST_P(CubemapFault, FailsItsCubemapCase) {
    expectFaultFailsItsCase(GetParam(), {});
}

class CubemapFaultOnGles1 : public ::testing::TestWithParam<FaultCase> {};

TEST_P(CubemapFaultOnGles1, FailsItsGles1CubemapCase) {
    expectFaultFailsItsCase(GetParam(), kEsArgs, "gles1-");
}

std::string testName(const ::testing::TestParamInfo<FaultCase>& info) {
    std::string n = info.param.fault;
    for (char& ch : n)
        if (ch == '-') ch = '_';
    return n;
}

INSTANTIATE_TEST_SUITE_P(Faults, CubemapFault, ::testing::ValuesIn(kFaults), testName);
INSTANTIATE_TEST_SUITE_P(Faults, CubemapFaultOnGles1, ::testing::ValuesIn(kEsFaults), testName);

// What fails desktop's perspective case is an answer ES 1.1 allows (es_full_spec_1.1 3.5.1
// lets (s t r) be interpolated linearly in window coordinates): there the case passes under the
// same fault and reports the reading the driver took.
TEST(CubemapFaultsOnGles1, AffineCoordinatesAreAnAllowedReadingOnEs) {
    nlohmann::json j;
    const auto failing = run("gles1-affine", {"*cubemap.explicit.perspective_16"},
                             withFaults("cube-coords-affine"), &j, {"--backend", "egl"});
    EXPECT_EQ(failing, (std::vector<std::string>{"cubemap.explicit.perspective_16"}));
    const auto es = findCase(j, "gles1.cubemap.explicit.perspective_16");
    ASSERT_FALSE(es.is_null());
    EXPECT_EQ(es["status"], "pass") << es["message"];
    EXPECT_EQ(es["info"]["choice.texcoord_interpolation"],
              "linear in window coordinates (3.5.1's approximation)");
    nlohmann::json clean;
    run("gles1-affine-clean", {"gles1.cubemap.explicit.perspective_16"}, {}, &clean, kEsArgs);
    EXPECT_EQ(
        findCase(clean,
                 "gles1.cubemap.explicit.perspective_16")["info"]["choice.texcoord_interpolation"],
        "perspective-correct (equation 3.6)");
}

// All cubemap faults at once leave every other feature's results as they are without them: a
// case that does not pass under them must not pass without them either (only those are rerun).
TEST(CubemapFaults, FailNoCaseOfAnotherFeature) {
    std::string all;
    for (const auto& fc : kFaults) all += std::string(all.empty() ? "" : ",") + fc.fault;
    nlohmann::json j;
    run("others-faulted", {"aniso.*", "dot3.*", "stencil.*"}, withFaults(all), &j);
    // Skips count too: a case the faults make skip (a context that no longer comes up) must
    // skip without them as well.
    std::vector<std::string> notPassing;
    for (const auto& c : j["cases"])
        if (c["status"] != "pass") notPassing.push_back(c["id"].get<std::string>());
    ASSERT_GT(j["cases"].size(), notPassing.size()) << "no case of another feature passed";
    if (notPassing.empty()) return;
    nlohmann::json baseline;
    run("others-baseline", notPassing, {}, &baseline);
    for (const auto& id : notPassing)
        EXPECT_EQ(findCase(baseline, id)["status"], findCase(j, id)["status"])
            << id
            << " ends otherwise only under the cubemap faults: " << findCase(j, id)["message"];
}

// The one-unit readback change moves no verdict: cases that pass still pass, and llvmpipe's
// genuine failures (cube wrap modes, docs/findings.md) fail as they do without it.
TEST(CubemapFaults, HarmlessReadbackUlpChangesNoCubemapVerdict) {
    nlohmann::json clean, ulp;
    run("ulp-clean", {"cubemap.*"}, {}, &clean);
    run("ulp", {"cubemap.*"}, withFaults("harmless-readback-ulp"), &ulp);
    EXPECT_GE(ulp["cases"].size(), 31u);
    for (const auto& fc : kFaults) {
        if (fc.driver) continue;
        const auto c = findCase(clean, fc.failingCase);
        ASSERT_FALSE(c.is_null()) << fc.failingCase;
        EXPECT_NE(c["status"], "fail") << fc.failingCase << " fails without " << fc.fault;
    }
    for (const auto& c : clean["cases"]) {
        const auto u = findCase(ulp, c["id"].get<std::string>());
        ASSERT_FALSE(u.is_null()) << c["id"];
        EXPECT_EQ(u["status"], c["status"]) << c["id"] << ": " << u["message"];
    }
}

// On ES 1.1 the faults that reach it leave the other features' ES cases as they are.
TEST(CubemapFaultsOnGles1, FailNoCaseOfAnotherFeature) {
    std::string all;
    for (const auto& fc : kEsFaults) all += std::string(all.empty() ? "" : ",") + fc.fault;
    std::vector<std::string> faulted;
    try {
        faulted = run("gles1-others-faulted", {"gles1.aniso.*", "gles1.dot3.*", "gles1.stencil.*"},
                      withFaults(all), nullptr, kEsArgs);
    } catch (const std::exception& e) {
        // Until the other features have ES 1.1 cases there is nothing to run.
        if (std::string(e.what()).find("no case matches") == std::string::npos) throw;
        GTEST_SKIP() << "no gles1 case of another feature: " << e.what();
    }
    if (faulted.empty()) return;
    const auto baseline = run("gles1-others-baseline", faulted, {}, nullptr, kEsArgs);
    const std::set<std::string> before(baseline.begin(), baseline.end());
    for (const auto& id : faulted)
        EXPECT_TRUE(before.count(id)) << id << " fails only under the cubemap faults";
}

// The harness's harmless faults (a one-unit readback change, an extra glFinish, a suffix on the
// renderer string), all at once, move no gles1 cubemap verdict; the targeted cases pass clean.
TEST(CubemapFaultsOnGles1, HarmlessFaultsChangeNoVerdict) {
    nlohmann::json clean, harmless;
    run("gles1-harmless-clean", {"gles1.cubemap.*"}, {}, &clean, kEsArgs);
    run("gles1-harmless", {"gles1.cubemap.*"},
        withFaults("harmless-readback-ulp,harmless-extra-finish,harmless-renderer-suffix"),
        &harmless, kEsArgs);
    EXPECT_GE(harmless["cases"].size(), 25u);
    for (const auto& fc : kEsFaults) {
        if (fc.driver || fc.failsClean) continue;
        const auto c = findCase(clean, fc.failingCase);
        ASSERT_FALSE(c.is_null()) << fc.failingCase;
        EXPECT_NE(c["status"], "fail") << fc.failingCase << " fails without " << fc.fault;
    }
    for (const auto& c : clean["cases"]) {
        const auto h = findCase(harmless, c["id"].get<std::string>());
        ASSERT_FALSE(h.is_null()) << c["id"];
        EXPECT_EQ(h["status"], c["status"]) << c["id"] << ": " << h["message"];
    }
}

// The comparison fails where the driver's texels disagree with the formulas: under a texgen
// bug of either technique.
TEST(CubemapFaults, TheComparisonFailsWhereTheDriverDisagreesWithTheFormulas) {
    for (const char* fault :
         {"texgen-sphere-map-without-plus-one", "texgen-reflection-no-factor-2"}) {
        nlohmann::json j;
        run(std::string("compare-") + fault, {"cubemap.compare.*"}, withFaults(fault), &j);
        const auto c = findCase(j, "cubemap.compare.sphere_vs_cube");
        ASSERT_FALSE(c.is_null());
        EXPECT_EQ(c["status"], "fail") << fault << ": " << c["message"];
    }
}

}  // namespace
}  // namespace glassay::testing
