#pragma once
// `glassay matrix`: several runs side by side (drivers, Mesa builds, backends), cases by runs,
// with the cases whose status differs between runs sorted out first and classified ("fails only
// on zink", "fixed between 22.3.6 and 25.0.7"). Pure: run directories in, a Matrix out; the
// writers turn it into matrix.json and a page that links (never embeds) each run's cases.
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "reports/results.hpp"

namespace glassay::reports {

inline constexpr std::string_view kMatrixSchema = "glassay.matrix.v1";

// One case of one run: what the matrix needs of it, read leniently from any results schema.
struct MatrixCase {
    std::string id, api = "gl", feature, message;
    std::string statusText;        // as results.json spells it
    std::optional<Status> status;  // nullopt: a status this glassay does not know (newer schema)
    std::map<std::string, std::string> artifacts;  // name -> path relative to the run directory
    std::string anchor;  // its block on the run's index.html ("case-3"); "" where unknown
};

struct MatrixRun {
    std::string name;           // the column's name (nameColumns)
    std::filesystem::path dir;  // the report directory, as given
    std::string renderer, glVersion, backend, glassayVersion, schema;
    // Empty when results.json was read in full; otherwise why only the matrix's own fields were
    // read (an older or newer schema, a field of another type), shown in the column's header.
    std::string partial;
    std::vector<MatrixCase> cases;
};

// DIR/results.json, or a results.json file itself. Throws ResultsError, one line naming the
// file: no results.json, not JSON, or JSON without a list of cases.
MatrixRun loadMatrixRun(const std::filesystem::path& dirOrFile);

// The renderer's short name: its first word where it starts with a Gallium driver's lower-case
// name ("llvmpipe (LLVM 15.0.6, 256 bits)" -> "llvmpipe", "zink Vulkan 1.4(...)" -> "zink"),
// otherwise what comes before the first '(' ("AMD Radeon RX 6800 (navi21, ...)").
std::string driverName(std::string_view renderer);
// The Mesa release in a GL_VERSION string: "4.5 (Compatibility Profile) Mesa 25.0.7-2~bpo12+1"
// -> "25.0.7", "... Mesa 24.1.0-devel (git-1a2b)" -> "24.1.0-devel"; "" where none.
std::string mesaVersion(std::string_view glVersion);
// "llvmpipe 25.0.7 egl": driver, Mesa release and backend, those that are known.
std::string defaultColumnName(const MatrixRun& run);
// Gives every run its column name: names[i] where not empty, else defaultColumnName; runs whose
// default collides with another column's name take their directory's name instead, then a
// " (2)" suffix if even that collides. Throws std::invalid_argument for two equal given names.
void nameColumns(std::vector<MatrixRun>& runs, const std::vector<std::string>& names);

// How a case's statuses differ between runs, most urgent first. "Failing" is fail,
// expected_fail, timeout or crash; pass, unexpected_pass, warn and the flakes are not.
enum class DifferenceKind {
    Regressed,     // not failing before a point in the columns, failing from it on (below)
    FailsOnlyOn,   // runs fail, every other run that ran the case does not
    Differs,       // none of the patterns here
    OnlyOn,        // no run fails or all do; runs alone have `status` ("warn only on zink")
    PassesOnlyOn,  // runs[0] alone does not fail, of three or more runs
    Fixed,         // failing before a point in the columns, not failing from it on (below)
    Coverage,      // the same status wherever it ran; skipped or not run on runs
};

struct Difference {
    DifferenceKind kind = DifferenceKind::Differs;
    std::vector<std::size_t> runs;  // column indices; Fixed, Regressed: the two either side
    std::string status;             // OnlyOn: the status of runs ("warn")
    // Fixed, Regressed: the versions before and after, where each side is one version.
    std::string from, to;
};

// What a column ran: its driver (driverName) and that driver's build (its Mesa release, or the
// whole GL_VERSION where it names none).
struct Build {
    std::string driver, version;
};

// A case's cells, one per column: nullopt where the case is absent from that run (not run) or
// its status is unknown; skipped runs give no verdict either. Where the verdict switches once
// along the columns (the order given: earlier -> later) and the runs on either side are other
// builds of the same drivers, it is a fix or a regression; otherwise the runs that fail are
// named (or the one that alone passes). nullopt where nothing differs.
std::optional<Difference> classifyCase(const std::vector<std::optional<Status>>& cells,
                                       const std::vector<Build>& builds);
// "fails only on zink", "fixed between llvmpipe 22.3.6 egl and llvmpipe 25.0.7 egl": as the
// page's Differences section says it of one case; for `count` cases the verb agrees ("2 fail
// only on zink"), the count itself is the caller's.
std::string differenceText(const Difference& d, const std::vector<std::string>& runNames,
                           std::size_t count = 1);

struct MatrixRow {
    std::string id, feature, api;
    std::vector<const MatrixCase*> cells;  // one per run; null: not run there
    std::optional<Difference> difference;
};

// Rows point into runs: move a Matrix, never copy it.
struct Matrix {
    Matrix() = default;
    Matrix(Matrix&&) = default;
    Matrix& operator=(Matrix&&) = default;
    Matrix(const Matrix&) = delete;
    Matrix& operator=(const Matrix&) = delete;

    std::vector<MatrixRun> runs;
    std::vector<MatrixRow> rows;  // every case: the first run's order, then new ones of the next
    // Indices into rows: cases whose status differs between runs that ran them, most urgent
    // first (regressions, failures on one run, ...); then those differing only in coverage.
    std::vector<std::size_t> differences, coverage;
    std::string headline;  // the one sentence that says what to look at first
    // Per column: why its header stands out (another glassay version or results schema, a
    // partial read); empty where it does not.
    std::vector<std::string> columnNotes;
};

// Builds rows, differences and the headline from named runs (nameColumns).
Matrix buildMatrix(std::vector<MatrixRun> runs);

// The run's known cases as RunResults, for the per-run feature x API table.
RunResults asRunResults(const MatrixRun& run);

// The page and the JSON, with every link relative from outDir (the directory they are written
// to) to the runs' directories. `generator` names the glassay that wrote them.
std::string renderMatrixHtml(const Matrix& m, const std::filesystem::path& outDir,
                             std::string_view generator);
nlohmann::json matrixToJson(const Matrix& m, const std::filesystem::path& outDir);
// outDir/index.html and outDir/matrix.json, each replaced atomically; outDir must exist.
void writeMatrix(const std::filesystem::path& outDir, const Matrix& m, std::string_view generator);

// Links from the matrix page (html and json share them): "" where the target file is missing.
std::string runLink(const MatrixRun& run, const std::filesystem::path& outDir,
                    std::string_view fileInRun);
std::string caseLink(const MatrixRun& run, const MatrixCase& c,
                     const std::filesystem::path& outDir);

}  // namespace glassay::reports
