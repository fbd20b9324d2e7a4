#include "glassay_process.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace glassay::testing {

namespace {
std::atomic<int> counter{0};
}

GlassayProcess::GlassayProcess(const std::vector<std::string>& args, const Env& env) {
    const auto dir = std::filesystem::temp_directory_path();
    const std::string tag = std::to_string(getpid()) + "." + std::to_string(counter++);
    outFile_ = dir / ("glassay-test." + tag + ".out");
    errFile_ = dir / ("glassay-test." + tag + ".err");
    std::vector<std::string> argv = {GLASSAY_BINARY};
    argv.insert(argv.end(), args.begin(), args.end());
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
        for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
        const int out = open(outFile_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = open(errFile_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int null = open("/dev/null", O_RDONLY);
        dup2(null, 0);
        dup2(out, 1);
        dup2(err, 2);
        std::vector<char*> cargv;
        for (auto& a : argv) cargv.push_back(a.data());
        cargv.push_back(nullptr);
        execv(cargv[0], cargv.data());
        _exit(127);
    }
}

Finished GlassayProcess::wait() {
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0) {
    }
    Finished f;
    f.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    f.out = readText(outFile_);
    f.err = readText(errFile_);
    std::filesystem::remove(outFile_);
    std::filesystem::remove(errFile_);
    return f;
}

Env withFaults(const std::string& faults) {
    return {{"LD_PRELOAD", GLASSAY_FAULT_INJECTOR}, {"GLASSAY_FAULT", faults}};
}

std::filesystem::path freshDir(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("glassay-it-" + std::to_string(getpid()) + "-" + name);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

std::string readText(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

bool containsAnyOf(const std::string& text, const std::string& alternatives) {
    for (std::size_t start = 0;;) {
        const std::size_t bar = alternatives.find('|', start);
        if (text.find(alternatives.substr(start, bar - start)) != std::string::npos) return true;
        if (bar == std::string::npos) return false;
        start = bar + 1;
    }
}

nlohmann::json readJson(const std::filesystem::path& file) {
    return nlohmann::json::parse(readText(file));
}

nlohmann::json runForResults(const std::string& dirName, const std::vector<std::string>& args,
                             const Env& env) {
    const auto dir = freshDir(dirName);
    std::vector<std::string> all = {"run", "--out", dir.string()};
    all.insert(all.end(), args.begin(), args.end());
    const Finished f = runGlassay(all, env);
    if (f.exitCode != 0 && f.exitCode != 1)
        throw std::runtime_error("glassay run exited " + std::to_string(f.exitCode) +
                                 " without a verdict: " + f.out + f.err);
    return readJson(dir / "results.json");
}

nlohmann::json findCase(const nlohmann::json& results, const std::string& id) {
    for (const auto& c : results["cases"])
        if (c["id"] == id) return c;
    return nullptr;
}

}  // namespace glassay::testing
