// The matrix of several runs: how a case's statuses are classified, how columns are named, how
// runs of other schemas are read, and what the page and the JSON hold (links, never images).
#include <gtest/gtest.h>

#include "page_checks.hpp"
#include "reports/matrix_model.hpp"
#include "reports/writers.hpp"
#include "sample_results.hpp"
#include "temp_dir.hpp"

namespace glassay::reports {
namespace {

using namespace testing;  // the sample runs and the page checks
using enum Status;
using Cells = std::vector<std::optional<Status>>;

const std::vector<std::string> kNames = {"A", "B", "C", "D"};

// Each column another build: its own GL version.
std::vector<Build> builds(const std::vector<std::string>& drivers) {
    std::vector<Build> out;
    for (const std::string& d : drivers) out.push_back({d, "Mesa " + std::to_string(out.size())});
    return out;
}

std::string classified(const Cells& cells, const std::vector<std::string>& drivers) {
    const auto d = classifyCase(cells, builds(drivers));
    return d ? differenceText(*d, kNames) : "same";
}

TEST(MatrixClassify, TheSameEverywhereIsNoDifference) {
    EXPECT_EQ(classified({Pass, Pass, Pass}, {"x", "y", "z"}), "same");
    EXPECT_EQ(classified({Fail, Fail}, {"x", "y"}), "same");
    EXPECT_EQ(classified({std::nullopt, std::nullopt}, {"x", "y"}), "same");
}

TEST(MatrixClassify, OneFailingDriverAmongOthers) {
    EXPECT_EQ(classified({Pass, Pass, Fail}, {"llvmpipe", "softpipe", "zink"}), "fails only on C");
    EXPECT_EQ(classified({Pass, Crash, Warn}, {"x", "y", "z"}), "fails only on B");
    // Two drivers: which one is worse, not a "fix" between unrelated drivers.
    EXPECT_EQ(classified({Fail, Pass}, {"llvmpipe", "zink"}), "fails only on A");
    EXPECT_EQ(classified({Fail, Fail, Pass}, {"x", "y", "z"}), "passes only on C");
}

TEST(MatrixClassify, OneDriverAcrossBuildsIsAFixOrARegression) {
    const std::vector<Build> twoBuilds = {{"llvmpipe", "22.3.6"}, {"llvmpipe", "25.0.7"}};
    const auto text = [](const std::optional<Difference>& d) {
        return d ? differenceText(*d, kNames) : "same";
    };
    EXPECT_EQ(text(classifyCase({Fail, Pass}, twoBuilds)), "fixed between 22.3.6 and 25.0.7");
    EXPECT_EQ(text(classifyCase({Pass, Fail}, twoBuilds)), "regressed between 22.3.6 and 25.0.7");
    // Two drivers, each in two releases: the release is what changed.
    EXPECT_EQ(text(classifyCase({Fail, Fail, Pass, Pass}, {{"llvmpipe", "22.3.6"},
                                                           {"softpipe", "22.3.6"},
                                                           {"llvmpipe", "25.0.7"},
                                                           {"softpipe", "25.0.7"}})),
              "fixed between 22.3.6 and 25.0.7");
    // Another driver beside the newer build: the two builds either side of the switch decide.
    const std::vector<Build> withZink = {
        {"llvmpipe", "22.3.6"}, {"llvmpipe", "25.0.7"}, {"zink", "25.0.7"}};
    EXPECT_EQ(text(classifyCase({Pass, Fail, Fail}, withZink)),
              "regressed between 22.3.6 and 25.0.7");
    EXPECT_EQ(text(classifyCase({Pass, Pass, Fail}, withZink)), "fails only on C");
    // One build twice (another backend, another environment): not a change of the driver.
    const auto same =
        classifyCase({Pass, Fail}, {{"llvmpipe", "4.5 Mesa 25"}, {"llvmpipe", "4.5 Mesa 25"}});
    EXPECT_EQ(differenceText(*same, kNames), "fails only on B");
    // Three builds: the switch names the two builds it lies between.
    EXPECT_EQ(classified({Pass, Fail, Fail}, {"llvmpipe", "llvmpipe", "llvmpipe"}),
              "regressed between A and B");
    // Other drivers on either side: which fail, whatever their order.
    EXPECT_EQ(classified({Pass, Pass, Fail, Fail}, {"w", "x", "y", "z"}), "fails only on C and D");
}

TEST(MatrixClassify, AnExpectedFailureIsStillAFailure) {
    EXPECT_EQ(classified({Pass, ExpectedFail, Pass}, {"x", "y", "z"}), "fails only on B");
    EXPECT_EQ(classified({UnexpectedPass, Fail, Fail}, {"x", "y", "z"}), "passes only on A");
    // The same failure, baselined on one run only: the gate's reading differs, not the driver's.
    EXPECT_EQ(classified({Fail, ExpectedFail, Fail}, {"x", "y", "z"}), "expected_fail only on B");
}

TEST(MatrixClassify, StatusesThatAreNeitherPassNorFail) {
    EXPECT_EQ(classified({Pass, Warn, Pass}, {"x", "y", "z"}), "warn only on B");
    EXPECT_EQ(classified({Warn, Pass}, {"x", "y"}), "warn only on A");  // the worse of two
    EXPECT_EQ(classified({Warn, Pass, Warn, Warn}, {"w", "x", "y", "z"}),
              "warn only on A, C and D");
    EXPECT_EQ(classified({Pass, Warn, Flake}, {"x", "y", "z"}), "differs");
    // The runs that fail, named, wherever they are.
    EXPECT_EQ(classified({Fail, Pass, Fail, Pass}, {"w", "x", "y", "z"}), "fails only on A and C");
}

TEST(MatrixClassify, NotRunAndSkippedAreCoverageNotFailures) {
    const auto d = classifyCase({Pass, std::nullopt, Skip}, builds({"x", "y", "z"}));
    ASSERT_TRUE(d);
    EXPECT_EQ(d->kind, DifferenceKind::Coverage);
    EXPECT_EQ(d->runs, (std::vector<std::size_t>{1, 2}));
    EXPECT_EQ(differenceText(*d, kNames), "skipped or not run on B and C");
    // A failure on the one run that ran it: nothing to compare it with.
    EXPECT_EQ(classifyCase({Fail, std::nullopt}, builds({"x", "y"}))->kind,
              DifferenceKind::Coverage);
    // Absent is not failing: the runs that ran it decide.
    EXPECT_EQ(classified({Pass, std::nullopt, Fail}, {"x", "y", "z"}), "fails only on C");
}

TEST(MatrixClassify, CountsAgreeWithTheVerb) {
    Difference d;
    d.kind = DifferenceKind::FailsOnlyOn, d.runs = {2};
    EXPECT_EQ(differenceText(d, kNames, 2), "fail only on C");
    d.kind = DifferenceKind::PassesOnlyOn, d.runs = {0};
    EXPECT_EQ(differenceText(d, kNames, 3), "pass only on A");
    d.kind = DifferenceKind::FailsOnlyOn, d.runs = {0, 1, 2, 3, 4};
    EXPECT_EQ(differenceText(d, {"A", "B", "C", "D", "E"}), "fails only on 5 runs");
}

TEST(MatrixNames, DriverAndMesaVersionFromTheDriversStrings) {
    EXPECT_EQ(driverName("llvmpipe (LLVM 15.0.6, 256 bits)"), "llvmpipe");
    EXPECT_EQ(driverName("zink Vulkan 1.4(llvmpipe (LLVM 15.0.6, 256 bits) (MESA_LLVMPIPE))"),
              "zink");
    EXPECT_EQ(driverName("softpipe"), "softpipe");
    EXPECT_EQ(driverName("AMD Radeon RX 6800 (navi21, LLVM 15.0.6, DRM 3.49)"),
              "AMD Radeon RX 6800");
    EXPECT_EQ(mesaVersion("4.5 (Compatibility Profile) Mesa 25.0.7-2~bpo12+1"), "25.0.7");
    EXPECT_EQ(mesaVersion("OpenGL ES 3.2 Mesa 24.1.0-devel (git-1a2b3c)"), "24.1.0-devel");
    EXPECT_EQ(mesaVersion("2.1 Mesa 22.3.6"), "22.3.6");
    EXPECT_EQ(mesaVersion("4.6.0 NVIDIA 535.54.03"), "");
}

MatrixRun runOf(std::string renderer, std::string glVersion, std::string backend, std::string dir) {
    MatrixRun run;
    run.renderer = std::move(renderer);
    run.glVersion = std::move(glVersion);
    run.backend = std::move(backend);
    run.dir = std::move(dir);
    return run;
}

TEST(MatrixNames, DefaultsGivenNamesAndCollisions) {
    std::vector<MatrixRun> runs = {
        runOf("llvmpipe (LLVM 15)", "4.5 Mesa 25.0.7-2", "egl", "/runs/25-llvmpipe-egl"),
        runOf("llvmpipe (LLVM 15)", "4.5 Mesa 25.0.7-2", "egl", "/runs/again/"),
        runOf("zink Vulkan 1.4(x)", "4.6 Mesa 25.0.7", "egl", "/runs/zink"),
        runOf("softpipe", "3.3 Mesa 22.3.6", "osmesa", "/runs/sp"),
        runOf("", "", "", "/runs/unknown")};
    nameColumns(runs, {"", "", "", "old softpipe", ""});
    EXPECT_EQ(runs[0].name, "25-llvmpipe-egl");  // the default collides: the directory's name
    EXPECT_EQ(runs[1].name, "again");
    EXPECT_EQ(runs[2].name, "zink 25.0.7 egl");
    EXPECT_EQ(runs[3].name, "old softpipe");
    EXPECT_EQ(runs[4].name, "unknown");  // nothing known about the driver

    std::vector<MatrixRun> same = {runOf("x", "", "", "/a/run"), runOf("x", "", "", "/b/run")};
    nameColumns(same, {});
    EXPECT_EQ(same[0].name, "run");
    EXPECT_EQ(same[1].name, "run (2)");
    EXPECT_THROW(nameColumns(same, {"n", "n"}), std::invalid_argument);
}

// A run directory with results.json (and index.html, so that cases link) from `r`.
void writeRun(const std::filesystem::path& dir, const RunResults& r) {
    std::filesystem::create_directories(dir);
    writeResultsJson(dir, r);
    writeHtml(dir, r);
}

TEST(MatrixRuns, AnotherSchemaIsReadPartiallyAndSaysSo) {
    TempDir dir;
    RunResults r = makeSampleResults();
    nlohmann::json j = toJson(r);
    j["schema"] = "glassay.results.v2";
    j["cases"][0]["status"] = "not_yet_invented";
    writeFileAtomically(dir.path() / "results.json", j.dump());
    const MatrixRun run = loadMatrixRun(dir.path());
    EXPECT_NE(run.partial.find("schema"), std::string::npos) << run.partial;
    ASSERT_EQ(run.cases.size(), r.cases.size());
    EXPECT_FALSE(run.cases[0].status);
    EXPECT_EQ(run.cases[0].statusText, "not_yet_invented");
    EXPECT_EQ(run.cases[1].status, Fail);
    EXPECT_EQ(run.renderer, r.environment.gl_renderer);

    std::vector<MatrixRun> runs;
    runs.push_back(run);
    runs.push_back(loadMatrixRun(dir.path()));
    runs[1].schema = std::string(kResultsSchema), runs[1].partial.clear();
    runs[1].glassayVersion = "0.2.0";
    nameColumns(runs, {"new", "old"});
    const Matrix m = buildMatrix(std::move(runs));
    EXPECT_EQ(m.columnNotes[0],
              "glassay 0.1.0, not 0.2.0 like the newest run here; schema glassay.results.v2, "
              "read partially");
    EXPECT_EQ(m.columnNotes[1], "");
    // Visibly, in the column's head.
    const std::string page = renderMatrixHtml(m, dir.path() / "out", "test");
    EXPECT_TRUE(containsAll(page, {"<th class=\"note-col\">new<br><span class=\"note\">glassay "
                                   "0.1.0, not 0.2.0 like the newest run here; schema "
                                   "glassay.results.v2, read partially</span></th>"}));
}

TEST(MatrixRuns, BadInputIsOneLineNamingTheFile) {
    TempDir dir;
    try {
        loadMatrixRun(dir.path());
        FAIL() << "no results.json must throw";
    } catch (const ResultsError& e) {
        EXPECT_NE(std::string(e.what()).find("no results.json"), std::string::npos) << e.what();
    }
    writeFileAtomically(dir.path() / "results.json", "{\"cases\": [");
    try {
        loadMatrixRun(dir.path());
        FAIL() << "garbage must throw";
    } catch (const ResultsError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("results.json: not valid JSON"), std::string::npos) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos);
    }
}

