#pragma once
// The runner's handle on one worker process: its own process group (so a timeout kills the
// driver's helper threads and children too), a command pipe, a result pipe and a pipe that
// carries its stdout and stderr.
#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace glassay::runner {

class WorkerProcess {
  public:
    // Starts `argv` (argv[0] is the executable path) with the caller's environment unchanged.
    // Throws std::runtime_error when the process cannot be started.
    explicit WorkerProcess(const std::vector<std::string>& argv);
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

  private:
    std::string reap();

    pid_t pid_ = -1;
    int commandFd_ = -1, resultFd_ = -1, outputFd_ = -1;
    bool resultEof_ = false;
    bool reaped_ = false;
    std::string pending_;  // partial result line
    std::string tail_;
};

}  // namespace glassay::runner
