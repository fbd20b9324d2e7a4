#pragma once
// One run per report directory: a run holds DIR/.glassay.lock (flock) for its whole life, so two
// runs given the same --out never write over each other's results. Internal to the runner.
#include <filesystem>
#include <string>

namespace glassay::runner {

class OutDirLock {
  public:
    // Takes the lock. Throws UsageError naming the holder (process id, start time) when another
    // live run holds it. A lock left by a run that is gone (it was killed) is taken over, with
    // a note on stderr.
    explicit OutDirLock(const std::filesystem::path& dir);
    // Empties the file: an empty lock file is one released cleanly.
    ~OutDirLock();
    OutDirLock(const OutDirLock&) = delete;
    OutDirLock& operator=(const OutDirLock&) = delete;

    static constexpr const char* kFileName = ".glassay.lock";

  private:
    int fd_ = -1;
};

}  // namespace glassay::runner
