// results.json on disk.
#include <cerrno>
#include <fstream>
#include <sstream>
#include <system_error>

#include <fmt/format.h>

#include "reports/writers.hpp"

namespace glassay::reports {
namespace {

// nlohmann's messages start with "[json.exception.parse_error.101] "; the file name says enough.
std::string withoutExceptionTag(std::string_view what) {
    if (what.starts_with("[json.exception.")) {
        const auto end = what.find("] ");
        if (end != std::string_view::npos) what.remove_prefix(end + 2);
    }
    return std::string(what);
}

}  // namespace

void writeResultsJson(const std::filesystem::path& dir, const RunResults& r) {
    // toJson already produces valid UTF-8; `replace` guards limits copied verbatim from the driver.
    const std::string text =
        toJson(r).dump(2, ' ', /*ensure_ascii=*/false, nlohmann::json::error_handler_t::replace);
    writeFileAtomically(dir / "results.json", text + "\n");
}

std::filesystem::path resultsFileOf(const std::filesystem::path& dirOrFile) {
    std::error_code ec;
    return std::filesystem::is_directory(dirOrFile, ec) ? dirOrFile / "results.json" : dirOrFile;
}

RunResults readResultsJson(const std::filesystem::path& file) {
    const std::string name = file.string();
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec))
        throw ResultsError(fmt::format("{}: is a directory, not a results.json file", name));
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw ResultsError(
            fmt::format("{}: cannot open: {}", name, std::generic_category().message(errno)));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw ResultsError(fmt::format("{}: read error", name));

    nlohmann::json j;
    try {
        j = nlohmann::json::parse(buffer.str());
    } catch (const nlohmann::json::parse_error& e) {
        throw ResultsError(
            fmt::format("{}: not valid JSON: {}", name, withoutExceptionTag(e.what())));
    }
    try {
        return resultsFromJson(j);
    } catch (const ResultsError& e) {
        throw ResultsError(fmt::format("{}: {}", name, e.what()));
    }
}

}  // namespace glassay::reports
