// The cubemap faults on the shader APIs (OpenGL ES 3 and the core profile, EGL): each fails the
// shader case it targets, two of them only the shader path can show (the per-texture seamless
// switch and textureGrad's level of detail), and the harmless faults move no verdict there.
#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "glassay_process.hpp"

namespace glassay::testing {
namespace {

struct ShaderFault {
    const char* fault;
    const char* failingCase;  // with its API prefix
    const char* messagePart;
    const char* driver = nullptr;  // where the case passes clean (llvmpipe clamps cube wraps)
};

void PrintTo(const ShaderFault& f, std::ostream* os) {
    *os << f.fault << " on " << f.failingCase;
}

const ShaderFault kShaderFaults[] = {
    {"cube-faces-swapped-x", "gles3.cubemap.sampler.faces_16",
     "face +X sampled where the spec table selects -X"},
    {"cube-faces-swapped-x", "glcore.cubemap.sampler.faces_16",
     "face +X sampled where the spec table selects -X"},
    // reflect() computed per fragment: the same face rules reached through shader math.
    {"cube-faces-swapped-x", "gles3.cubemap.reflect.per_fragment_perspective",
     "face -X sampled where the spec table selects +X"},
    {"cube-faces-swapped-x", "glcore.cubemap.reflect.per_fragment_front",
     "face +X sampled where the spec table selects -X"},
    {"cube-neg-z-sc-sign", "glcore.cubemap.reflect.per_fragment_perspective", "(s mirrored)"},
    {"cube-neg-z-sc-sign", "gles3.cubemap.sampler.faces_16", "(s mirrored)"},
    {"cube-pos-y-transposed", "glcore.cubemap.sampler.faces_npot_37", "(s and t transposed)"},
    {"cube-mip-levels-opposite-face", "gles3.cubemap.sampler.texture_lod_32",
     "es_spec_3.2 8.13 table 8.20"},
    {"cube-mip-levels-opposite-face", "glcore.cubemap.sampler.texture_lod_32",
     "glspec46.core 8.13 table 8.19"},
    {"cube-completeness-by-pos-x", "gles3.cubemap.storage.incomplete_face_size",
     "something else than (0,0,0,1)"},
    {"cube-completeness-by-pos-x", "glcore.cubemap.storage.incomplete_face_format",
     "something else than (0,0,0,1)"},
    {"cube-seamless-ignored", "glcore.cubemap.seamless.enabled_blend",
     "blended across the edge from the neighbouring face"},
    {"cube-seamless-as-repeat", "glcore.cubemap.seamless.enabled_blend",
     "blended across the edge from the neighbouring face"},
    {"cube-wrap-forced-clamp-to-edge", "glcore.cubemap.seamless.disabled_repeat",
     "it is what WRAP CLAMP_TO_EDGE gives", "softpipe"},
    // Only the shader path has these.
    {"cube-per-texture-seamless-ignored", "glcore.cubemap.seamless.per_texture_blend",
     "TEXTURE_CUBE_MAP_SEAMLESS = TRUE"},
    {"cube-grad-lod-unhalved", "gles3.cubemap.sampler.texture_grad_32", "mip level"},
    {"cube-grad-lod-unhalved", "glcore.cubemap.sampler.texture_grad_32", "mip level"},
};

const std::vector<std::string> kShaderArgs = {"--backend", "egl", "--api", "gles3,glcore"};

nlohmann::json run(const std::string& name, const std::vector<std::string>& filters,
                   const Env& env) {
    std::vector<std::string> args = {"--jobs", "2", "--retries", "0"};
    args.insert(args.end(), kShaderArgs.begin(), kShaderArgs.end());
    for (const auto& f : filters) args.insert(args.end(), {"--filter", f});
    return runForResults(name, args, env);
}

class CubemapShaderFault : public ::testing::TestWithParam<ShaderFault> {};

TEST_P(CubemapShaderFault, FailsItsShaderCase) {
    const ShaderFault& f = GetParam();
    Env env = withFaults(f.fault), cleanEnv;
    if (f.driver) {
        env.push_back({"GALLIUM_DRIVER", f.driver});
        cleanEnv.push_back({"GALLIUM_DRIVER", f.driver});
    }
    const std::string dir = std::string("shader-") + f.failingCase + "-" + f.fault;
    const auto clean = findCase(run(dir + "-clean", {f.failingCase}, cleanEnv), f.failingCase);
    ASSERT_FALSE(clean.is_null()) << f.failingCase;
    EXPECT_EQ(clean["status"], "pass") << f.failingCase << ": " << clean["message"];
    const auto c = findCase(run(dir, {f.failingCase}, env), f.failingCase);
    ASSERT_FALSE(c.is_null()) << f.failingCase;
    EXPECT_EQ(c["status"], "fail") << f.fault << ": " << c["message"];
    EXPECT_NE(c["message"].get<std::string>().find(f.messagePart), std::string::npos)
        << c["message"];
}

std::string testName(const ::testing::TestParamInfo<ShaderFault>& info) {
    std::string n = std::string(info.param.failingCase) + "_" + info.param.fault;
    for (char& ch : n)
        if (ch == '-' || ch == '.') ch = '_';
    return n;
}

INSTANTIATE_TEST_SUITE_P(Faults, CubemapShaderFault, ::testing::ValuesIn(kShaderFaults), testName);

// The harness's harmless faults, all at once, move no verdict of the shader cube cases.
TEST(CubemapShaderFaults, HarmlessFaultsChangeNoVerdict) {
    const std::vector<std::string> filters = {"gles3.cubemap.*", "glcore.cubemap.*"};
    const auto clean = run("shader-harmless-clean", filters, {});
    const auto harmless =
        run("shader-harmless", filters,
            withFaults("harmless-readback-ulp,harmless-extra-finish,harmless-renderer-suffix"));
    EXPECT_GE(harmless["cases"].size(), 30u);
    for (const auto& c : clean["cases"]) {
        const auto h = findCase(harmless, c["id"].get<std::string>());
        ASSERT_FALSE(h.is_null()) << c["id"];
        EXPECT_EQ(h["status"], c["status"]) << c["id"] << ": " << h["message"];
    }
}

// The shader-only faults leave every other feature's shader cases as they are.
TEST(CubemapShaderFaults, FailNoCaseOfAnotherFeature) {
    const std::vector<std::string> others = {"gles3.aniso.*",  "gles3.dot3.*",  "gles3.stencil.*",
                                             "glcore.aniso.*", "glcore.dot3.*", "glcore.stencil.*"};
    nlohmann::json faulted;
    try {
        faulted = run("shader-others-faulted", others,
                      withFaults("cube-per-texture-seamless-ignored,cube-grad-lod-unhalved"));
    } catch (const std::exception& e) {
        if (std::string(e.what()).find("no case matches") == std::string::npos) throw;
        GTEST_SKIP() << "no shader case of another feature yet: " << e.what();
    }
    const auto clean = run("shader-others-clean", others, {});
    for (const auto& c : faulted["cases"]) {
        const auto b = findCase(clean, c["id"].get<std::string>());
        ASSERT_FALSE(b.is_null()) << c["id"];
        EXPECT_EQ(c["status"], b["status"]) << c["id"] << " changes under the cubemap faults";
    }
}

}  // namespace
}  // namespace glassay::testing
