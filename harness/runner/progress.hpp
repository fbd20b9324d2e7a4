#pragma once
// What `glassay run` prints while it works: on a terminal one redrawn bar with the counts and the
// cases in flight; otherwise one plain line per finished case, for CI logs.
#include <chrono>
#include <cstdio>
#include <map>
#include <set>
#include <string>

#include "reports/results.hpp"

namespace glassay::runner {

class Progress {
  public:
    // A null `out` prints nothing.
    Progress(std::FILE* out, bool terminal, std::size_t total);
    void started(const std::string& id);
    void finished(const reports::CaseResult& r);
    // Clears the bar and prints the closing summary line.
    void summary(const reports::RunResults& results, const std::string& reportPath,
                 bool interrupted);

  private:
    void redraw();

    std::FILE* out_;
    bool terminal_;
    std::size_t total_, done_ = 0;
    std::map<reports::Status, int> counts_;
    std::set<std::string> inFlight_;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace glassay::runner
