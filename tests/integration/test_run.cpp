// `glassay run` end to end on the real drivers of this machine.
#include <gtest/gtest.h>

#include "glassay_process.hpp"
#include "reports/writers.hpp"

namespace glassay::testing {
namespace {

// results.json without what legitimately changes between runs: times and the start date.
nlohmann::json withoutTimes(nlohmann::json j) {
    j["environment"].erase("started");
    j["environment"].erase("duration_s");
    for (auto& c : j["cases"]) {
        c.erase("duration_s");
        c.erase("timing");
        for (auto& a : c["attempts"]) a.erase("duration_s");
        for (auto it = c["metrics"].begin(); it != c["metrics"].end();)
            it = reports::isTimeMetric(it.key()) ? c["metrics"].erase(it) : std::next(it);
        if (!c.contains("plots")) continue;
        for (auto it = c["plots"].begin(); it != c["plots"].end();)
            it = (*it)["times"].get<bool>() ? c["plots"].erase(it) : std::next(it);
    }
    return j;
}

// Every case passes or skips on Mesa's software drivers, but for the genuine deviations listed
// in the driver's baseline (docs/findings.md), which must still fail as listed.
void expectTheSuiteMeetsItsBaseline(const std::string& driver, const std::string& backend) {
    const auto dir = freshDir("suite-" + driver + "-" + backend);
    const std::string baseline = std::string(GLASSAY_BASELINES) + "/" + driver + "-fails.txt";
    const Finished f =
        runGlassay({"run", "--backend", backend, "--out", dir.string(), "--baseline", baseline,
                    "--jobs", "2"},
                   {{"GALLIUM_DRIVER", driver}});
    EXPECT_EQ(f.exitCode, 0) << f.out << f.err;
    const auto results = reports::readResultsJson(dir / "results.json");  // validates the schema
    EXPECT_NE(results.environment.gl_renderer.find(driver), std::string::npos);
    for (const auto& c : results.cases) {
        // warn is allowed by the spec: below a quality bar, never a violation.
        EXPECT_TRUE(c.status == reports::Status::Pass || c.status == reports::Status::Skip ||
                    c.status == reports::Status::Warn || c.status == reports::Status::ExpectedFail)
            << c.id << ": " << reports::toString(c.status) << ": " << c.message;
    }
}

TEST(Run, TheWholeSuiteMeetsItsBaselineOnLlvmpipe) {
    expectTheSuiteMeetsItsBaseline("llvmpipe", "osmesa");
}
TEST(Run, TheWholeSuiteMeetsItsBaselineOnSoftpipe) {
    expectTheSuiteMeetsItsBaseline("softpipe", "osmesa");
}
TEST(Run, TheWholeSuiteMeetsItsBaselineOnLlvmpipeThroughEgl) {
    expectTheSuiteMeetsItsBaseline("llvmpipe", "egl");
}

TEST(Run, TheWholeSuiteMeetsItsBaselineOnSoftpipeThroughEgl) {
    expectTheSuiteMeetsItsBaseline("softpipe", "egl");
}

TEST(Run, ARunWritesEveryOutput) {
    const auto dir = freshDir("clean");
    const Finished f = runGlassay({"run", "--out", dir.string(), "--filter", "*.limits.*"});
    ASSERT_EQ(f.exitCode, 0) << f.out << f.err;
    EXPECT_NE(f.out.find("report: " + (dir / "index.html").string()), std::string::npos) << f.out;
    const auto results = reports::readResultsJson(dir / "results.json");
    EXPECT_EQ(results.environment.backend, "osmesa");
    EXPECT_FALSE(results.environment.extensions.empty());
    EXPECT_TRUE(results.environment.limits.contains("MAX_CUBE_MAP_TEXTURE_SIZE"));
    // list names every API's cases; OSMesa runs desktop GL's and the core profile's.
    const Finished list = runGlassay({"list", "--api", "gl,glcore", "--filter", "*.limits.*"});
    EXPECT_EQ(std::count(list.out.begin(), list.out.end(), '\n'),
              static_cast<long>(results.cases.size()));
    EXPECT_TRUE(std::filesystem::exists(dir / "index.html"));
    EXPECT_TRUE(std::filesystem::exists(dir / "junit.xml"));
    EXPECT_TRUE(std::filesystem::exists(dir / "failures.txt"));
    EXPECT_TRUE(std::filesystem::exists(dir / "cases/stencil.limits.clear_readback/actual.png"));
    EXPECT_TRUE(
        std::filesystem::exists(dir / "cases/stencil.limits.clear_readback/difference.exr"));
}

TEST(Run, WorkersInheritTheEnvironmentThatPicksTheDriver) {
    const auto dir = freshDir("softpipe");
    const Finished f = runGlassay({"run", "--out", dir.string(), "--filter", "stencil.limits.*"},
                                  {{"GALLIUM_DRIVER", "softpipe"}});
    ASSERT_EQ(f.exitCode, 0) << f.out << f.err;
    const auto j = readJson(dir / "results.json");
    EXPECT_EQ(j["environment"]["gl_renderer"], "softpipe");
}

// One worker reuses every reference result it can (the memo); two workers without the memo
// compute each one anew: the results must be the same, which shows the memo's keys hold every
// input its computations read.
TEST(Run, TheSameDriverGivesTheSameResultsApartFromTimesWithOrWithoutTheMemo) {
    const auto a = freshDir("det-a"), b = freshDir("det-b");
    const std::string baseline = std::string(GLASSAY_BASELINES) + "/llvmpipe-fails.txt";
    ASSERT_EQ(runGlassay({"run", "--out", a.string(), "--jobs", "1", "--baseline", baseline},
                         {{"GALLIUM_DRIVER", "llvmpipe"}})
                  .exitCode,
              0);
    ASSERT_EQ(runGlassay({"run", "--out", b.string(), "--jobs", "2", "--baseline", baseline},
                         {{"GALLIUM_DRIVER", "llvmpipe"}, {"GLASSAY_REFERENCE_MEMO", "off"}})
                  .exitCode,
              0);
    EXPECT_EQ(withoutTimes(readJson(a / "results.json")).dump(2),
              withoutTimes(readJson(b / "results.json")).dump(2));
}

// --images failing: the verdicts are those of a run that keeps every image; only the cases that
// do not pass keep theirs, and the report says so.
TEST(Run, ImagesFailingKeepsOnlyTheImagesOfCasesThatDoNotPass) {
    const auto all = freshDir("images-all"), failing = freshDir("images-failing");
    const std::vector<std::string> filter = {
        "--filter", "cubemap.edge_filter.*", "--filter", "stencil.volume.zpass*", "--jobs", "2"};
    auto args = [&](const std::filesystem::path& dir, const std::string& images) {
        std::vector<std::string> a = {"run", "--out", dir.string(), "--images", images};
        a.insert(a.end(), filter.begin(), filter.end());
        return a;
    };
    const Env llvmpipe = {{"GALLIUM_DRIVER", "llvmpipe"}};
    ASSERT_EQ(runGlassay(args(all, "all"), llvmpipe).exitCode, 1);  // the wrap findings
    ASSERT_EQ(runGlassay(args(failing, "failing"), llvmpipe).exitCode, 1);
    nlohmann::json a = withoutTimes(readJson(all / "results.json"));
    nlohmann::json f = withoutTimes(readJson(failing / "results.json"));
    EXPECT_EQ(f["images"], "failing");
    // The failing edge-filter cases keep their expected image, with what it shows.
    const auto repeat = findCase(f, "cubemap.edge_filter.repeat");
    EXPECT_TRUE(repeat["artifacts"].contains("expected")) << repeat;
    EXPECT_TRUE(repeat["captions"].contains("expected")) << repeat;
    int kept = 0, dropped = 0;
    for (std::size_t i = 0; i < a["cases"].size(); ++i) {
        nlohmann::json& ca = a["cases"][i];
        nlohmann::json& cf = f["cases"][i];
        ASSERT_EQ(ca["id"], cf["id"]);
        EXPECT_FALSE(ca["artifacts"].empty()) << ca["id"];
        // Captions follow their images: kept and dropped with them.
        if (ca["status"] == "pass") {
            EXPECT_TRUE(cf["artifacts"].empty()) << cf["id"];
            EXPECT_TRUE(cf["captions"].empty()) << cf["id"];
            ++dropped;
        } else {
            EXPECT_EQ(cf["artifacts"], ca["artifacts"]) << cf["id"];
            EXPECT_EQ(cf["captions"], ca["captions"]) << cf["id"];
            for (const auto& [name, path] : cf["artifacts"].items())
                EXPECT_TRUE(std::filesystem::exists(failing / path.get<std::string>())) << path;
            ++kept;
        }
        for (const char* key : {"artifacts", "captions"}) {
            ca.erase(key);
            cf.erase(key);
        }
    }
    EXPECT_GT(kept, 0);
    EXPECT_GT(dropped, 0);
    a.erase("images");
    f.erase("images");
    EXPECT_EQ(a.dump(2), f.dump(2));
    EXPECT_NE(readText(failing / "index.html").find("--images failing"), std::string::npos);
}

TEST(Run, FiltersSelectCasesAndNoMatchIsAUsageError) {
    const auto dir = freshDir("filter");
    const Finished f = runGlassay(
        {"run", "--out", dir.string(), "--filter", "dot3.limits.*", "--filter", "*.two_side_*"});
    ASSERT_EQ(f.exitCode, 0) << f.err;
    const auto j = readJson(dir / "results.json");
    for (const auto& c : j["cases"]) {
        const std::string id = c["id"];
        EXPECT_TRUE(id.rfind("dot3.limits.", 0) == 0 || id.find(".two_side_") != std::string::npos)
            << id;
    }
    const Finished list =
        runGlassay({"list", "--filter", "dot3.limits.*", "--filter", "*.two_side_*"});
    EXPECT_EQ(j["cases"].size(),
              static_cast<std::size_t>(std::count(list.out.begin(), list.out.end(), '\n')));
}

TEST(Report, RebuildsHtmlAndJunitFromResults) {
    const auto dir = freshDir("report");
    ASSERT_EQ(runGlassay({"run", "--out", dir.string(), "--filter", "dot3.limits.*"}).exitCode, 0);
    std::filesystem::remove(dir / "index.html");
    std::filesystem::remove(dir / "junit.xml");
    const Finished f = runGlassay({"report", dir.string()});
    EXPECT_EQ(f.exitCode, 0) << f.err;
    EXPECT_TRUE(std::filesystem::exists(dir / "index.html"));
    EXPECT_TRUE(std::filesystem::exists(dir / "junit.xml"));
}

}  // namespace
}  // namespace glassay::testing
