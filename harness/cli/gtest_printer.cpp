#include "harness/cli/gtest_printer.hpp"

#include <algorithm>
#include <regex>
#include <set>

#include <fmt/format.h>

namespace glassay::cli {

namespace {

using reports::Status;

long long msSince(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() -
                                                                 t)
        .count();
}

std::string count(std::size_t n, const char* noun) {
    return fmt::format("{} {}{}", n, noun, n == 1 ? "" : "s");
}

}  // namespace

std::string gtestSuiteOf(const std::string& id) {
    return id.substr(0, id.rfind('.'));
}

std::string defusedMessageLine(const std::string& line) {
    // deqp-runner's status pattern, searched anywhere in the line.
    static const std::regex status(R"(\[\s*(\S*)\s*\]\s(\S*))");
    if (!std::regex_search(line, status)) return line;
    std::string out = line;
    std::replace(out.begin(), out.end(), '[', '(');
    std::replace(out.begin(), out.end(), ']', ')');
    return out;
}

GtestPrinter::GtestPrinter(std::vector<std::string> ids, std::FILE* out)
    : ids_(std::move(ids)), out_(out) {}

void GtestPrinter::begin(const std::optional<std::string>& filter) {
    std::set<std::string> suites;
    for (const std::string& id : ids_) suites.insert(gtestSuiteOf(id));
    if (filter) std::fprintf(out_, "Note: Google Test filter = %s\n", filter->c_str());
    std::fprintf(out_, "[==========] Running %s from %s.\n", count(ids_.size(), "test").c_str(),
                 count(suites.size(), "test suite").c_str());
    if (!ids_.empty()) std::fprintf(out_, "[----------] Global test environment set-up.\n");
    std::fflush(out_);
}

void GtestPrinter::open(const std::string& id) {
    const std::string suite = gtestSuiteOf(id);
    if (suite != suite_) {
        closeSuite();
        suite_ = suite;
        suiteStart_ = std::chrono::steady_clock::now();
        const auto n = std::count_if(ids_.begin(), ids_.end(), [&](const std::string& i) {
            return gtestSuiteOf(i) == suite;
        });
        std::fprintf(out_, "[----------] %s from %s\n",
                     count(static_cast<std::size_t>(n), "test").c_str(), suite.c_str());
    }
    ++suiteTests_;
    openTest_ = id;
    std::fprintf(out_, "[ RUN      ] %s\n", id.c_str());
    // Out before the case starts: a crash must find the RUN line already printed.
    std::fflush(out_);
}

void GtestPrinter::closeSuite() {
    if (suite_.empty()) return;
    std::fprintf(out_, "[----------] %s from %s (%lld ms total)\n\n",
                 count(static_cast<std::size_t>(suiteTests_), "test").c_str(), suite_.c_str(),
                 msSince(suiteStart_));
    suite_.clear();
    suiteTests_ = 0;
}

void GtestPrinter::started(const std::string& id) {
    open(id);
}

bool GtestPrinter::finished(const reports::CaseResult& r) {
    // Cases the run settles without a worker (skipped by a list, an API without a context) are
    // never started.
    if (openTest_ != r.id) open(r.id);
    std::size_t start = 0;
    while (start < r.message.size()) {
        const std::size_t end = std::min(r.message.find('\n', start), r.message.size());
        std::fprintf(out_, "%s\n",
                     defusedMessageLine(r.message.substr(start, end - start)).c_str());
        start = end + 1;
    }
    // What the case itself did: deqp-runner applies its own baseline and retries to it.
    const Status own = reports::ownOutcome(r);
    if (own == Status::Crash || own == Status::Timeout) {
        std::fflush(out_);
        return true;
    }
    const char* tag = own == Status::Fail   ? "[  FAILED  ]"
                      : own == Status::Skip ? "[  SKIPPED ]"
                                            : "[       OK ]";
    (own == Status::Fail ? failed_ : own == Status::Skip ? skipped_ : passed_).push_back(r.id);
    std::fprintf(out_, "%s %s (%lld ms)\n", tag, r.id.c_str(),
                 static_cast<long long>(r.duration_s * 1000 + 0.5));
    std::fflush(out_);
    openTest_.clear();
    return false;
}

int GtestPrinter::end() {
    closeSuite();
    std::set<std::string> suites;
    for (const std::string& id : ids_) suites.insert(gtestSuiteOf(id));
    if (!ids_.empty()) std::fprintf(out_, "[----------] Global test environment tear-down\n");
    std::fprintf(out_, "[==========] %s from %s ran. (%lld ms total)\n",
                 count(ids_.size(), "test").c_str(), count(suites.size(), "test suite").c_str(),
                 msSince(start_));
    std::fprintf(out_, "[  PASSED  ] %s.\n", count(passed_.size(), "test").c_str());
    if (!skipped_.empty()) {
        std::fprintf(out_, "[  SKIPPED ] %s, listed below:\n",
                     count(skipped_.size(), "test").c_str());
        for (const std::string& id : skipped_) std::fprintf(out_, "[  SKIPPED ] %s\n", id.c_str());
    }
    if (!failed_.empty()) {
        std::fprintf(out_, "[  FAILED  ] %s, listed below:\n",
                     count(failed_.size(), "test").c_str());
        for (const std::string& id : failed_) std::fprintf(out_, "[  FAILED  ] %s\n", id.c_str());
        std::fprintf(out_, "\n%2zu FAILED %s\n", failed_.size(),
                     failed_.size() == 1 ? "TEST" : "TESTS");
    }
    std::fflush(out_);
    return failed_.empty() ? 0 : 1;
}

}  // namespace glassay::cli
