#pragma once
// Pieces of index.html shared by html.cpp (run-level sections) and html_cases.cpp (the cases).
// Internal to glassay_reports.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "reports/results.hpp"

namespace glassay::reports::html {

std::string_view styleSheet();  // html_assets.cpp
std::string_view script();      // html_assets.cpp

// Failures (fail, crash, timeout) first, then warn, then the rest; stable within each group.
std::vector<const CaseResult*> casesInReportOrder(const RunResults& r);
// The anchor of the i-th case in report order.
std::string caseAnchor(std::size_t indexInReportOrder);

std::string formatSeconds(double s);  // "12.3 ms", "4.56 s", "2 min 03 s"
std::string formatNumber(double v);   // metric values; "NaN" and "inf" for non-finite values

// <section id="cases">: toolbar and one <details class="case"> per case, images embedded from
// `dir` (the report directory the artifact paths are relative to).
void appendCases(std::string& out, const std::vector<const CaseResult*>& ordered,
                 const std::filesystem::path& dir);

}  // namespace glassay::reports::html
