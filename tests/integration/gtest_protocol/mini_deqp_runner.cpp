#include "mini_deqp_runner.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <regex>
#include <stdexcept>

namespace glassay::testing {

namespace {

using Clock = std::chrono::steady_clock;

struct Child {
    pid_t pid = -1;
    int out = -1;
};

// Started as deqp-runner starts a test binary: stdin closed, stdout piped, stderr kept apart.
Child spawn(std::vector<std::string> argv, const MiniDeqpRunner& r) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
        for (const auto& [k, v] : r.env) setenv(k.c_str(), v.c_str(), 1);
        if (!r.cwd.empty() && chdir(r.cwd.c_str()) != 0) _exit(126);
        close(0);
        dup2(fds[1], 1);
        const int null = open("/dev/null", O_WRONLY);
        dup2(null, 2);
        close(fds[0]);
        std::vector<char*> cargv;
        for (auto& a : argv) cargv.push_back(a.data());
        cargv.push_back(nullptr);
        execv(cargv[0], cargv.data());
        _exit(127);
    }
    close(fds[1]);
    return {pid, fds[0]};
}

// Reads one line, waiting until `deadline`; false at end of output or when the time ran out.
bool readLine(int fd, std::string& buffer, std::string& line, Clock::time_point deadline,
              bool& timedOut) {
    for (;;) {
        if (const auto nl = buffer.find('\n'); nl != std::string::npos) {
            line = buffer.substr(0, nl);
            buffer.erase(0, nl + 1);
            return true;
        }
        const auto left =
            std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
        if (left <= 0) {
            timedOut = true;
            return false;
        }
        pollfd p{fd, POLLIN, 0};
        if (poll(&p, 1, static_cast<int>(left)) <= 0) continue;
        char chunk[4096];
        const ssize_t n = read(fd, chunk, sizeof chunk);
        if (n <= 0) return false;
        buffer.append(chunk, static_cast<std::size_t>(n));
    }
}

int reap(pid_t pid) {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

bool failed(DeqpStatus s) {
    return s == DeqpStatus::Fail || s == DeqpStatus::Crash || s == DeqpStatus::Timeout;
}

}  // namespace

const char* toString(DeqpStatus s) {
    switch (s) {
        case DeqpStatus::Pass:
            return "Pass";
        case DeqpStatus::Fail:
            return "Fail";
        case DeqpStatus::Skip:
            return "Skip";
        case DeqpStatus::Crash:
            return "Crash";
        case DeqpStatus::Timeout:
            return "Timeout";
        case DeqpStatus::Missing:
            return "Missing";
        case DeqpStatus::Flake:
            return "Flake";
    }
    return "?";
}

std::vector<std::string> MiniDeqpRunner::list() const {
    static const std::regex group(R"((\S*\.))"), test(R"(\s+(\S+))");
    std::vector<std::string> argv = command;
    argv.push_back("--gtest_list_tests");
    Child c = spawn(argv, *this);
    std::vector<std::string> names;
    std::string buffer, line, current, bad;
    bool timedOut = false;
    while (readLine(c.out, buffer, line, Clock::now() + std::chrono::seconds(60), timedOut)) {
        std::smatch m;
        if (std::regex_search(line, m, group))
            current = m[1];
        else if (std::regex_search(line, m, test) && !current.empty())
            names.push_back(current + m[1].str());
        else if (bad.empty())
            bad = line;
    }
    close(c.out);
    const int rc = reap(c.pid);
    if (rc != 0) throw std::runtime_error("listing exited " + std::to_string(rc));
    if (!bad.empty() || timedOut) throw std::runtime_error("listing: bad line '" + bad + "'");
    return names;
}

std::vector<std::string> MiniDeqpRunner::invoke(const std::vector<std::string>& tests,
                                                std::map<std::string, DeqpStatus>& out) const {
    static const std::regex runLine(R"(\[ RUN      \] (\S+))"),
        statusLine(R"(\[\s*(\S*)\s*\]\s(\S*))");
    std::string filter;
    for (const std::string& t : tests) filter += (filter.empty() ? "" : ":") + t;
    std::vector<std::string> argv = command;
    argv.push_back("--gtest_filter=" + filter);
    ++invocations;
    Child c = spawn(argv, *this);
    const auto timer =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(testTimeoutS));
    std::string buffer, line, open;
    bool timedOut = false, parseError = false;
    auto deadline = Clock::now() + timer;
    while (!parseError && readLine(c.out, buffer, line, deadline, timedOut)) {
        std::smatch m;
        if (open.empty()) {
            if (std::regex_search(line, m, runLine)) {
                open = m[1];
                deadline = Clock::now() + timer;
            }
            continue;
        }
        if (!std::regex_search(line, m, statusLine)) continue;  // the test's own output
        const std::string word = m[1];
        if (word == "OK" || word == "FAILED" || word == "SKIPPED")
            out[open] = word == "OK"       ? DeqpStatus::Pass
                        : word == "FAILED" ? DeqpStatus::Fail
                                           : DeqpStatus::Skip;
        else
            parseError = true;
        open.clear();
    }
    if (timedOut || parseError) kill(c.pid, SIGKILL);
    close(c.out);
    const int rc = reap(c.pid);
    std::vector<std::string> rest;
    for (const std::string& t : tests)
        if (!out.count(t) && t != open) rest.push_back(t);
    if (parseError) {
        for (const std::string& t : rest) out[t] = DeqpStatus::Missing;
        return {};
    }
    if (!open.empty()) out[open] = timedOut ? DeqpStatus::Timeout : DeqpStatus::Crash;
    if (open.empty() && rc != 0 && rc != 1 && !rest.empty()) {
        // A process that died outside any test: its remaining tests are charged as missing.
        for (const std::string& t : rest) out[t] = DeqpStatus::Missing;
        return {};
    }
    return rest;
}

std::map<std::string, DeqpStatus> MiniDeqpRunner::runGroup(
    const std::vector<std::string>& group) const {
    std::map<std::string, DeqpStatus> out;
    std::vector<std::string> left = group;
    while (!left.empty()) {
        const std::size_t before = out.size();
        left = invoke(left, out);
        if (out.size() == before) {  // no progress: what is left is missing
            for (const std::string& t : left) out[t] = DeqpStatus::Missing;
            break;
        }
    }
    return out;
}

std::map<std::string, DeqpStatus> MiniDeqpRunner::run(std::vector<std::string> tests) const {
    std::shuffle(tests.begin(), tests.end(), std::mt19937(seed));
    std::map<std::string, DeqpStatus> all;
    for (std::size_t at = 0; at < tests.size(); at += groupSize) {
        const std::vector<std::string> group(
            tests.begin() + static_cast<std::ptrdiff_t>(at),
            tests.begin() + static_cast<std::ptrdiff_t>(std::min(tests.size(), at + groupSize)));
        std::map<std::string, DeqpStatus> first = runGroup(group);
        const bool anyFailed = std::any_of(first.begin(), first.end(),
                                           [](const auto& kv) { return failed(kv.second); });
        if (anyFailed) {
            const std::map<std::string, DeqpStatus> again = runGroup(group);
            for (auto& [name, status] : first)
                if (failed(status) && again.at(name) == DeqpStatus::Pass)
                    status = DeqpStatus::Flake;
        }
        all.insert(first.begin(), first.end());
    }
    return all;
}

}  // namespace glassay::testing
