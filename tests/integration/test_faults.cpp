// Injected driver bugs: a crash or a hang costs only the case that met it, the report stays
// valid, and a harmless change keeps every case passing.
#include <gtest/gtest.h>
#include <unistd.h>
#include <filesystem>

#include "glassay_process.hpp"
#include "reports/writers.hpp"

namespace glassay::testing {
namespace {

// A whole-suite run on llvmpipe, against its baseline of genuine deviations (docs/findings.md).
std::vector<std::string> wholeSuiteOnLlvmpipe(const std::filesystem::path& out) {
    return {"run",
            "--out",
            out.string(),
            "--jobs",
            "2",
            "--baseline",
            std::string(GLASSAY_BASELINES) + "/llvmpipe-fails.txt"};
}

Env llvmpipeWith(const std::string& faults) {
    Env env = withFaults(faults);
    env.push_back({"GALLIUM_DRIVER", "llvmpipe"});
    return env;
}

TEST(Faults, ACrashInsideAGlCallIsChargedToItsCaseAndTheRestStillRun) {
    const auto dir = freshDir("crash");
    // One worker: the cases after the crash must be run again in a fresh process.
    const Finished f = runGlassay({"run", "--out", dir.string(), "--filter", "cubemap.limits.*",
                                   "--jobs", "1", "--retries", "0"},
                                  withFaults("crash-cube-face-upload"));
    EXPECT_EQ(f.exitCode, 1) << f.out << f.err;
    const auto results = reports::readResultsJson(dir / "results.json");
    ASSERT_EQ(results.cases.size(), 5u);
    for (const auto& c : results.cases) {
        if (c.id == "cubemap.limits.faces_must_be_square") {
            EXPECT_EQ(c.status, reports::Status::Crash);
            EXPECT_NE(c.message.find("signal 11 (SIGSEGV)"), std::string::npos) << c.message;
        } else if (c.id == "cubemap.limits.max_size_face_definable") {
            // Warns on llvmpipe (docs/findings.md); what matters is that it ran after the crash.
            EXPECT_TRUE(c.status == reports::Status::Pass || c.status == reports::Status::Warn)
                << c.message;
        } else {
            EXPECT_EQ(c.status, reports::Status::Pass) << c.id << ": " << c.message;
        }
    }
    const std::string junit = readText(dir / "junit.xml");
    EXPECT_NE(junit.find("cubemap.limits.faces_must_be_square"), std::string::npos);
    EXPECT_NE(junit.find("<failure"), std::string::npos);
}

// The processes still alive whose environment holds `marker` (NAME=VALUE).
std::vector<int> processesWith(const std::string& marker) {
    std::vector<int> pids;
    for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
        const std::string name = entry.path().filename();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        const std::string environ = readText(entry.path() / "environ");
        if (environ.find(marker + '\0') != std::string::npos) pids.push_back(std::stoi(name));
    }
    return pids;
}

// A timeout well above a worker's start (tenths of a second), no retries: the verdict does not
// depend on the machine's speed. The hung workers, and every process they started, are gone
// when glassay returns: their process group was killed.
TEST(Faults, AHangBecomesATimeoutAndItsProcessGroupIsKilled) {
    const auto dir = freshDir("hang");
    const std::string marker = "GLASSAY_TEST_HANG_MARKER=" + std::to_string(getpid());
    Env env = withFaults("hang-aniso-parameter");
    env.push_back({"GLASSAY_TEST_HANG_MARKER", std::to_string(getpid())});
    const Finished f = runGlassay({"run", "--out", dir.string(), "--filter", "aniso.limits.*",
                                   "--timeout", "10", "--retries", "0", "--jobs", "2"},
                                  env);
    EXPECT_EQ(f.exitCode, 1) << f.out << f.err;
    const auto j = readJson(dir / "results.json");
    for (const char* id :
         {"aniso.limits.parameter_round_trip", "aniso.limits.below_one_is_invalid"})
        EXPECT_EQ(findCase(j, id)["status"], "timeout") << id;
    for (const char* id : {"aniso.limits.max_anisotropy_ext", "aniso.limits.initial_value"})
        EXPECT_EQ(findCase(j, id)["status"], "pass") << id;
    EXPECT_EQ(j["summary"]["timeout"], 2);
    EXPECT_TRUE(processesWith(marker).empty()) << "a worker of the run outlived it";
}

TEST(Faults, MarkupInTheRendererStringIsDataNotCode) {
    const auto dir = freshDir("markup");
    const Finished f = runGlassay(wholeSuiteOnLlvmpipe(dir), llvmpipeWith("markup-renderer"));
    EXPECT_EQ(f.exitCode, 0) << f.out << f.err;
    const auto j = readJson(dir / "results.json");
    const std::string renderer = j["environment"]["gl_renderer"];
    EXPECT_EQ(renderer.rfind("<script>", 0), 0u) << renderer;
    const std::string html = readText(dir / "index.html");
    EXPECT_EQ(html.find("<script>document.body.dataset.pwned"), std::string::npos);
    EXPECT_EQ(html.find("<img src=x"), std::string::npos);
    EXPECT_NE(html.find("&lt;script&gt;document.body.dataset.pwned"), std::string::npos);
}

TEST(Faults, HarmlessChangesKeepEveryCasePassing) {
    const auto dir = freshDir("harmless");
    const Finished f = runGlassay(
        wholeSuiteOnLlvmpipe(dir),
        llvmpipeWith("harmless-renderer-suffix,harmless-extra-finish,harmless-readback-ulp"));
    EXPECT_EQ(f.exitCode, 0) << f.out << f.err;
    const auto j = readJson(dir / "results.json");
    EXPECT_EQ(j["summary"]["fail"], 0);
    EXPECT_NE(std::string(j["environment"]["gl_renderer"]).find("harmless"), std::string::npos);
}

// A compiler that refuses every shader: each shader case of every family fails with the stage and
// the driver's own log, none crashes, and the fixed-function cases of the same run still pass.
TEST(Faults, ACompilerThatRefusesEveryShaderFailsEachShaderCaseWithItsLog) {
    const auto dir = freshDir("shader-refused");
    const Finished f = runGlassay({"run",
                                   "--backend",
                                   "egl",
                                   "--api",
                                   "gl,gles3,glcore",
                                   "--out",
                                   dir.string(),
                                   "--jobs",
                                   "2",
                                   "--retries",
                                   "0",
                                   "--images",
                                   "none",
                                   "--filter",
                                   "*cubemap.sampler.faces_16",
                                   "--filter",
                                   "*aniso.sampler.overrides_texture",
                                   "--filter",
                                   "*dot3.shader.uniform_light_highp",
                                   "--filter",
                                   "*stencil.volume.zpass_incr_decr",
                                   "--filter",
                                   "*stencil.readback.all_values"},
                                  llvmpipeWith("shader-compile-refused"));
    EXPECT_EQ(f.exitCode, 1) << f.out << f.err;
    const auto j = readJson(dir / "results.json");
    int shaderCases = 0;
    for (const auto& c : j["cases"]) {
        const std::string id = c["id"], message = c["message"];
        if (c["api"] == "gl") {
            EXPECT_EQ(c["status"], "pass") << id << ": " << message;
            continue;
        }
        ++shaderCases;
        EXPECT_EQ(c["status"], "fail") << id << ": " << message;
        EXPECT_NE(message.find("did not build"), std::string::npos) << id << ": " << message;
        EXPECT_EQ(message.find("internal error"), std::string::npos) << id << ": " << message;
        const auto log = c["info"].value("shader.log", std::string());
        if (!log.empty()) {
            EXPECT_NE(log.find("fault injector"), std::string::npos) << id << ": " << log;
        }
    }
    EXPECT_EQ(shaderCases, 10);  // five rows on each shader API
}

}  // namespace
}  // namespace glassay::testing
