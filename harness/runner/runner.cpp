// runSuite and probeContext: what a run needs before its first case (the selection, the output
// directory, the gate's description, the probe worker) and what it reports about the context.
#include "harness/runner/runner.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <type_traits>

#include "harness/runner/host.hpp"
#include "harness/runner/interrupt.hpp"
#include "harness/runner/launcher.hpp"
#include "harness/runner/out_lock.hpp"
#include "harness/runner/suite_run.hpp"
#include "harness/version.hpp"
#include "reports/writers.hpp"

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
    if (o.gate.against) g["against"] = o.gate.against->path;
    g["retries"] = o.gate.retries;
    if (o.shard) g["shard"] = o.shard->text();
    std::vector<std::string> ids;
    for (const Case& c : registry.all()) ids.push_back(c.info.id);
    g["stale"] = gate::staleEntries(o.gate, ids);
    return g;
}

std::string joined(const std::vector<std::string>& words) {
    std::string out;
    for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
    return out;
}

UsageError noCaseMatches(const RunOptions& o, const std::vector<ClientApi>& apis) {
    std::vector<std::string> names;
    for (ClientApi a : apis) names.emplace_back(toString(a));
    return UsageError("no case matches --filter " + joined(o.filters) + " on --api " +
                      joined(names));
}

std::vector<const Case*> selectCases(const RunOptions& o, const Registry& registry,
                                     const std::vector<ClientApi>& apis) {
    std::vector<const Case*> cases = registry.select(o.filters, apis);
    if (o.ids) {
        std::map<std::string, const Case*> byId;
        for (const Case* c : cases) byId[c->info.id] = c;
        cases.clear();
        for (const std::string& id : *o.ids)
            if (auto it = byId.find(id); it != byId.end()) cases.push_back(it->second);
    }
    if (cases.empty()) throw noCaseMatches(o, apis);
    return cases;
}

std::vector<ClientApi> askedApis(const RunOptions& o) {
    if (!o.apis.empty()) return o.apis;
    return {kClientApis.begin(), kClientApis.end()};
}

// The APIs whose cases run or are skipped: those asked for, less (in a run that named none)
// those the backend cannot make at all. Each API without a context is said once, here.
std::vector<ClientApi> apisOfRun(const RunOptions& o, const ApiProbe& probe,
                                 const std::vector<const Case*>& cases) {
    std::vector<ClientApi> out;
    for (ClientApi api : askedApis(o)) {
        const bool dropped =
            o.apis.empty() &&
            std::find(probe.byDesign.begin(), probe.byDesign.end(), api) != probe.byDesign.end();
        if (dropped) continue;
        out.push_back(api);
        auto why = probe.unavailable.find(api);
        if (why == probe.unavailable.end()) continue;
        const auto n = std::count_if(cases.begin(), cases.end(),
                                     [&](const Case* c) { return c->info.api == api; });
        if (n == 0) continue;  // gtest mode asks for every API, whatever it selected
        std::fprintf(stderr, "glassay: %s: %s; its %td case(s) are skipped\n",
                     std::string(toString(api)).c_str(), why->second.c_str(), n);
    }
    return out;
}

void createOutDir(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw UsageError("--out " + dir.string() + ": cannot create directory" +
                         (ec ? ": " + ec.message() : ""));
}

// The cases of an earlier results.json in `dir`; none when there is none or it cannot be read.
std::vector<reports::CaseResult> earlierResults(const std::filesystem::path& dir) {
    const auto file = dir / "results.json";
    if (!std::filesystem::exists(file)) return {};
    try {
        return reports::readResultsJson(file).cases;
    } catch (const reports::ResultsError& e) {
        std::fprintf(stderr, "glassay: %s; starting a new one\n", e.what());
        return {};
    }
}

}  // namespace

nlohmann::json probeContext(const backend::Options& backend, double timeoutS,
                            const std::vector<ClientApi>& apis, std::optional<WorkerSpawn> spawn) {
    ApiProbe probe;
    InterruptGuard guard;
    const Registry none;  // `info` runs no case
    Launcher launcher(backend, CaseSettings{}, none, chooseSpawn(spawn), nullptr);
    const std::vector<ClientApi> all(kClientApis.begin(), kClientApis.end());
    startProbe(launcher, backend, timeoutS, apis.empty() ? all : apis, probe);
    return probe.info;
}

int runSuite(const RunOptions& o, const Registry& registry) {
    const auto start = Clock::now();
    std::vector<const Case*> cases = selectCases(o, registry, askedApis(o));
    createOutDir(o.settings.outDir);
    const OutDirLock lock(o.settings.outDir);
    if (o.shard) cases = o.shard->pick(cases);
    nlohmann::json gate = describeGate(o, registry);
    for (const auto& stale : gate["stale"])
        std::fprintf(o.quiet ? stderr : stdout, "glassay: stale baseline line, no such case: %s\n",
                     stale.get<std::string>().c_str());
    if (o.settings.images != ImagePolicy::None) loadPngCodecForWorkers();
    InterruptGuard guard;
    ApiProbe probe;
    Launcher launcher(o.backend, o.settings, registry, chooseSpawn(o.spawn), o.stats);
    const auto probeStart = Clock::now();
    auto first = startProbe(launcher, o.backend, o.timeoutS, askedApis(o), probe);
    if (o.stats) o.stats->probe_s = secondsSince(probeStart);
    const std::vector<ClientApi> apis = apisOfRun(o, probe, cases);
    std::erase_if(cases, [&](const Case* c) {
        return std::find(apis.begin(), apis.end(), c->info.api) == apis.end();
    });
    if (cases.empty()) throw noCaseMatches(o, apis);
    SuiteRun suite(o, std::move(cases), launcher);
    if (o.keepEarlierResults) suite.keepEarlierResults(earlierResults(o.settings.outDir));
    std::map<ClientApi, std::string> skipped;
    for (ClientApi api : apis)
        if (probe.unavailable.count(api)) skipped[api] = probe.unavailable.at(api);
    const int rc = suite.run(std::move(first), environmentFrom(probe.info), std::move(gate),
                             std::move(skipped));
    if (o.stats) o.stats->wall_s = secondsSince(start);
    return rc;
}

}  // namespace glassay::runner
