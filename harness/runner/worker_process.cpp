#include "harness/runner/worker_process.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

extern char** environ;

namespace glassay::runner {

namespace {

constexpr std::size_t kTailBytes = 8192;

void makePipe(int fds[2]) {
    if (pipe2(fds, O_CLOEXEC) != 0)
        throw std::runtime_error(std::string("pipe: ") + strerror(errno));
}

void closeFd(int& fd) {
    if (fd >= 0) close(fd);
    fd = -1;
}

// What exec does to descriptors, for a copy that does not exec: the runner's own (other workers'
// pipes, its files) are all close-on-exec; descriptors that something else (a preloaded tool)
// opened without the flag stay open.
void closeOnExecDescriptors() {
    std::vector<int> marked;
    if (DIR* d = opendir("/proc/self/fd")) {
        const int own = dirfd(d);
        while (const dirent* e = readdir(d)) {
            const int fd = std::atoi(e->d_name);
            if (fd > 3 && fd != own && (fcntl(fd, F_GETFD) & FD_CLOEXEC)) marked.push_back(fd);
        }
        closedir(d);
    }
    for (int fd : marked) close(fd);
}

}  // namespace

WorkerProcess::WorkerProcess(const std::vector<std::string>& argv) {
    start(argv, {});
}

WorkerProcess::WorkerProcess(const std::function<int()>& main) {
    start({}, main);
}

void WorkerProcess::start(const std::vector<std::string>& argv, const std::function<int()>& main) {
    int command[2], result[2], output[2];
    makePipe(command);
    makePipe(result);
    makePipe(output);

    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    const pid_t parent = getpid();
    // What the runner has buffered must not be printed a second time by the copy.
    std::fflush(nullptr);

    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error(std::string("fork: ") + strerror(errno));
    if (pid_ == 0) {
        setpgid(0, 0);
        // A runner killed with SIGKILL cannot clean up; its workers must not linger.
        prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (getppid() != parent) _exit(71);
        dup2(command[0], 0);
        dup2(output[1], 1);
        dup2(output[1], 2);
        dup2(result[1], 3);
        signal(SIGINT, SIG_DFL);
        signal(SIGTERM, SIG_DFL);
        signal(SIGPIPE, SIG_DFL);
        if (!main) {
            execve(args[0], args.data(), environ);
            _exit(127);
        }
        closeOnExecDescriptors();
        int rc = 70;
        try {
            rc = main();
        } catch (...) {
            // Never unwind into the runner's code in the copy.
        }
        std::fflush(nullptr);
        _exit(rc);
    }
    setpgid(pid_, pid_);  // also from here, so the group exists before any kill
    close(command[0]);
    close(result[1]);
    close(output[1]);
    commandFd_ = command[1];
    resultFd_ = result[0];
    outputFd_ = output[0];
    fcntl(resultFd_, F_SETFL, O_NONBLOCK);
    fcntl(outputFd_, F_SETFL, O_NONBLOCK);
}

WorkerProcess::~WorkerProcess() {
    closeFd(commandFd_);  // end of input: an idle worker exits by itself
    if (!reaped_) kill();
    closeFd(resultFd_);
    closeFd(outputFd_);
}

bool WorkerProcess::send(const std::string& line) {
    const std::string l = line + "\n";
    for (std::size_t off = 0; off < l.size();) {
        const ssize_t n = write(commandFd_, l.data() + off, l.size() - off);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        off += static_cast<std::size_t>(n);
    }
    return true;
}

std::vector<std::string> WorkerProcess::readResults() {
    std::vector<std::string> lines;
    char buf[65536];
    for (;;) {
        const ssize_t n = read(resultFd_, buf, sizeof buf);
        if (n > 0) {
            pending_.append(buf, static_cast<std::size_t>(n));
            continue;
        }
        if (n == 0) resultEof_ = true;
        if (n < 0 && errno == EINTR) continue;
        break;
    }
    for (std::size_t nl; (nl = pending_.find('\n')) != std::string::npos;) {
        lines.push_back(pending_.substr(0, nl));
        pending_.erase(0, nl + 1);
    }
    return lines;
}

void WorkerProcess::readOutput() {
    char buf[16384];
    while (outputFd_ >= 0) {
        const ssize_t n = read(outputFd_, buf, sizeof buf);
        if (n > 0) {
            tail_.append(buf, static_cast<std::size_t>(n));
            if (tail_.size() > kTailBytes) tail_.erase(0, tail_.size() - kTailBytes);
            continue;
        }
        if (n < 0 && errno == EINTR) continue;
        if (n == 0) closeFd(outputFd_);
        break;
    }
}

std::string WorkerProcess::kill() {
    if (reaped_ || pid_ <= 0) return "already reaped";
    ::kill(-pid_, SIGKILL);
    ::kill(pid_, SIGKILL);
    return reap();
}

std::string WorkerProcess::reap() {
    if (reaped_) return "already reaped";
    int status = 0;
    rusage usage = {};
    pid_t r;
    do {
        r = wait4(pid_, &status, 0, &usage);
    } while (r < 0 && errno == EINTR);
    reaped_ = true;
    if (r == pid_) maxRssKiB_ = usage.ru_maxrss;
    // Children the driver forked may outlive the worker in its group.
    ::kill(-pid_, SIGKILL);
    if (r < 0) return "could not be reaped";
    if (WIFSIGNALED(status)) {
        const int sig = WTERMSIG(status);
        const char* abbrev = sigabbrev_np(sig);
        return "was killed by signal " + std::to_string(sig) + " (SIG" + (abbrev ? abbrev : "?") +
               ")";
    }
    if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
    return "ended with wait status " + std::to_string(status);
}

}  // namespace glassay::runner
