#include "harness/runner/progress.hpp"

#include <fmt/format.h>

namespace glassay::runner {

namespace {

std::string counts(const std::map<reports::Status, int>& c, bool all) {
    std::string s;
    for (reports::Status st : reports::kAllStatuses) {
        auto it = c.find(st);
        const int n = it == c.end() ? 0 : it->second;
        // The gate's statuses appear only in runs that have them (a baseline, flakes, retries).
        const bool gateStatus = st >= reports::Status::ExpectedFail;
        if (n == 0 && (!all || gateStatus)) continue;
        s += fmt::format("{}{} {}", s.empty() ? "" : ", ", n, reports::toString(st));
    }
    return s;
}

std::string firstLine(const std::string& s) {
    return s.substr(0, s.find('\n'));
}

}  // namespace

Progress::Progress(std::FILE* out, bool terminal, std::size_t total)
    : out_(out), terminal_(terminal), total_(total) {}

void Progress::started(const std::string& id) {
    if (!out_) return;
    inFlight_.insert(id);
    if (terminal_) redraw();
}

void Progress::finished(const reports::CaseResult& r) {
    inFlight_.erase(r.id);
    ++done_;
    ++counts_[r.status];
    if (!out_) return;
    if (terminal_) {
        if (reports::isFailure(r.status)) {
            fmt::print(out_, "\r\033[K{} {}: {}\n", reports::toString(r.status), r.id,
                       firstLine(r.message));
        }
        redraw();
        return;
    }
    const std::string msg = r.status == reports::Status::Pass ? "" : ": " + firstLine(r.message);
    fmt::print(out_, "[{}/{}] {} {} ({:.2f} s){}\n", done_, total_, reports::toString(r.status),
               r.id, r.duration_s, msg);
    std::fflush(out_);
}

void Progress::redraw() {
    constexpr int kWidth = 30;
    const int filled = total_ ? static_cast<int>(kWidth * done_ / total_) : kWidth;
    std::string running;
    for (const std::string& id : inFlight_) running += (running.empty() ? "" : " ") + id;
    if (running.size() > 60) running = running.substr(0, 57) + "...";
    fmt::print(out_, "\r\033[K[{:#<{}}{:<{}}] {}/{} {} | {}", "", filled, "", kWidth - filled,
               done_, total_, counts(counts_, false), running);
    std::fflush(out_);
}

void Progress::summary(const reports::RunResults& results, const std::string& reportPath,
                       bool interrupted) {
    if (!out_) return;
    if (terminal_) fmt::print(out_, "\r\033[K");
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    fmt::print(out_, "glassay: {}{} of {} cases in {:.1f} s: {}; report: {}\n",
               interrupted ? "interrupted after " : "", results.cases.size(), total_, secs,
               counts(results.summary(), true), reportPath);
    std::fflush(out_);
}

}  // namespace glassay::runner
