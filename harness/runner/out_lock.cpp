#include "harness/runner/out_lock.hpp"

#include <fcntl.h>
#include <string.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>

#include <fmt/format.h>

#include "harness/runner/host.hpp"
#include "harness/runner/runner.hpp"

namespace glassay::runner {

namespace {

std::string readAll(int fd) {
    std::string text;
    char buf[256];
    ssize_t n;
    lseek(fd, 0, SEEK_SET);
    while ((n = read(fd, buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(n));
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    return text;
}

}  // namespace

// flock rather than a pid file alone: the kernel drops the lock when its holder dies however it
// dies, so a lock that can be taken is never held, and no pid is ever guessed stale wrongly.
// Close-on-exec: forked workers close it too (closeOnExecDescriptors), so a worker that outlives
// a killed runner for a moment does not keep the directory locked.
OutDirLock::OutDirLock(const std::filesystem::path& dir) {
    const std::filesystem::path file = dir / kFileName;
    fd_ = open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0)
        throw UsageError(
            fmt::format("--out {}: cannot open {}: {}", dir.string(), kFileName, strerror(errno)));
    if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        const std::string holder = readAll(fd_);
        close(fd_);
        fd_ = -1;
        throw UsageError(fmt::format(
            "--out {}: another glassay run is writing this report directory ({}); wait for it "
            "or give another --out",
            dir.string(), holder.empty() ? "its process is starting" : holder));
    }
    const std::string previous = readAll(fd_);
    if (!previous.empty())
        std::fprintf(stderr,
                     "glassay: --out %s: took over the lock of a run that is gone (%s); its "
                     "results there may be incomplete\n",
                     dir.c_str(), previous.c_str());
    const std::string mine = fmt::format("process {}, started {}\n", getpid(), isoNowUtc());
    if (ftruncate(fd_, 0) != 0 || pwrite(fd_, mine.data(), mine.size(), 0) < 0)
        throw UsageError(
            fmt::format("--out {}: cannot write {}: {}", dir.string(), kFileName, strerror(errno)));
}

OutDirLock::~OutDirLock() {
    if (fd_ < 0) return;
    if (ftruncate(fd_, 0) != 0) {
        // Left as it is, the next run reports a takeover: harmless.
    }
    close(fd_);  // releases the flock
}

}  // namespace glassay::runner
