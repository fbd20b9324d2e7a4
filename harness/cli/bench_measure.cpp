#include "harness/cli/bench_measure.hpp"

#include <sys/resource.h>

#include <cstdlib>

#include "harness/runner/runner.hpp"
#include "reports/writers.hpp"

namespace glassay::cli {

namespace {

double loadAverage() {
    double l[1] = {0};
    return getloadavg(l, 1) == 1 ? l[0] : 0;
}

double maxRssMiB(int who) {
    rusage u = {};
    getrusage(who, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux reports KiB
}

}  // namespace

Measured measure(const RunSpec& spec, const Registry& registry) {
    Measured m;
    m.spec = spec;
    runner::RunOptions o;
    o.backend = spec.backend;
    o.settings.outDir = spec.outDir;
    o.settings.width = spec.width;
    o.settings.height = spec.height;
    o.settings.images = spec.images;
    o.filters = spec.filters;
    o.apis = spec.apis;
    o.jobs = spec.jobs;
    o.timeoutS = spec.timeoutS;
    o.gate.retries = 0;
    o.shard = spec.shard;
    o.spawn = spec.spawn;
    o.stats = &m.stats;
    o.quiet = true;
    m.load_before = loadAverage();
    m.exitCode = runner::runSuite(o, registry);
    m.load_after = loadAverage();
    m.self_max_rss_mib = maxRssMiB(RUSAGE_SELF);
    m.children_max_rss_mib = maxRssMiB(RUSAGE_CHILDREN);
    m.results = reports::readResultsJson(std::filesystem::path(spec.outDir) / "results.json");
    return m;
}

}  // namespace glassay::cli
