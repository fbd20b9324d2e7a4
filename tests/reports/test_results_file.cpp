// results.json on disk: writing, reading back, and one-line errors that name the file.
#include <fstream>

#include <gtest/gtest.h>

#include "reports/writers.hpp"
#include "sample_results.hpp"
#include "temp_dir.hpp"

namespace glassay::reports {
namespace {

using testing::TempDir;

void writeText(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

std::string readError(const std::filesystem::path& file) {
    try {
        readResultsJson(file);
    } catch (const ResultsError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(ResultsFile, WriteThenRead) {
    TempDir dir;
    writeResultsJson(dir.path(), testing::makeSampleResults());
    const RunResults back = readResultsJson(dir.path() / "results.json");
    EXPECT_EQ(back.cases.size(), 6u);
    EXPECT_EQ(back.cases[1].status, Status::Fail);
    EXPECT_EQ(back.environment.gl_renderer, testing::makeSampleResults().environment.gl_renderer);
}

TEST(ResultsFile, MissingFileIsNamed) {
    TempDir dir;
    const auto file = dir.path() / "nope.json";
    EXPECT_EQ(readError(file), file.string() + ": cannot open: No such file or directory");
}

TEST(ResultsFile, DirectoryIsRejected) {
    TempDir dir;
    EXPECT_EQ(readError(dir.path()),
              dir.path().string() + ": is a directory, not a results.json file");
}

TEST(ResultsFile, NotJsonIsNamed) {
    TempDir dir;
    const auto file = dir.path() / "results.json";
    writeText(file, "{\"schema\": ");
    const std::string message = readError(file);
    EXPECT_TRUE(message.starts_with(file.string() + ": not valid JSON: ")) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_EQ(message.find("[json.exception"), std::string::npos) << message;

    writeText(file, "");
    EXPECT_TRUE(readError(file).starts_with(file.string() + ": not valid JSON: "));
}

TEST(ResultsFile, SchemaErrorsArePrefixedWithTheFile) {
    TempDir dir;
    const auto file = dir.path() / "results.json";
    nlohmann::json j = toJson(testing::makeSampleResults());
    j["cases"][3]["status"] = "bogus";
    writeText(file, j.dump());
    EXPECT_EQ(readError(file), file.string() + ": cases[3].status: unknown status 'bogus'");

    writeText(file, R"({"schema": "other"})");
    EXPECT_EQ(readError(file),
              file.string() + ": schema: expected 'glassay.results.v1', got 'other'");
}

}  // namespace
}  // namespace glassay::reports
