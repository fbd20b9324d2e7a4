// runSuite and probeContext: what a run needs before its first case (the selection, the output
// directory, the gate's description, the probe worker) and what it reports about the context.
#include "harness/runner/runner.hpp"

#include <cstdio>
#include <type_traits>

#include "harness/runner/host.hpp"
#include "harness/runner/interrupt.hpp"
#include "harness/runner/launcher.hpp"
#include "harness/runner/suite_run.hpp"
#include "harness/version.hpp"

namespace glassay::runner {

namespace {

// The environment of results.json: what the probe worker said about its context (under the same
// keys), and where, when and by which glassay the run happened.
reports::Environment environmentFrom(const nlohmann::json& info) {
    reports::Environment e;
    reports::forEachField(e, [&](const reports::EnvironmentField& f, auto& value) {
        if (f.origin == reports::FieldOrigin::Run) return;
        using Value = std::remove_reference_t<decltype(value)>;
        value = info.value(std::string(f.key), Value(value));
    });
    e.host = hostName();
    e.glassay_version = kVersion;
    e.started = isoNowUtc();
    return e;
}

nlohmann::json describeGate(const RunOptions& o, const Registry& registry) {
    nlohmann::json g = nlohmann::json::object();
    if (o.gate.baseline) g["baseline"] = o.gate.baselinePath;
    if (o.gate.skips) g["skips"] = o.gate.skipsPath;
    if (o.gate.flakes) g["flakes"] = o.gate.flakesPath;
    g["retries"] = o.gate.retries;
    if (o.shard) g["shard"] = o.shard->text();
    std::vector<std::string> ids;
    for (const Case& c : registry.all()) ids.push_back(c.info.id);
    g["stale"] = gate::staleEntries(o.gate, ids);
    return g;
}

std::vector<const Case*> selectCases(const RunOptions& o, const Registry& registry) {
    std::vector<const Case*> cases = registry.select(o.filters);
    if (cases.empty()) {
        std::string globs;
        for (const std::string& f : o.filters) globs += (globs.empty() ? "" : " ") + f;
        throw UsageError("no case matches --filter " + globs);
    }
    return cases;
}

void createOutDir(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw UsageError("--out " + dir.string() + ": cannot create directory" +
                         (ec ? ": " + ec.message() : ""));
}

}  // namespace

nlohmann::json probeContext(const backend::Options& backend, double timeoutS,
                            std::optional<WorkerSpawn> spawn) {
    nlohmann::json info;
    InterruptGuard guard;
    const Registry none;  // `info` runs no case
    Launcher launcher(backend, CaseSettings{}, none, chooseSpawn(spawn), nullptr);
    startProbe(launcher, backend, timeoutS, info);
    return info;
}

int runSuite(const RunOptions& o, const Registry& registry) {
    const auto start = Clock::now();
    std::vector<const Case*> cases = selectCases(o, registry);
    createOutDir(o.settings.outDir);
    if (o.shard) cases = o.shard->pick(cases);
    nlohmann::json gate = describeGate(o, registry);
    for (const auto& stale : gate["stale"])
        std::printf("glassay: stale baseline line, no such case: %s\n",
                    stale.get<std::string>().c_str());
    if (o.settings.images != ImagePolicy::None) loadPngCodecForWorkers();
    InterruptGuard guard;
    nlohmann::json info;
    Launcher launcher(o.backend, o.settings, registry, chooseSpawn(o.spawn), o.stats);
    const auto probeStart = Clock::now();
    auto first = startProbe(launcher, o.backend, o.timeoutS, info);
    if (o.stats) o.stats->probe_s = secondsSince(probeStart);
    SuiteRun suite(o, std::move(cases), launcher);
    const int rc = suite.run(std::move(first), environmentFrom(info), std::move(gate));
    if (o.stats) o.stats->wall_s = secondsSince(start);
    return rc;
}

}  // namespace glassay::runner
