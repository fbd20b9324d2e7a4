// `glassay matrix`: reads every run, then writes the page and the JSON. The matrix itself is
// pure (reports/matrix_model.hpp); this file deals with the arguments and paths.
#include "harness/cli/matrix_command.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "harness/version.hpp"
#include "reports/escape.hpp"
#include "reports/matrix_model.hpp"

namespace glassay::cli {
namespace {

namespace fs = std::filesystem;

struct Argument {
    std::string name;  // empty: the run's default column name
    fs::path dir;
};

// NAME=DIR, or DIR alone; a path that exists as written is never split at its '='.
Argument parseArgument(const std::string& arg) {
    std::error_code ec;
    const auto eq = arg.find('=');
    if (eq == std::string::npos || fs::exists(arg, ec)) return {"", arg};
    if (eq + 1 == arg.size())
        throw std::invalid_argument(
            fmt::format("'{}': no run directory after '='", reports::quoteForMessage(arg)));
    return {arg.substr(0, eq), arg.substr(eq + 1)};
}

// The same directory, however it was spelled (relative, through a symlink).
fs::path resolved(const fs::path& p) {
    std::error_code ec;
    fs::path out = fs::weakly_canonical(fs::absolute(p), ec).lexically_normal();
    return out.has_filename() ? out : out.parent_path();  // "run/" is "run"
}

bool sameDirectory(const fs::path& a, const fs::path& b) {
    return resolved(a) == resolved(b);
}

// OUT gets an index.html of its own: it must not be a run's report directory.
void checkOut(const fs::path& out, const std::vector<reports::MatrixRun>& runs) {
    for (const reports::MatrixRun& run : runs)
        if (sameDirectory(out, run.dir))
            throw std::invalid_argument(
                fmt::format("--out {}: is the run directory {}: the matrix would overwrite its "
                            "index.html; choose another directory",
                            out.string(), run.dir.string()));
    std::error_code ec;
    if (fs::exists(out / "results.json", ec))
        throw std::invalid_argument(fmt::format(
            "--out {}: holds a results.json, so it is a run's report directory; choose another",
            out.string()));
}

}  // namespace

int matrixCommand(const std::vector<std::string>& args, const std::string& outDir) {
    std::vector<std::string> names;
    std::vector<reports::MatrixRun> runs;
    // Every run is read before anything is written: bad input leaves no half-made page behind.
    for (const std::string& arg : args) {
        const Argument a = parseArgument(arg);
        names.push_back(a.name);
        runs.push_back(reports::loadMatrixRun(a.dir));
    }
    const fs::path out = outDir;
    checkOut(out, runs);
    reports::nameColumns(runs, names);
    const reports::Matrix matrix = reports::buildMatrix(std::move(runs));
    fs::create_directories(out);
    reports::writeMatrix(out, matrix, kVersion);
    std::printf("%s\nglassay: matrix report: %s\n",
                reports::quoteForMessage(matrix.headline, 1000).c_str(),
                (out / "index.html").c_str());
    return 0;
}

}  // namespace glassay::cli
