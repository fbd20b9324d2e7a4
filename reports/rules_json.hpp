#pragma once
// results.json's "rules", "quality" and "regressions" of a case. Internal to glassay_reports
// (results.cpp writes and reads a case through them).
#include <string>

#include <nlohmann/json.hpp>

#include "reports/results.hpp"

namespace glassay::reports {

// Adds the three fields to `out`, a case's object.
void addRuleFields(nlohmann::json& out, const CaseResult& c);
// Reads them from `j`, the case's object at `path`; each is optional (older files lack them).
void readRuleFields(const nlohmann::json& j, const std::string& path, CaseResult& c);

}  // namespace glassay::reports
