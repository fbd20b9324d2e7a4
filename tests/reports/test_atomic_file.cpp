// writeFileAtomically: readers see the old or the new file, never a mix; no temporaries remain.
#include <algorithm>
#include <atomic>
#include <fstream>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "reports/writers.hpp"
#include "temp_dir.hpp"

namespace glassay::reports {
namespace {

using testing::TempDir;

std::string readText(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

std::vector<std::string> entries(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

TEST(AtomicFile, CreatesAndReplaces) {
    TempDir dir;
    const auto file = dir.path() / "results.json";
    writeFileAtomically(file, "first");
    EXPECT_EQ(readText(file), "first");
    writeFileAtomically(file, "second, longer");
    EXPECT_EQ(readText(file), "second, longer");
    writeFileAtomically(file, "");
    EXPECT_EQ(readText(file), "");
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"results.json"});
}

TEST(AtomicFile, ConcurrentReaderSeesOldOrNewContentOnly) {
    TempDir dir;
    const auto file = dir.path() / "results.json";
    // Large enough that a non-atomic write would be observed half done.
    const std::string a(1 << 20, 'a'), b(1 << 19, 'b');
    writeFileAtomically(file, a);

    std::atomic<bool> done{false};
    std::atomic<int> reads{0}, torn{0};
    std::thread reader([&] {
        while (!done) {
            const std::string seen = readText(file);
            if (seen != a && seen != b) ++torn;
            ++reads;
        }
    });
    for (int i = 0; i < 60; ++i) writeFileAtomically(file, i % 2 ? a : b);
    done = true;
    reader.join();
    EXPECT_EQ(torn, 0) << "of " << reads << " reads";
    EXPECT_GT(reads, 0);
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"results.json"});
}

TEST(AtomicFile, MissingDirectoryThrowsNamingThePathAndCreatesNothing) {
    TempDir dir;
    const auto file = dir.path() / "missing" / "results.json";
    try {
        writeFileAtomically(file, "x");
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "missing"));
    EXPECT_TRUE(entries(dir.path()).empty());
}

TEST(AtomicFile, FailedRenameRemovesTheTemporary) {
    TempDir dir;
    // A non-empty directory cannot be replaced by a file, so the final rename fails.
    const auto target = dir.path() / "index.html";
    std::filesystem::create_directories(target / "inside");
    EXPECT_THROW(writeFileAtomically(target, "x"), std::runtime_error);
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"index.html"});
    EXPECT_TRUE(std::filesystem::is_directory(target));
}

TEST(AtomicFile, ThreadsWritingSideBySideDoNotCollide) {
    TempDir dir;
    std::vector<std::thread> writers;
    for (int t = 0; t < 4; ++t)
        writers.emplace_back([&, t] {
            for (int i = 0; i < 25; ++i)
                writeFileAtomically(dir.path() / "shared.txt", std::to_string(t));
        });
    for (auto& w : writers) w.join();
    const std::string last = readText(dir.path() / "shared.txt");
    EXPECT_TRUE(last == "0" || last == "1" || last == "2" || last == "3") << last;
    EXPECT_EQ(entries(dir.path()), std::vector<std::string>{"shared.txt"});
}

}  // namespace
}  // namespace glassay::reports