TEST(MatrixPage, LinksEachCellToItsRunAndEmbedsNothing) {
    TempDir root;
    RunResults a = makeSampleResults(), b = makeSampleResults();
    a.environment.gl_renderer = kMarkupRenderer;
    b.cases[0].status = Fail;  // cubemap.faces: passes on a, fails on b
    b.cases[0].message = std::string("broke ") + kMarkupRenderer;
    writeRun(root.path() / "a", a);
    writeRun(root.path() / "b", b);
    std::filesystem::create_directories(root.path() / "a/cases/cubemap.faces");
    writePng(root.path() / "a/cases/cubemap.faces/actual.png", core::Image8(4, 4, 4, 9));

    std::vector<MatrixRun> runs = {loadMatrixRun(root.path() / "a"),
                                   loadMatrixRun(root.path() / "b")};
    nameColumns(runs, {"<i>first</i>", ""});
    const Matrix m = buildMatrix(std::move(runs));
    const std::filesystem::path out = root.path() / "out";
    std::filesystem::create_directories(out);
    writeMatrix(out, m, "test");
    const std::string page = fileBytes(out / "index.html");

    ASSERT_EQ(m.differences.size(), 1u);
    EXPECT_EQ(m.headline,
              "1 case differs between runs: 1 fails only on llvmpipe 22.3.6 osmesa; start with "
              "cubemap.faces.");
    EXPECT_EQ(page.find("data:image"), std::string::npos);
    EXPECT_EQ(page.find("<script>document"), std::string::npos);
    EXPECT_EQ(page.find("<i>first"), std::string::npos);
    EXPECT_TRUE(containsAll(page, {"&lt;i&gt;first&lt;/i&gt;", "broke &lt;script&gt;",
                                   "href=\"../a/cases/cubemap.faces/actual.png\">actual</a>",
                                   "href=\"../b/index.html#case-", "Content-Security-Policy"}));
    const nlohmann::json j = nlohmann::json::parse(fileBytes(out / "matrix.json"));
    EXPECT_EQ(j["schema"], kMatrixSchema);
    EXPECT_EQ(j["differences"][0]["kind"], "fails_only_on");
    EXPECT_EQ(j["differences"][0]["statuses"], nlohmann::json({"pass", "fail"}));
    EXPECT_EQ(j["runs"][0]["name"], "<i>first</i>");  // JSON keeps the text as it is
}

}  // namespace
}  // namespace glassay::reports
