#pragma once
// What the runner asks of the machine it runs on.
#include <string>

namespace glassay::runner {

// The path of this glassay executable, for workers that re-execute it. Throws
// std::runtime_error when /proc/self/exe cannot be read.
std::string selfExe();

// The current time as ISO 8601 in UTC, e.g. "2024-05-01T12:00:00Z".
std::string isoNowUtc();

// This machine's host name; empty when it cannot be read.
std::string hostName();

}  // namespace glassay::runner
