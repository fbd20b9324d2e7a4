#include "harness/gate/lists.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace glassay::gate {

namespace {

std::string readWhole(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot be read", file.string()));
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad()) throw InputError(fmt::format("{}: cannot be read", file.string()));
    return s.str();
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// Calls `each(line, number)` for every line that is neither blank nor a comment.
template <typename F>
void forEachLine(const std::string& text, F each) {
    std::istringstream in(text);
    int number = 0;
    for (std::string raw; std::getline(in, raw);) {
        ++number;
        const std::string line = trim(raw);
        if (line.empty() || line[0] == '#') continue;
        each(line, number);
    }
}

std::optional<reports::Status> expectationFromName(const std::string& s) {
    if (s == "Fail") return reports::Status::Fail;
    if (s == "Crash") return reports::Status::Crash;
    if (s == "Timeout") return reports::Status::Timeout;
    if (s == "Warn") return reports::Status::Warn;
    return std::nullopt;
}

}  // namespace

std::string expectationName(reports::Status s) {
    switch (s) {
        case reports::Status::Crash:
            return "Crash";
        case reports::Status::Timeout:
            return "Timeout";
        case reports::Status::Warn:
            return "Warn";
        default:
            return "Fail";
    }
}

std::string BaselineEntry::text() const {
    return fmt::format("{} ({})", expectationName(expected), where.text());
}

Baseline Baseline::read(const std::filesystem::path& file) {
    return parse(readWhole(file), file.string());
}

Baseline Baseline::parse(const std::string& text, const std::string& name) {
    Baseline b;
    forEachLine(text, [&](const std::string& line, int number) {
        const Where where{name, number};
        auto bad = [&](const std::string& what) {
            throw InputError(fmt::format("{}: {}: '{}'", where.text(), what, line));
        };
        const auto comma = line.rfind(',');
        if (comma == std::string::npos) bad("expected 'case-id,Fail|Crash|Timeout|Warn'");
        const std::string id = trim(line.substr(0, comma));
        const std::string expectation = trim(line.substr(comma + 1));
        if (id.empty()) bad("no case id before the comma");
        if (const auto at = id.find('@');
            at != std::string::npos && (at == 0 || !reports::validRuleName(id.substr(at + 1))))
            bad("expected 'case-id@rule' with a rule name of a-z, 0-9 and _");
        const auto expected = expectationFromName(expectation);
        if (!expected)
            bad("unknown expectation '" + expectation + "' (Fail, Crash, Timeout, Warn)");
        if (const BaselineEntry* earlier = b.find(id))
            bad("case listed again (first at line " + std::to_string(earlier->where.line) + ")");
        b.entries_.push_back({id, *expected, where});
    });
    return b;
}

const BaselineEntry* Baseline::find(const std::string& id) const {
    for (const BaselineEntry& e : entries_)
        if (e.id == id) return &e;
    return nullptr;
}

bool Baseline::listsRulesOf(const std::string& caseId) const {
    const std::string prefix = caseId + "@";
    for (const BaselineEntry& e : entries_)
        if (e.id.starts_with(prefix)) return true;
    return false;
}

PatternList PatternList::read(const std::filesystem::path& file) {
    return parse(readWhole(file), file.string());
}

PatternList PatternList::parse(const std::string& text, const std::string& name) {
    PatternList list;
    forEachLine(text, [&](const std::string& line, int number) {
        const Where where{name, number};
        try {
            list.patterns_.push_back({std::regex(line, std::regex::ECMAScript), line, where});
        } catch (const std::regex_error& e) {
            throw InputError(fmt::format("{}: not a regular expression ({}): '{}'", where.text(),
                                         e.what(), line));
        }
    });
    return list;
}

const PatternList::Pattern* PatternList::match(const std::string& id) const {
    for (const Pattern& p : patterns_)
        if (std::regex_search(id, p.re)) return &p;
    return nullptr;
}

}  // namespace glassay::gate
