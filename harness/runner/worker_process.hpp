#pragma once
// The runner's handle on one worker process: its own process group (so a timeout kills the
// driver's helper threads and children too), a command pipe, a result pipe and a pipe that
// carries its stdout and stderr.
#include <sys/types.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace glassay::runner {

class WorkerProcess {
  public:
    // Starts `argv` (argv[0] is the executable path) with the caller's environment unchanged.
    // Throws std::runtime_error when the process cannot be started.
    explicit WorkerProcess(const std::vector<std::string>& argv);
    // Forks a copy of this process that runs `main` with the pipes in place of stdin, stdout,
    // stderr and descriptor 3, and exits with what it returns. The copy closes the descriptors
    // marked close-on-exec, as exec would. The caller must not have touched GL (the copy must
    // start from a clean driver), and no other thread of it may hold a lock the copy needs: the
    // runner's only other threads are log4cplus's idle pool, which a library behind
    // OpenImageIO (openvdb) starts when the PNG module is loaded, and the copy never uses.
    explicit WorkerProcess(const std::function<int()>& main);
    ~WorkerProcess();
    WorkerProcess(const WorkerProcess&) = delete;
    WorkerProcess& operator=(const WorkerProcess&) = delete;

    bool send(const std::string& line);  // false when the worker is gone

    int resultFd() const { return resultFd_; }
    int outputFd() const { return outputFd_; }

    // Reads what is available on the result pipe; returns complete lines. Sets eof() at end.
    std::vector<std::string> readResults();
    // Reads what is available of the worker's stdout and stderr into the tail buffer.
    void readOutput();
    bool resultEof() const { return resultEof_; }
    bool outputEof() const { return outputFd_ < 0; }

    // The last few KiB the worker printed since clearOutputTail().
    const std::string& outputTail() const { return tail_; }
    void clearOutputTail() { tail_.clear(); }

    // Kills the whole process group and reaps the worker; describes how it ended
    // ("was killed by signal 11 (SIGSEGV)", "exited with status 3"). A worker that already died
    // keeps the status it died with: the kernel closes its pipes only after it is gone.
    std::string kill();
    // The worker's peak resident set in KiB (wait4's ru_maxrss), once it has been reaped; 0 before.
    long maxRssKiB() const { return maxRssKiB_; }

  private:
    // Either execs argv or, when argv is empty, runs main.
    void start(const std::vector<std::string>& argv, const std::function<int()>& main);
    std::string reap();

    pid_t pid_ = -1;
    int commandFd_ = -1, resultFd_ = -1, outputFd_ = -1;
    bool resultEof_ = false;
    bool reaped_ = false;
    long maxRssKiB_ = 0;
    std::string pending_;  // partial result line
    std::string tail_;
};

}  // namespace glassay::runner
