#pragma once
// Files of a report directory. Every writer replaces its file atomically (temporary file in the
// same directory, then rename), so a reader never sees a half-written file.
#include <filesystem>
#include <string>

#include "core/image.hpp"
#include "reports/results.hpp"

namespace glassay::reports {

// Write `contents` to `path` atomically; throws std::runtime_error naming the path on failure.
void writeFileAtomically(const std::filesystem::path& path, const std::string& contents);

void writeResultsJson(const std::filesystem::path& dir, const RunResults& r);  // dir/results.json
RunResults readResultsJson(const std::filesystem::path& file);  // throws ResultsError
// A report directory stands for its results.json; any other path is the file itself.
std::filesystem::path resultsFileOf(const std::filesystem::path& dirOrFile);

std::string renderJunit(const RunResults& r);
std::string renderHtml(const RunResults& r, const std::filesystem::path& dir);  // embeds artifacts
void writeJunit(const std::filesystem::path& dir, const RunResults& r);         // dir/junit.xml
void writeHtml(const std::filesystem::path& dir, const RunResults& r);          // dir/index.html

// Images. 8-bit images (1..4 channels) go to PNG through OpenImageIO, in a module loaded on the
// first PNG (png_codec.hpp); float images to EXR through OpenEXR. Row 0 of an Image is the bottom
// row; files store the top row first. All throw std::runtime_error naming the file.
void writePng(const std::filesystem::path& path, const core::Image8& img);
void writeExr(const std::filesystem::path& path, const core::ImageF& img);
core::Image8 readPng(const std::filesystem::path& path);  // for tests
// Loads the PNG module now (throws as writePng would): a runner that forks workers which will
// write PNGs loads it once, before forking, instead of in every worker.
void loadPngCodec();

}  // namespace glassay::reports
