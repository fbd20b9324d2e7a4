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
std::string readText(const std::filesystem::path& file);
// The case of that id in results.json, or null.
nlohmann::json findCase(const nlohmann::json& results, const std::string& id);

}  // namespace glassay::testing
