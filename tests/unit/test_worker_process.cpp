// The runner's process handling, with plain shell commands standing in for a worker.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "harness/runner/worker_process.hpp"

namespace glassay::runner {
namespace {

std::vector<std::string> sh(const std::string& script) {
    return {"/bin/sh", "-c", script};
}

// A killed process whose new parent has not reaped it yet is a zombie: dead all the same.
bool alive(pid_t pid) {
    if (::kill(pid, 0) != 0) return false;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string pidField, comm, state;
    stat >> pidField >> comm >> state;
    return state != "Z" && state != "X";
}

// Waits until the result pipe reaches end of file, reading the output meanwhile.
void waitForEof(WorkerProcess& w) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!w.resultEof() && std::chrono::steady_clock::now() < deadline) {
        pollfd fds[2] = {{w.resultFd(), POLLIN, 0}, {w.outputFd(), POLLIN, 0}};
        poll(fds, w.outputEof() ? 1 : 2, 100);
        w.readOutput();
        w.readResults();
    }
    ASSERT_TRUE(w.resultEof());
}

TEST(WorkerProcess, ACrashIsReportedWithItsSignal) {
    WorkerProcess w(sh("echo about to crash >&2; kill -SEGV $$"));
    waitForEof(w);
    EXPECT_EQ(w.kill(), "was killed by signal 11 (SIGSEGV)");
    EXPECT_NE(w.outputTail().find("about to crash"), std::string::npos);
}

TEST(WorkerProcess, AnExitIsReportedWithItsStatus) {
    WorkerProcess w(sh("exit 3"));
    waitForEof(w);
    EXPECT_EQ(w.kill(), "exited with status 3");
}

TEST(WorkerProcess, ResultsArriveAsLinesOnDescriptor3) {
    WorkerProcess w(sh("read cmd; printf '{\"a\":1}\\n{\"b\"' >&3; printf ':2}\\n' >&3"));
    ASSERT_TRUE(w.send("run x"));
    std::vector<std::string> lines;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (lines.size() < 2 && std::chrono::steady_clock::now() < deadline) {
        pollfd fd = {w.resultFd(), POLLIN, 0};
        poll(&fd, 1, 100);
        for (auto& l : w.readResults()) lines.push_back(l);
    }
    EXPECT_EQ(lines, (std::vector<std::string>{"{\"a\":1}", "{\"b\":2}"}));
}

TEST(WorkerProcess, KillTakesTheWholeProcessGroup) {
    const std::string pidFile = ::testing::TempDir() + "/glassay_grandchild.pid";
    std::remove(pidFile.c_str());
    pid_t grandchild = 0;
    {
        WorkerProcess w(sh("sleep 300 & echo $! > " + pidFile + "; wait"));
        for (int i = 0; i < 100 && !(std::ifstream(pidFile) >> grandchild); ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        ASSERT_GT(grandchild, 0);
        EXPECT_EQ(w.kill(), "was killed by signal 9 (SIGKILL)");
    }
    bool gone = false;
    for (int i = 0; i < 100 && !gone; ++i) {
        gone = !alive(grandchild);
        if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    EXPECT_TRUE(gone) << "the worker's child " << grandchild << " outlived the kill";
}

}  // namespace
}  // namespace glassay::runner
