// glassay's --gtest_list_tests and run output have the line shapes of a real GoogleTest binary
// (gtest_sample, built from Debian's googletest), and a filter that matches nothing is no error
// for either.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>

#include "glassay_process.hpp"

namespace glassay::testing {
namespace {

// GoogleTest's console lines, by shape. A line in brackets must be one of these.
const std::vector<std::pair<std::string, std::regex>>& shapes() {
    static const std::vector<std::pair<std::string, std::regex>> all = {
        {"filter note", std::regex(R"(Note: Google Test filter = \S*)")},
        {"running", std::regex(R"(\[==========\] Running \d+ tests? from \d+ test suites?\.)")},
        {"set-up", std::regex(R"(\[----------\] Global test environment set-up\.)")},
        {"suite start", std::regex(R"(\[----------\] \d+ tests? from \S+)")},
        {"run", std::regex(R"(\[ RUN      \] \S+)")},
        {"ok", std::regex(R"(\[       OK \] \S+ \(\d+ ms\))")},
        {"failed", std::regex(R"(\[  FAILED  \] \S+ \(\d+ ms\))")},
        {"skipped", std::regex(R"(\[  SKIPPED \] \S+ \(\d+ ms\))")},
        {"suite end", std::regex(R"(\[----------\] \d+ tests? from \S+ \(\d+ ms total\))")},
        {"tear-down", std::regex(R"(\[----------\] Global test environment tear-down)")},
        {"ran",
         std::regex(R"(\[==========\] \d+ tests? from \d+ test suites? ran\. \(\d+ ms total\))")},
        {"passed count", std::regex(R"(\[  PASSED  \] \d+ tests?\.)")},
        {"skipped list", std::regex(R"(\[  SKIPPED \] \d+ tests?, listed below:)")},
        {"skipped name", std::regex(R"(\[  SKIPPED \] \S+)")},
        {"failed list", std::regex(R"(\[  FAILED  \] \d+ tests?, listed below:)")},
        {"failed name", std::regex(R"(\[  FAILED  \] \S+)")},
        {"failed total", std::regex(R"( ?\d+ FAILED TESTS?)")},
        {"group", std::regex(R"([^\s.]\S*\.)")},
        {"test", std::regex(R"(  [^\s.]+)")},
        {"blank", std::regex("")},
    };
    return all;
}

// The shape of each line; "text" for a test's own output (messages, failure details).
std::vector<std::string> shapesOf(const std::string& output) {
    std::vector<std::string> out;
    std::istringstream in(output);
    for (std::string line; std::getline(in, line);) {
        std::string shape = "text";
        for (const auto& [name, re] : shapes())
            if (std::regex_match(line, re)) {
                shape = name;
                break;
            }
        if (shape == "text" && !line.empty() && line[0] == '[') shape = "unknown: " + line;
        out.push_back(shape);
    }
    return out;
}

std::set<std::string> distinct(const std::vector<std::string>& v) {
    return {v.begin(), v.end()};
}

Finished runSample(const std::vector<std::string>& args) {
    std::string command = GTEST_SAMPLE;
    for (const std::string& a : args) command += " '" + a + "'";
    Finished f;
    FILE* p = popen((command + " 2>/dev/null").c_str(), "r");
    char buf[4096];
    for (std::size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) f.out.append(buf, n);
    const int status = pclose(p);
    f.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return f;
}

const std::vector<std::string> kGlassayCases = {
    "--api",    "gl,gles1", "--filter", "cubemap.limits.*", "--filter", "gles1.cubemap.limits.*",
    "--images", "none"};

Finished runGlassayGtest(const std::string& gtestFlag, const std::string& dir) {
    std::vector<std::string> args = kGlassayCases;
    args.push_back("--out");
    args.push_back(dir);
    args.push_back(gtestFlag);
    return runGlassay(args, withFaults("cube-seamless-ignored"));
}

TEST(GtestShapes, ListingIsGroupsAndIndentedTestsOnly) {
    const Finished real = runSample({"--gtest_list_tests"});
    const Finished mine = runGlassayGtest("--gtest_list_tests", freshDir("shapes-list").string());
    ASSERT_EQ(real.exitCode, 0);
    ASSERT_EQ(mine.exitCode, 0) << mine.err;
    EXPECT_EQ(distinct(shapesOf(real.out)), (std::set<std::string>{"group", "test"})) << real.out;
    EXPECT_EQ(distinct(shapesOf(mine.out)), (std::set<std::string>{"group", "test"})) << mine.out;
    // Each suite once, with all its tests, as GoogleTest lists them.
    EXPECT_EQ(mine.out,
              "cubemap.limits.\n  max_texture_size\n  max_size_face_definable\n"
              "  faces_must_be_square\n  texgen_modes\n  seamless_toggle\n"
              "gles1.cubemap.limits.\n  max_texture_size\n  faces_must_be_square\n"
              "  texgen_modes\n");
}

TEST(GtestShapes, RunLinesHaveTheShapesOfARealGoogleTestBinary) {
    const Finished real = runSample({"--gtest_filter=Sample.*"});
    const Finished mine = runGlassayGtest("--gtest_filter=*", freshDir("shapes-run").string());
    // Both report the failing test in their exit status.
    EXPECT_EQ(real.exitCode, 1);
    EXPECT_EQ(mine.exitCode, 1) << mine.err;
    const std::set<std::string> realShapes = distinct(shapesOf(real.out));
    const std::set<std::string> mineShapes = distinct(shapesOf(mine.out));
    for (const std::string& s : realShapes)
        EXPECT_EQ(s.rfind("unknown", 0), std::string::npos) << "the shapes miss " << s;
    // Every shape glassay prints, a real binary prints too, and all the status lines appear.
    for (const std::string& s : mineShapes)
        EXPECT_TRUE(realShapes.count(s)) << s << "\n" << mine.out;
    for (const char* s : {"run", "ok", "failed", "skipped", "running", "ran", "passed count"})
        EXPECT_TRUE(mineShapes.count(s)) << s << "\n" << mine.out;
    // The order of the frame: a test's own lines sit between its RUN and its status line.
    EXPECT_NE(mine.out.find("[ RUN      ] cubemap.limits.seamless_toggle\nIsEnabled("),
              std::string::npos)
        << mine.out;
}

TEST(GtestShapes, AFilterThatMatchesNothingRunsNothingAndExitsZero) {
    const Finished real = runSample({"--gtest_filter=nothing.matches"});
    const auto dir = freshDir("shapes-none") / "report";
    const Finished mine = runGlassayGtest("--gtest_filter=nothing.matches", dir.string());
    EXPECT_EQ(real.exitCode, 0);
    EXPECT_EQ(mine.exitCode, 0) << mine.err;
    EXPECT_EQ(shapesOf(mine.out), shapesOf(real.out)) << mine.out << "\n---\n" << real.out;
    EXPECT_FALSE(std::filesystem::exists(dir));  // nothing ran, nothing written
}

}  // namespace
}  // namespace glassay::testing
