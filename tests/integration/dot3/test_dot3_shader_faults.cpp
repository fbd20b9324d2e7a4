// dot3.shader on OpenGL ES 3 and the core profile (EGL): the shader-only fault that evaluates
// mediump dot() with 6 significant bits fails every mediump case with a message naming the
// precision rule (GLSL ES 3.20 4.7.1 on ES, GLSL 4.60 4.7.1 on core, where mediump has no
// effect) and leaves the highp cases passing; a precision report below the minimum fails the ES
// mediump cases; a clean run, the harness's harmless faults and the fixed-function dot3 faults
// (which hook the texture environment, absent here) pass them all.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "glassay_process.hpp"

namespace glassay::testing {
namespace {

const char* const kIds[] = {
    "dot3.shader.uniform_light_highp",      "dot3.shader.uniform_light_mediump",
    "dot3.shader.uniform_light_rgba_highp", "dot3.shader.uniform_light_rgba_mediump",
    "dot3.shader.vertex_light_highp",       "dot3.shader.vertex_light_mediump",
    "dot3.shader.cube_map_highp",           "dot3.shader.cube_map_mediump"};
const char* const kApis[] = {"gles3", "glcore"};

std::vector<std::string> shaderRun(const std::filesystem::path& dir) {
    return {"run",   "--out",        dir.string(), "--jobs",        "2", "--backend", "egl",
            "--api", "gles3,glcore", "--filter",   "*dot3.shader.*"};
}

bool isMediump(const std::string& id) {
    return id.find("mediump") != std::string::npos;
}

nlohmann::json runAll(const std::string& name, const std::string& faults, int* exitCode) {
    const auto dir = freshDir(name);
    const Finished f = faults.empty() ? runGlassay(shaderRun(dir))
                                      : runGlassay(shaderRun(dir), withFaults(faults));
    if (exitCode) *exitCode = f.exitCode;
    return readJson(dir / "results.json");
}

void expectAllPass(const nlohmann::json& j) {
    for (const char* api : kApis)
        for (const char* id : kIds) {
            const auto c = findCase(j, std::string(api) + "." + id);
            ASSERT_FALSE(c.is_null()) << api << "." << id;
            EXPECT_EQ(c["status"], "pass") << api << "." << id << ": " << c["message"];
        }
}

TEST(Dot3ShaderFaults, MediumpBelowTheMinimumFailsEveryMediumpCase) {
    int exitCode = 0;
    const auto j = runAll("dot3-shader-mediump-dot-6-bits", "mediump-dot-6-bits", &exitCode);
    EXPECT_EQ(exitCode, 1);
    for (const char* api : kApis)
        for (const char* id : kIds) {
            const std::string full = std::string(api) + "." + id;
            const auto c = findCase(j, full);
            ASSERT_FALSE(c.is_null()) << full;
            if (!isMediump(id)) {
                EXPECT_EQ(c["status"], "pass") << full << ": " << c["message"];
                continue;
            }
            EXPECT_EQ(c["status"], "fail") << full << ": " << c["message"];
            const std::string msg = c["message"];
            EXPECT_NE(
                msg.find(std::string(api) == "gles3" ? "GLSL ES 3.20 4.7.1" : "GLSL 4.60 4.7.1"),
                std::string::npos)
                << msg;
            EXPECT_NE(msg.find("pixels (first at"), std::string::npos) << msg;
        }
}

// A context that reports less than the minimum for mediump fails the ES mediump cases on the
// report itself; on the core profile mediump has no effect (GLSL 4.60 4.7), the report is
// information and the cases are judged at single precision.
TEST(Dot3ShaderFaults, AReportBelowTheMinimumFailsTheEsMediumpCases) {
    int exitCode = 0;
    const auto j =
        runAll("dot3-shader-mediump-reported-8-bits", "mediump-reported-8-bits", &exitCode);
    EXPECT_EQ(exitCode, 1);
    for (const char* api : kApis)
        for (const char* id : kIds) {
            const std::string full = std::string(api) + "." + id;
            const auto c = findCase(j, full);
            ASSERT_FALSE(c.is_null()) << full;
            if (!isMediump(id) || std::string(api) == "glcore") {
                EXPECT_EQ(c["status"], "pass") << full << ": " << c["message"];
                continue;
            }
            EXPECT_EQ(c["status"], "fail") << full;
            const std::string msg = c["message"];
            EXPECT_NE(msg.find("MEDIUM_FLOAT) reports 8 bits"), std::string::npos) << msg;
            EXPECT_NE(msg.find("GLSL ES 3.20 4.7.1 requires at least 10"), std::string::npos)
                << msg;
        }
}

TEST(Dot3ShaderFaults, ACleanRunPassesAndReportsThePrecisionUsed) {
    int exitCode = 0;
    const auto j = runAll("dot3-shader-clean", "", &exitCode);
    EXPECT_EQ(exitCode, 0);
    expectAllPass(j);
    const auto c = findCase(j, "gles3.dot3.shader.uniform_light_mediump");
    ASSERT_FALSE(c.is_null());
    const std::string used = c["info"]["precision.used"];
    EXPECT_NE(used.find("fragment.mediump_float as GetShaderPrecisionFormat reports it"),
              std::string::npos)
        << used;
}

class Dot3ShaderHarmless : public ::testing::TestWithParam<const char*> {};

TEST_P(Dot3ShaderHarmless, PassesEveryShaderCase) {
    const std::string fault = GetParam();
    expectAllPass(runAll("dot3-shader-" + fault, fault, nullptr));
}

INSTANTIATE_TEST_SUITE_P(Harmless, Dot3ShaderHarmless,
                         ::testing::Values("harmless-readback-ulp", "harmless-extra-finish",
                                           "harmless-renderer-suffix"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                             std::string n = info.param;
                             for (char& c : n)
                                 if (c == '-') c = '_';
                             return n;
                         });

// The fixed-function faults read and rewrite the texture environment around draws; the shader
// path has none, so all of them at once change no shader verdict.
TEST(Dot3ShaderFaults, TextureEnvironmentFaultsDoNotApply) {
    const std::string all =
        "dot3-as-modulate,dot3-arb-unscaled,dot3-ext-scaled,dot3-rgba-keeps-combine-alpha,"
        "operand-one-minus-color-as-color,operand-src-alpha-as-color,"
        "operand-alpha-one-minus-ignored,crossbar-reads-current-unit,previous-is-primary-color,"
        "previous-on-unit0-reads-texture,constant-color-lost,add-signed-unbiased,add-biased,"
        "subtract-reversed,interpolate-weight-inverted,replace-reads-arg1,modulate-ignores-arg1,"
        "rgb-scale-ignored,alpha-scale-ignored,combine-primary-color-flat,"
        "flat-shading-first-vertex,texenvx-as-integer,color-screen-linear";
    expectAllPass(runAll("dot3-shader-texenv-faults", all, nullptr));
}

// The shader-only dot3 faults change no other feature's verdict on the shader APIs: every case of
// theirs that does not pass under it ends the same way without it.
TEST(Dot3ShaderFaults, MediumpFaultLeavesOtherFeaturesAlone) {
    const auto faulty = freshDir("dot3-shader-others-faulty"),
               base = freshDir("dot3-shader-others");
    const std::vector<std::string> common = {"--jobs", "2",     "--backend",
                                             "egl",    "--api", "gles3,glcore"};
    std::vector<std::string> args = {"run",      "--out",      faulty.string(),
                                     "--filter", "*cubemap.*", "--filter",
                                     "*aniso.*", "--filter",   "*stencil.*"};
    args.insert(args.end(), common.begin(), common.end());
    const Finished f = runGlassay(
        args, withFaults("mediump-dot-6-bits,mediump-reported-8-bits,uniform3f-z-dropped"));
    // Exit status 2: no other feature has shader cases in this build yet.
    if (f.exitCode == 2 && f.err.find("no case matches") != std::string::npos)
        GTEST_SKIP() << f.err;
    const auto j = readJson(faulty / "results.json");
    std::vector<std::string> again = {"run", "--out", base.string()};
    again.insert(again.end(), common.begin(), common.end());
    const std::size_t bare = again.size();
    for (const auto& c : j["cases"])
        if (c["status"] != "pass") again.insert(again.end(), {"--filter", c["id"]});
    if (again.size() == bare) return;
    runGlassay(again);
    const auto b = readJson(base / "results.json");
    for (const auto& c : j["cases"]) {
        if (c["status"] == "pass") continue;
        const auto ref = findCase(b, c["id"]);
        ASSERT_FALSE(ref.is_null()) << c["id"];
        EXPECT_EQ(c["status"], ref["status"]) << c["id"] << ": " << c["message"];
    }
}

// A vec3 uniform whose z never reaches the shader (glUniform3f stores (x, y, 0)): every case
// whose light vector is the uniform fails, naming the formula and that light; the interpolated
// and cube-map lights, which are not uniforms, pass.
TEST(Dot3ShaderFaults, AUniformThatLosesItsZFailsTheUniformLightCases) {
    int exitCode = 0;
    const auto j = runAll("dot3-shader-uniform3f-z-dropped", "uniform3f-z-dropped", &exitCode);
    EXPECT_EQ(exitCode, 1);
    for (const char* api : kApis)
        for (const char* id : kIds) {
            const std::string full = std::string(api) + "." + id;
            const auto c = findCase(j, full);
            ASSERT_FALSE(c.is_null()) << full;
            const std::string msg = c["message"];
            if (std::string(id).find("uniform_light") == std::string::npos) {
                EXPECT_EQ(c["status"], "pass") << full << ": " << msg;
                continue;
            }
            EXPECT_EQ(c["status"], "fail") << full << ": " << msg;
            EXPECT_NE(msg.find("with a uniform light vector"), std::string::npos) << msg;
            EXPECT_NE(msg.find("is violated at"), std::string::npos) << msg;
        }
}

}  // namespace
}  // namespace glassay::testing
