#pragma once
// Runs the built glassay binary the way a user or CI would, with extra environment variables.
#include <sys/types.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace glassay::testing {

using Env = std::vector<std::pair<std::string, std::string>>;

struct Finished {
    int exitCode = -1;
    std::string out, err;
};

// Starts glassay; its stdout and stderr go to files read by wait().
class GlassayProcess {
  public:
    GlassayProcess(const std::vector<std::string>& args, const Env& env = {});
    Finished wait();
    pid_t pid() const { return pid_; }

  private:
    pid_t pid_ = -1;
    std::filesystem::path outFile_, errFile_;
};

inline Finished runGlassay(const std::vector<std::string>& args, const Env& env = {}) {
    return GlassayProcess(args, env).wait();
}

// The fault injector preloaded with the named faults.
Env withFaults(const std::string& faults);

// A fresh, empty directory for one test.
std::filesystem::path freshDir(const std::string& name);

nlohmann::json readJson(const std::filesystem::path& file);
// `glassay run --out DIR ARGS...` into freshDir(dirName), to its end, and its results.json. A
// run that gives no verdict (exit status other than 0 or 1) throws, naming its status and stderr.
nlohmann::json runForResults(const std::string& dirName, const std::vector<std::string>& args,
                             const Env& env = {});
std::string readText(const std::filesystem::path& file);
// Whether `text` contains one of the '|'-separated `alternatives` (what a proof's message must
// say).
bool containsAnyOf(const std::string& text, const std::string& alternatives);
// The case of that id in results.json, or null.
nlohmann::json findCase(const nlohmann::json& results, const std::string& id);

}  // namespace glassay::testing
