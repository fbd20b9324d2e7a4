#include "harness/cli/gtest_mode.hpp"

#include <signal.h>
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "harness/cli/gtest_filter.hpp"
#include "harness/cli/gtest_printer.hpp"

namespace glassay::cli {

namespace {

// Long enough never to fire: in gtest mode a hang is deqp-runner's to time (its Timeout status),
// unless --timeout is given.
constexpr double kNoTimeoutS = 1e8;

// The default --out: one directory per deqp-runner thread, which runs one invocation at a time.
std::filesystem::path threadOutDir() {
    const char* thread = std::getenv("DEQP_RUNNER_THREAD");
    std::string n = thread ? thread : "0";
    if (n.empty() || n.find_first_not_of("0123456789") != std::string::npos)
        throw runner::UsageError("DEQP_RUNNER_THREAD=" + n + ": expected a thread number");
    return std::filesystem::absolute("glassay-gtest") / ("thread-" + n);
}

// The cases the run flags and --gtest_filter select, in registry order.
std::vector<const Case*> selected(const GtestRequest& request, const runner::RunOptions& o,
                                  const Registry& registry) {
    std::vector<const Case*> cases = registry.select(o.filters, o.apis);
    if (o.shard) cases = o.shard->pick(cases);
    if (request.filter) {
        const GtestFilter filter(*request.filter);
        std::erase_if(cases, [&](const Case* c) { return !filter.matches(c->info.id); });
    }
    // Suite by suite, as GoogleTest lists and runs them: the registry interleaves the APIs.
    std::map<std::string, std::size_t> suiteOrder;
    for (const Case* c : cases) suiteOrder.emplace(gtestSuiteOf(c->info.id), suiteOrder.size());
    std::stable_sort(cases.begin(), cases.end(), [&](const Case* a, const Case* b) {
        return suiteOrder.at(gtestSuiteOf(a->info.id)) < suiteOrder.at(gtestSuiteOf(b->info.id));
    });
    return cases;
}

// GoogleTest's listing: "group." then "  test" lines. No id has a dot in its last segment, so the
// group is everything up to its last dot.
int listTests(const std::vector<const Case*>& cases) {
    std::string group;
    for (const Case* c : cases) {
        const std::string& id = c->info.id;
        const std::size_t dot = id.rfind('.');
        const std::string g = id.substr(0, dot + 1);
        if (g != group) std::printf("%s\n", g.c_str());
        group = g;
        std::printf("  %s\n", id.substr(dot + 1).c_str());
    }
    return 0;
}

// GoogleTest's answer to a crash: the process dies by a signal right after the RUN line. No core
// file: the driver's crash was in the worker, whose report says where.
[[noreturn]] void dieLikeACrashedTest() {
    std::fflush(nullptr);
    const rlimit noCore{0, 0};
    setrlimit(RLIMIT_CORE, &noCore);
    signal(SIGABRT, SIG_DFL);
    raise(SIGABRT);
    std::_Exit(134);
}

}  // namespace

std::optional<GtestRequest> takeGtestFlags(std::vector<std::string>& args) {
    std::optional<GtestRequest> request;
    std::vector<std::string> rest;
    for (const std::string& a : args) {
        if (a.rfind("--gtest_", 0) != 0) {
            rest.push_back(a);
            continue;
        }
        if (!request) request.emplace();
        if (a == "--gtest_list_tests")
            request->listTests = true;
        else if (a.rfind("--gtest_filter=", 0) == 0)
            request->filter = a.substr(15);
        else
            throw runner::UsageError(a +
                                     ": unknown GoogleTest flag (glassay knows "
                                     "--gtest_list_tests and --gtest_filter=PATTERNS)");
    }
    args = std::move(rest);
    return request;
}

int gtestCommand(const GtestRequest& request, runner::RunOptions o, const Registry& registry,
                 const GivenRunFlags& given) {
    // Every API, also those the backend cannot make: their cases are listed and then SKIPPED
    // with the reason, rather than missing from the run deqp-runner asked for.
    if (o.apis.empty()) o.apis.assign(kClientApis.begin(), kClientApis.end());
    const std::vector<const Case*> cases = selected(request, o, registry);
    if (request.listTests) return listTests(cases);

    std::vector<std::string> ids;
    for (const Case* c : cases) ids.push_back(c->info.id);
    GtestPrinter printer(ids);
    printer.begin(request.filter);
    if (cases.empty()) return printer.end();  // as GoogleTest: nothing to run is no error

    if (!given.out) o.settings.outDir = threadOutDir();
    if (!given.timeout) o.timeoutS = kNoTimeoutS;
    if (!given.retries) o.gate.retries = 0;  // deqp-runner re-runs failures itself
    o.jobs = 1;  // deqp-runner runs invocations in parallel; each prints one test at a time
    o.quiet = true;
    o.observer = &printer;
    o.keepEarlierResults = true;
    o.shard.reset();  // applied above
    o.filters.clear();
    o.ids = ids;
    const int rc = runner::runSuite(o, registry);
    if (rc == runner::kExitStopped) dieLikeACrashedTest();
    const int gtestRc = printer.end();
    return rc == 130 ? rc : gtestRc;
}

}  // namespace glassay::cli
