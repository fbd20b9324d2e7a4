#pragma once
// What the tests of the written pages (index.html, the compare page) ask of their text.
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>

#include <gtest/gtest.h>

namespace glassay::reports::testing {

// A whole file, e.g. a written page or an image, as bytes.
inline std::string fileBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

// How often `needle` occurs in `haystack`, overlapping occurrences included.
inline std::size_t countOf(const std::string& haystack, const std::string& needle) {
    std::size_t count = 0;
    for (auto at = haystack.find(needle); at != std::string::npos;
         at = haystack.find(needle, at + 1))
        ++count;
    return count;
}

// EXPECT_TRUE(containsAll(html, {...})): every piece is in the page; the failure lists the
// missing ones.
inline ::testing::AssertionResult containsAll(const std::string& page,
                                              std::initializer_list<std::string_view> pieces) {
    std::string missing;
    for (const std::string_view piece : pieces)
        if (page.find(piece) == std::string::npos) missing += "\n  " + std::string(piece);
    if (missing.empty()) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "missing from the page:" << missing;
}

}  // namespace glassay::reports::testing
