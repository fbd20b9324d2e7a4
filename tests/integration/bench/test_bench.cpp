// `glassay bench` on two cheap cases: the tables it prints and the bench.json it writes.
#include <gtest/gtest.h>

#include "glassay_process.hpp"

namespace glassay::testing {
namespace {

const std::string kFilter = "stencil.limits.clear_*";

double sumOfParts(const nlohmann::json& c) {
    double s = 0;
    for (const char* k :
         {"setup_s", "render_s", "readback_s", "reference_s", "analysis_s", "artifacts_s",
          "unscoped_s", "context_s", "fbo_s", "teardown_s", "clean_s", "other_s"})
        s += c.at(k).get<double>();
    return s;
}

TEST(Bench, PrintsWhereTheTimeGoesAndWritesBenchJson) {
    const auto dir = freshDir("bench");
    const Finished f = runGlassay(
        {"bench", "--filter", kFilter, "--jobs", "1", "--size", "64x64", "--out", dir.string()});
    ASSERT_EQ(f.exitCode, 0) << f.out << f.err;
    for (const char* line :
         {"wall ", "cases/s", "render", "readback", "reference", "analysis",
          "context (fresh per case)", "GL share", "fixed cost per case", "peak memory",
          "slowest ten cases", "results.json, rewritten", "stencil.limits.clear_",
          "artifacts (PNG/EXR images)", "reference results reused", "--images all",
          "GL share, harness cost aside", "reference, ns per case and pixel",
          "PNG module loaded (OpenImageIO)"})
        EXPECT_NE(f.out.find(line), std::string::npos) << "no '" << line << "' in:\n" << f.out;

    const nlohmann::json j = readJson(dir / "bench.json");
    EXPECT_EQ(j.at("schema"), "glassay.bench.v1");
    const nlohmann::json& run = j.at("run");
    const int cases = run.at("total").at("cases");
    EXPECT_GE(cases, 1);
    EXPECT_EQ(run.at("families").at("stencil").at("cases"), cases);
    EXPECT_EQ(run.at("slowest").size(), static_cast<std::size_t>(std::min(cases, 10)));
    // The parts add up to the cases' durations: each interval is charged once.
    const double duration = run.at("total").at("duration_s");
    EXPECT_NEAR(sumOfParts(run.at("total")), duration, 1e-3 + 0.01 * duration);
    EXPECT_GT(run.at("memory_mib").at("largest_worker").get<double>(), 0);
    // Once before the first case, at most once per finished case, once at the end.
    const int writes = run.at("runner").at("results_json_writes");
    EXPECT_GE(writes, 2);
    EXPECT_LE(writes, cases + 2);
    EXPECT_FALSE(j.contains("scaling"));
}

TEST(Bench, ScalingRunsTwoSizesTwoJobCountsAndSubsets) {
    const auto dir = freshDir("bench-scaling");
    const Finished f = runGlassay({"bench", "--filter", kFilter, "--jobs", "1", "--size", "32x32",
                                   "--scaling", "--out", dir.string()});
    ASSERT_EQ(f.exitCode, 0) << f.out << f.err;
    EXPECT_NE(f.out.find("scaling:"), std::string::npos) << f.out;
    EXPECT_NE(f.out.find("4x pixels"), std::string::npos) << f.out;
    const nlohmann::json j = readJson(dir / "bench.json");
    const nlohmann::json& s = j.at("scaling");
    ASSERT_EQ(s.at("grid").size(), 4u);
    EXPECT_EQ(s.at("grid")[0].at("width"), 32);
    EXPECT_EQ(s.at("grid")[2].at("width"), 64);
    EXPECT_EQ(s.at("subsets").size(), 3u);
}

TEST(Bench, WorkersCanBeExecdInsteadOfForked) {
    const auto dir = freshDir("bench-exec");
    const Finished f = runGlassay({"bench", "--filter", kFilter, "--jobs", "1", "--size", "32x32",
                                   "--spawn", "exec", "--out", dir.string()});
    ASSERT_EQ(f.exitCode, 0) << f.out << f.err;
    EXPECT_EQ(readJson(dir / "bench.json").at("run").at("spawn"), "exec");
    EXPECT_NE(f.out.find("workers exec'd"), std::string::npos) << f.out;
}

TEST(Bench, AFilterThatMatchesNothingIsAUsageError) {
    const Finished f =
        runGlassay({"bench", "--filter", "no.such.case", "--out", freshDir("bench-none").string()});
    EXPECT_EQ(f.exitCode, 2) << f.out << f.err;
}

}  // namespace
}  // namespace glassay::testing
