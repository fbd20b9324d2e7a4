#pragma once
// The files a CI gate keeps beside the suite, in Mesa's formats:
//   baseline (ci/*-fails.txt):  "case-id,Fail" | ",Crash" | ",Timeout" | ",Warn" per line, where
//                               the id may name one rule of a case, "case-id@rule,Fail"
//   skips, flakes (*-skips.txt, *-flakes.txt): one regular expression per line over case ids
// '#' starts a comment line; blank lines are ignored. A file that cannot be read or has a
// malformed line is an InputError naming the file, the line and what is wrong.
#include <filesystem>
#include <optional>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "reports/results.hpp"

namespace glassay::gate {

struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Where {
    std::string file;
    int line = 0;
    std::string text() const { return file + ":" + std::to_string(line); }
};

struct BaselineEntry {
    std::string id;
    reports::Status expected;  // Fail, Crash, Timeout or Warn
    Where where;
    // "Fail (fails.txt:3)": a matched line, as results.json's "baseline" names it.
    std::string text() const;
};

class Baseline {
  public:
    static Baseline read(const std::filesystem::path& file);  // throws InputError
    static Baseline parse(const std::string& text, const std::string& name);

    const BaselineEntry* find(const std::string& id) const;
    // Whether a line names one of the case's rules ("<id>@<rule>"): then its rules are listed
    // one by one, and a failing rule with no line of its own is unexpected.
    bool listsRulesOf(const std::string& caseId) const;
    const std::vector<BaselineEntry>& entries() const { return entries_; }

  private:
    std::vector<BaselineEntry> entries_;
};

// Mesa's spelling of an expectation: "Fail", "Crash", "Timeout", "Warn".
std::string expectationName(reports::Status s);

// Regular expressions over case ids, matched anywhere in the id (as deqp-runner does); anchor
// with ^ and $ for a whole id.
class PatternList {
  public:
    static PatternList read(const std::filesystem::path& file);  // throws InputError
    static PatternList parse(const std::string& text, const std::string& name);

    struct Pattern {
        std::regex re;
        std::string text;
        Where where;
    };
    const Pattern* match(const std::string& id) const;
    bool empty() const { return patterns_.empty(); }

  private:
    std::vector<Pattern> patterns_;
};

}  // namespace glassay::gate
