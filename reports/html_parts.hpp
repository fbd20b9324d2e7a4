#pragma once
// Pieces of index.html shared by html.cpp (run-level sections), html_gate.cpp (the gate's view),
// html_cases.cpp (the cases), html_page.cpp (the frame) and the compare page (compare_html.cpp).
// Internal to glassay_reports.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "reports/results.hpp"

namespace glassay::reports::html {

std::string_view styleSheet();     // html_assets.cpp
std::string_view script();         // html_assets.cpp, index.html's
std::string_view compareScript();  // html_assets.cpp, the compare page's (zoom only)
std::string_view matrixScript();   // html_assets.cpp, the matrix page's (opens a linked block)

// ---- the page's frame (html_page.cpp) ------------------------------------------------------

// A fresh value for the Content-Security-Policy nonce of one page.
std::string makeNonce();
// From <!DOCTYPE html> to </head>: the Content-Security-Policy, which lets only the page's own
// nonce'd style and script run, the title (already escaped) and the style sheet.
void appendHead(std::string& out, const std::string& nonce, std::string_view title,
                std::string_view style);
// From </main> to </html>: the footer (already escaped) and the page's script.
void appendFoot(std::string& out, std::string_view footer, const std::string& nonce,
                std::string_view script);
// `s` escaped, or "-" for an empty value.
std::string orDash(std::string_view s);
// The sentence under a list's heading that says what the list holds.
void appendNote(std::string& out, std::string_view note);
// "None." where a list has no items; returns whether it had none.
bool appendNoneIfEmpty(std::string& out, std::size_t count);

// The gate's view first: unexpected results (failsGate), then flakes, then expected failures,
// then warn, then the rest; stable within each group.
std::vector<const CaseResult*> casesInReportOrder(const RunResults& r);
// The anchor of the i-th case in report order.
std::string caseAnchor(std::size_t indexInReportOrder);

// Statuses for the matrix columns, tiles and filter chips: the gate's own four only when some
// case has one, so that a run without a gate reads as before.
std::vector<Status> shownStatuses(const RunResults& r);

std::string formatSeconds(double s);  // "12.3 ms", "4.56 s", "2 min 03 s"
std::string formatNumber(double v);   // metric values; "NaN" and "inf" for non-finite values

void appendStatusBadge(std::string& out, Status s);
// The gate's sentence and baseline entry of a case, and its attempts as a table when it ran
// more than once; nothing for a case the gate said nothing about.
void appendGateDetails(std::string& out, const CaseResult& c);

// <section id="gate">: the cases grouped as the gate sees them, each linking to its block.
void appendGate(std::string& out, const RunResults& r,
                const std::vector<const CaseResult*>& ordered);

// <section id="matrix">: for a run of several APIs, features by API, each cell linking to that
// API's table (id "matrix-<api>"); then each API's features by status (html_matrix.cpp).
void appendMatrix(std::string& out, const RunResults& r, const std::vector<Status>& statuses);
// Features in the order of the conformance matrix; features not listed follow alphabetically.
std::vector<std::string> matrixFeatures(const RunResults& r);
// The APIs of the run's cases: the known ones in their order, the others as they first appear.
std::vector<std::string> matrixApis(const RunResults& r);
// The table of features by API alone, each cell linking to `hrefPrefix` + "matrix-<api>" (the
// API's table: "#" on index.html itself, "RUN/index.html#" from another page); `tableId` is the
// table's id, none where empty. `hrefPrefix` is already a safe URL.
void appendApiTable(std::string& out, const RunResults& r, const std::vector<std::string>& apis,
                    std::string_view hrefPrefix, std::string_view tableId);

// <section id="cases">: toolbar and one <details class="case"> per case, images embedded from
// `dir` (the report directory the artifact paths are relative to).
void appendCases(std::string& out, const std::vector<const CaseResult*>& ordered,
                 const std::filesystem::path& dir, const std::vector<Status>& statuses);

// ---- figures (html_figures.cpp) -------------------------------------------------------------

// A case's tables and its plots (inline SVG with a legend and the values behind them).
void appendCaseFigures(std::string& out, const CaseResult& c);
// <section id="choices">: every info key "choice.*" of every case; nothing when there is none.
void appendChoices(std::string& out, const RunResults& r);

// ---- images (html_images.cpp) ----------------------------------------------------------------

struct Png {
    std::string bytes;
    int width = 0, height = 0;
};
// The file's bytes and size when it is a real PNG of a size worth embedding; nullopt otherwise.
std::optional<Png> loadPng(const std::filesystem::path& file);
// Case-insensitive: "actual.PNG" is a PNG too. `suffix` is lower case.
bool endsWith(std::string_view s, std::string_view suffix);
// Position of an artifact name in the order a reader compares images: expected, actual, then the
// error map, so that the reference is seen first (kImageOrder in html_images.cpp).
int imageRank(std::string_view name);
// Image names in that order. A set of suffixed names ("expected_alpha64", "actual_alpha64",
// "error_alpha64": a case that draws several times) is kept together in the same order, when
// "actual_<suffix>" is among them; names imageRank does not know follow, alphabetically.
void sortImageNames(std::vector<std::string>& names);
// Small renders are hard to see at 1x: the largest zoom that keeps them within 256 px.
int initialZoom(int largestSide);

// A PNG artifact to show: loaded, or a placeholder naming the file (linked when `link`, i.e.
// when `relative` resolves from the page).
struct Figure {
    std::string name, relative;
    std::optional<Png> png;
    bool link = true;
    std::string caption;  // what the image shows (CaseResult::captions); may be empty
};
void appendFigure(std::string& out, const Figure& f, int zoom);
// <div class="images">, its zoom buttons and the figures, all at the same initial zoom.
void appendFigures(std::string& out, const std::vector<Figure>& figures);

}  // namespace glassay::reports::html
