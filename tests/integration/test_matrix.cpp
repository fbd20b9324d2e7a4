// `glassay matrix` end to end: two real runs, one under a fault that fails some stencil cases,
// side by side; its JSON says which cases differ, its links resolve, its page embeds no image;
// bad input is one line and exit 2.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>

#include "glassay_process.hpp"

namespace glassay::testing {
namespace {

namespace fs = std::filesystem;

// One clean run and one where stencil-bad-func-accepted fails three stencil.limits.invalid_enums*
// cases and stencil-write-mask-ignored stencil.readback.scissored_clears (which has images),
// made once for every test here.
class Matrix : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        root_ = new fs::path(freshDir("matrix"));
        const std::vector<std::string> args = {"--filter",           "stencil.limits.*", "--filter",
                                               "stencil.readback.*", "--jobs",           "1"};
        const auto run = [&](const fs::path& dir, const Env& env) {
            std::vector<std::string> all = {"run", "--out", dir.string()};
            all.insert(all.end(), args.begin(), args.end());
            const Finished f = runGlassay(all, env);
            ASSERT_TRUE(f.exitCode == 0 || f.exitCode == 1) << f.out << f.err;
        };
        run(*root_ / "clean", {{"GALLIUM_DRIVER", "llvmpipe"}});
        Env faulty = withFaults("stencil-bad-func-accepted,stencil-write-mask-ignored");
        faulty.push_back({"GALLIUM_DRIVER", "llvmpipe"});
        run(*root_ / "faulty", faulty);
    }
    static void TearDownTestSuite() {
        fs::remove_all(*root_);
        delete root_;
    }
    static const fs::path& root() { return *root_; }

  private:
    static inline fs::path* root_ = nullptr;
};

// Every href of the page, as written (relative, percent-encoded, maybe with a #fragment).
std::vector<std::string> hrefs(const std::string& page) {
    std::vector<std::string> out;
    const std::regex href("href=\"([^\"]*)\"");
    for (auto it = std::sregex_iterator(page.begin(), page.end(), href);
         it != std::sregex_iterator(); ++it)
        out.push_back((*it)[1]);
    return out;
}

std::string decoded(const std::string& url) {
    std::string out;
    for (std::size_t i = 0; i < url.size(); ++i) {
        if (url[i] == '%' && i + 2 < url.size()) {
            out += static_cast<char>(std::stoi(url.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += url[i];
        }
    }
    return out;
}

TEST_F(Matrix, TheFaultyRunsFailuresAreTheDifferencesAndEveryLinkResolves) {
    const fs::path out = root() / "out";
    const Finished f =
        runGlassay({"matrix", "clean=" + (root() / "clean").string(),
                    "faulty=" + (root() / "faulty").string(), "--out", out.string()});
    ASSERT_EQ(f.exitCode, 0) << f.out << f.err;
    // Exactly the cases that pass on the clean run and fail on the faulty one, among them those
    // the faults are known to break.
    const nlohmann::json clean = readJson(root() / "clean/results.json");
    const nlohmann::json faulty = readJson(root() / "faulty/results.json");
    std::set<std::string> expected;
    for (const auto& c : faulty["cases"])
        if (c["status"] == "fail" && findCase(clean, c["id"])["status"] == "pass")
            expected.insert(c["id"].get<std::string>());
    for (const char* id : {"stencil.limits.invalid_enums", "stencil.limits.invalid_enums_gl20",
                           "stencil.limits.invalid_enums_ati", "stencil.readback.scissored_clears"})
        EXPECT_EQ(expected.count(id), 1u) << id;
    EXPECT_NE(f.out.find(fmt::format("{0} cases differ between runs: {0} fail only on faulty",
                                     expected.size())),
              std::string::npos)
        << f.out;

    const nlohmann::json j = readJson(out / "matrix.json");
    EXPECT_EQ(j["schema"], "glassay.matrix.v1");
    std::set<std::string> differing;
    for (const auto& d : j["differences"]) {
        differing.insert(d["id"].get<std::string>());
        EXPECT_EQ(d["kind"], "fails_only_on") << d.dump();
        EXPECT_EQ(d["runs"], nlohmann::json({"faulty"}));
        EXPECT_EQ(d["statuses"], nlohmann::json({"pass", "fail"})) << d.dump();
    }
    EXPECT_EQ(differing, expected);

    const std::string page = readText(out / "index.html");
    EXPECT_EQ(page.find("data:image"), std::string::npos);
    std::size_t caseLinks = 0;
    for (const std::string& href : hrefs(page)) {
        const std::string path = decoded(href.substr(0, href.find('#')));
        EXPECT_TRUE(fs::is_regular_file(out / path)) << href;
        if (href.find("index.html#case-") == std::string::npos) continue;
        ++caseLinks;
        // The anchor is the block of that case on the run's own page.
        const std::string anchor = href.substr(href.find('#') + 1);
        const std::string runPage = readText(out / path);
        const auto at = runPage.find("id=\"" + anchor + "\"");
        ASSERT_NE(at, std::string::npos) << href;
        const auto id = runPage.find("<h3 class=\"case-id\">", at);
        EXPECT_LT(id - at, 300u) << href;
    }
    EXPECT_GT(caseLinks, 0u);
    // The images of the failing case on both runs: linked, never embedded.
    for (const char* run : {"clean", "faulty"})
        EXPECT_NE(page.find(std::string(run) + "/cases/stencil.readback.scissored_clears/"),
                  std::string::npos)
            << run;
}

TEST_F(Matrix, ARunWithoutResultsIsOneLineAndExitTwo) {
    const fs::path empty = root() / "empty";
    fs::create_directories(empty);
    const Finished f = runGlassay(
        {"matrix", (root() / "clean").string(), empty.string(), "--out", (root() / "o2").string()});
    EXPECT_EQ(f.exitCode, 2);
    EXPECT_EQ(f.err, "glassay: " + empty.string() +
                         ": no results.json (not a glassay report directory)\n");
    EXPECT_FALSE(fs::exists(root() / "o2"));  // nothing written
}

TEST_F(Matrix, GarbageJsonIsOneLineNamingTheFileAndExitTwo) {
    const fs::path garbage = root() / "garbage";
    fs::create_directories(garbage);
    std::ofstream(garbage / "results.json") << "{\"schema\": \"glassay.results.v1\", \"cases\": [";
    const Finished f = runGlassay({"matrix", (root() / "clean").string(), garbage.string(), "--out",
                                   (root() / "o3").string()});
    EXPECT_EQ(f.exitCode, 2);
    EXPECT_EQ(
        f.err.rfind("glassay: " + (garbage / "results.json").string() + ": not valid JSON", 0), 0u)
        << f.err;
    EXPECT_EQ(std::count(f.err.begin(), f.err.end(), '\n'), 1) << f.err;
}

TEST_F(Matrix, AnOutThatIsOneOfTheRunsIsRefused) {
    const Finished f =
        runGlassay({"matrix", (root() / "clean").string(), (root() / "faulty").string(), "--out",
                    (root() / "faulty").string() + "/"});
    EXPECT_EQ(f.exitCode, 2) << f.out;
    EXPECT_NE(f.err.find("is the run directory"), std::string::npos) << f.err;
    EXPECT_EQ(std::count(f.err.begin(), f.err.end(), '\n'), 1) << f.err;
}

}  // namespace
}  // namespace glassay::testing
