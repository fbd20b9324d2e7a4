#include "cases/aniso/quality_verdict.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace glassay::cases::aniso {

void warnQualityMissed(Verdict& v, std::string_view where, const std::vector<std::string>& missed,
                       const std::string& details) {
    v.status = Status::Warn;
    v.message = fmt::format(
        "{} quality bars missed{} (allowed: the scheme is implementation-defined, "
        "EXT_texture_filter_anisotropic 3.8.5):\n",
        missed.size(), where);
    for (const auto& s : missed) v.message += s + "\n";
    v.message += details;
}

void QualityBars::rule(std::string name, std::string demand) {
    rules_.push_back({std::move(name), std::move(demand), {}});
}

void QualityBars::miss(std::string_view rule, std::string line) {
    for (Rule& r : rules_)
        if (r.name == rule) {
            r.missed.push_back(line);
            missed_.push_back(std::move(line));
            return;
        }
    throw std::logic_error(fmt::format("quality bar of an undeclared rule '{}'", rule));
}

void QualityBars::addRulesTo(Verdict& v) const {
    for (const Rule& r : rules_) {
        if (r.missed.empty()) {
            v.addRule(r.name, Status::Pass, r.demand);
            continue;
        }
        std::string msg = fmt::format(
            "{} bar{} missed (allowed: the scheme is implementation-defined, "
            "EXT_texture_filter_anisotropic 3.8.5); the rule: {}",
            r.missed.size(), r.missed.size() == 1 ? "" : "s", r.demand);
        for (const std::string& line : r.missed) msg += "\n" + line;
        v.addRule(r.name, Status::Warn, msg);
    }
}

}  // namespace glassay::cases::aniso
