// A driver change that makes a case that already warns measurably worse (issue: RMS 0.47 -> 8.4
// at one level went unseen): the case's status alone cannot show it, a run against the one
// before it must, and a harmless change must stay within the noise bands.
#include <gtest/gtest.h>

#include "glassay_process.hpp"

namespace glassay::testing {
namespace {

const std::string kCase = "aniso.quality.sharpness_vs_ideal";

Finished runCase(const std::filesystem::path& out, const std::vector<std::string>& extra,
                 const Env& env = {}) {
    std::vector<std::string> args = {"run",   "--out", out.string(), "--filter", kCase,
                                     "--api", "gl",    "--jobs",     "1"};
    args.insert(args.end(), extra.begin(), extra.end());
    return runGlassay(args, env);
}

nlohmann::json theCase(const std::filesystem::path& dir) {
    return findCase(readJson(dir / "results.json"), kCase);
}

// The run the others are measured against: the driver as it is.
std::filesystem::path referenceRun(const std::string& name) {
    const auto dir = freshDir(name);
    const Finished f = runCase(dir, {});
    EXPECT_EQ(f.exitCode, 0) << f.out << f.err;
    return dir;
}

TEST(QualityRegression, ADegradedWarningCaseFailsOnlyAgainstTheRunBeforeIt) {
    const auto before = referenceRun("quality-before");
    const std::string ownStatus = theCase(before)["status"];
    const Env blur = withFaults("aniso-top-degree-blurs");

    // Without an earlier run the gate cannot see it: same case, same status, exit 0.
    const auto blind = freshDir("quality-blind");
    const Finished b = runCase(blind, {}, blur);
    EXPECT_EQ(b.exitCode, 0) << b.out << b.err;
    EXPECT_EQ(theCase(blind)["status"], ownStatus);

    const auto after = freshDir("quality-after");
    const Finished a = runCase(after, {"--against", before.string()}, blur);
    EXPECT_EQ(a.exitCode, 1) << a.out << a.err;
    const nlohmann::json c = theCase(after);
    EXPECT_EQ(c["status"], "fail");
    EXPECT_EQ(c["attempts"][0]["status"], ownStatus) << "the case's own verdict is unchanged";
    ASSERT_FALSE(c["regressions"].empty()) << c.dump(1);
    bool topDegree = false;
    for (const auto& r : c["regressions"]) {
        const std::string metric = r["metric"];
        topDegree |= metric.ends_with("_aniso16");
        EXPECT_FALSE(metric.ends_with("_ms")) << "durations are never quality metrics";
        EXPECT_GT(std::abs(double(r["new"]) - double(r["old"])), double(r["band"])) << r.dump();
    }
    EXPECT_TRUE(topDegree) << "the fault blurs degree 16 alone: " << c["regressions"].dump(1);
    const std::string rule = c["regressions"][0]["rule"];
    bool ruleFailed = false;
    for (const auto& r : c["rules"])
        if (r["name"] == rule) ruleFailed = r["status"] == "fail";
    EXPECT_TRUE(ruleFailed) << rule << " in " << c["rules"].dump(1);
    const std::string message = c["message"];
    EXPECT_EQ(message.rfind("fails the gate: " + kCase + "@", 0), 0u) << message;
    EXPECT_NE(message.find(" worse than " + before.string() + ": "), std::string::npos) << message;
    // A quality regression is relative to a run, not a baseline line.
    const std::string failures = readText(after / "failures.txt");
    EXPECT_EQ(failures.find("\n" + kCase + ","), std::string::npos) << failures;
    EXPECT_NE(failures.find("# Worse than the earlier run"), std::string::npos) << failures;

    const Finished cmp = runGlassay({"compare", before.string(), blind.string()});
    EXPECT_EQ(cmp.exitCode, 1) << cmp.out << cmp.err;
    EXPECT_NE(cmp.out.find(kCase + "@" + rule), std::string::npos) << cmp.out;
}

TEST(QualityRegression, HarmlessChangesStayWithinTheNoiseBands) {
    const auto before = referenceRun("quality-harmless-before");
    for (const std::string fault : {"harmless-aniso-top-degree-nudge", "harmless-readback-ulp"}) {
        const auto after = freshDir("quality-" + fault);
        const Finished f = runCase(after, {"--against", before.string()}, withFaults(fault));
        EXPECT_EQ(f.exitCode, 0) << fault << "\n" << f.out << f.err;
        const nlohmann::json c = theCase(after);
        EXPECT_TRUE(c["regressions"].empty()) << fault << ": " << c["regressions"].dump(1);
        EXPECT_EQ(c["status"], theCase(before)["status"]) << fault;
        const Finished cmp = runGlassay({"compare", before.string(), after.string()});
        EXPECT_EQ(cmp.exitCode, 0) << fault << "\n" << cmp.out;
    }
}

// The same on every API, through EGL: the fixed-function case on gl and gles1, its GLSL twin
// (textureGrad) on gles3 and glcore. The fault blurs each API's own way (TEXTURE_LOD_BIAS, the
// unit's bias on ES 1.1, TEXTURE_MIN_LOD on ES 3); a readback one unit off stays in the bands.
TEST(QualityRegression, OnEveryApiTheBlurRegressesAndAOneUnitReadbackDoesNot) {
    const std::vector<std::string> everyApi = {"run",
                                               "--backend",
                                               "egl",
                                               "--api",
                                               "gl,gles1,gles3,glcore",
                                               "--filter",
                                               "*aniso.quality.sharpness_vs_ideal",
                                               "--filter",
                                               "*aniso.glsl_quality.planes_texture_grad",
                                               "--jobs",
                                               "2"};
    // On llvmpipe: softpipe's glcore textureGrad case does not move under the blur (its
    // TEXTURE_LOD_BIAS seems not to reach textureGrad there; not yet checked against the spec).
    auto run = [&](const std::filesystem::path& out, std::vector<std::string> extra, Env env) {
        env.push_back({"GALLIUM_DRIVER", "llvmpipe"});
        std::vector<std::string> args = everyApi;
        args.insert(args.end(), {"--out", out.string()});
        args.insert(args.end(), extra.begin(), extra.end());
        return runGlassay(args, env);
    };
    const auto before = freshDir("quality-apis-before");
    ASSERT_EQ(run(before, {}, {}).exitCode, 0);
    const std::vector<std::string> ids = {kCase, "gles1." + kCase,
                                          "gles3.aniso.glsl_quality.planes_texture_grad",
                                          "glcore.aniso.glsl_quality.planes_texture_grad"};
    const auto blurred = freshDir("quality-apis-blurred");
    EXPECT_EQ(
        run(blurred, {"--against", before.string()}, withFaults("aniso-top-degree-blurs")).exitCode,
        1);
    const auto ulp = freshDir("quality-apis-ulp");
    EXPECT_EQ(
        run(ulp, {"--against", before.string()}, withFaults("harmless-readback-ulp")).exitCode, 0);
    for (const std::string& id : ids) {
        const nlohmann::json b = findCase(readJson(blurred / "results.json"), id);
        const nlohmann::json u = findCase(readJson(ulp / "results.json"), id);
        ASSERT_FALSE(b.is_null() || u.is_null()) << id << " did not run";
        EXPECT_EQ(b["status"], "fail") << id;
        EXPECT_FALSE(b["regressions"].empty()) << id;
        EXPECT_TRUE(u["regressions"].empty()) << id << ": " << u["regressions"].dump(1);
        EXPECT_EQ(u["status"], findCase(readJson(before / "results.json"), id)["status"]) << id;
    }
}

TEST(QualityRegression, AnUnreadableEarlierRunIsOneLineAndExit2) {
    const auto dir = freshDir("quality-bad-against");
    const Finished f = runCase(dir / "out", {"--against", (dir / "missing").string()});
    EXPECT_EQ(f.exitCode, 2) << f.out;
    EXPECT_EQ(std::count(f.err.begin(), f.err.end(), '\n'), 1) << f.err;
    EXPECT_NE(f.err.find("--against"), std::string::npos) << f.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out" / "results.json"));
    const Finished g = runGlassay({"--gtest_filter=" + kCase, "--against", dir.string()});
    EXPECT_EQ(g.exitCode, 2) << g.out << g.err;
    EXPECT_NE(g.err.find("--against is not a GoogleTest flag"), std::string::npos) << g.err;
}

}  // namespace
}  // namespace glassay::testing
