#include "harness/cli/cli.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "cases/all_cases.hpp"
#include "harness/cli/bench_command.hpp"
#include "harness/cli/compare_command.hpp"
#include "harness/cli/gtest_mode.hpp"
#include "harness/cli/info_text.hpp"
#include "harness/cli/matrix_command.hpp"
#include "harness/gate/lists.hpp"
#include "harness/gate/merge.hpp"
#include "harness/gate/shard.hpp"
#include "harness/runner/runner.hpp"
#include "harness/runner/worker_main.hpp"
#include "harness/version.hpp"
#include "reports/writers.hpp"

namespace glassay::cli {

namespace {

constexpr int kExitUsage = 2;
constexpr int kExitNoContext = 3;

int usageError(const std::string& line) {
    std::fprintf(stderr, "glassay: %s\n", line.c_str());
    return kExitUsage;
}

struct BackendFlags {
    std::string name = "osmesa";
    int device = -1;

    void addTo(CLI::App* app) {
        app->add_option("--backend", name, "GL backend")
            ->check(CLI::IsMember({"osmesa", "egl"}))
            ->capture_default_str();
        app->add_option("--device", device, "EGL device index (eglQueryDevicesEXT order)")
            ->check(CLI::NonNegativeNumber);
    }
    backend::Options options() const {
        backend::Options o;
        o.name = name;
        if (device >= 0) o.device = device;
        return o;
    }
};

// --api gl,gles3: the APIs a command applies to; none named means every API.
struct ApiFlag {
    std::vector<std::string> names;

    void addTo(CLI::App* app, const std::string& what) {
        app->add_option("--api", names, what)->delimiter(',');
    }
    std::vector<ClientApi> apis() const {
        std::vector<ClientApi> out;
        for (const std::string& n : names) {
            const auto api = clientApiFromString(n);
            if (!api)
                throw runner::UsageError("--api " + n +
                                         ": unknown API (known: " + knownClientApis() + ")");
            if (std::find(out.begin(), out.end(), *api) == out.end()) out.push_back(*api);
        }
        return out;
    }
};

void parseSize(const std::string& s, runner::CaseSettings& out) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 16 ||
        h < 16 || w > 8192 || h > 8192)
        throw runner::UsageError("--size " + s + ": expected WIDTHxHEIGHT between 16 and 8192");
    out.width = w;
    out.height = h;
}

// Every command's flags, bound to CLI11 (which keeps references: the struct must not move).
struct Commands {
    BackendFlags backendFlags;
    ApiFlag apiFlag;                   // list, info, run, bench
    std::vector<std::string> filters;  // list
    bool json = false;                 // info
    // run (outDir, size and images also worker)
    runner::RunOptions runOpt;
    std::string outDir = "glassay-report", size = "256x256", images = "all";
    std::string baselineFile, skipsFile, flakesFile, againstRun, shard;
    std::string reportDir;  // report
    std::string compareOld, compareNew, compareOut;
    double threshold = 5;
    std::vector<std::string> matrixRuns;
    std::string matrixOut;
    gate::MergeOptions mergeOpt;
    std::vector<std::string> mergeInputs;
    std::string mergeOut;
    BenchOptions benchOpt;
    runner::WorkerArgs workerArgs;
    std::optional<GtestRequest> gtest;  // `glassay --gtest_...`: run with GoogleTest's protocol

    CLI::App *list = nullptr, *info = nullptr, *run = nullptr, *report = nullptr,
             *compare = nullptr, *matrix = nullptr, *merge = nullptr, *bench = nullptr,
             *worker = nullptr;

    void addTo(CLI::App& app);
    int execute(const Registry& registry);

  private:
    void addRun(CLI::App& app);
    void addReportCompareMerge(CLI::App& app);
    void addWorker(CLI::App& app);
    int runCommand(const Registry& registry);
};

// In the order `glassay --help` lists them.
void Commands::addTo(CLI::App& app) {
    list = app.add_subcommand("list", "Print the id of every case, one per line");
    list->add_option("--filter", filters, "Shell-style glob over the id (repeatable, OR'ed)");
    apiFlag.addTo(list,
                  "Only the cases of these APIs (" + knownClientApis() + "; comma-separated)");

    info = app.add_subcommand("info", "Describe the GL context a backend creates");
    backendFlags.addTo(info);
    apiFlag.addTo(info, "Describe a context of each of these APIs (default: every API)");
    info->add_flag("--json", json, "Machine-readable output");

    addRun(app);
    addReportCompareMerge(app);
    bench = addBenchCommand(app, benchOpt);
    addWorker(app);
}

void Commands::addRun(CLI::App& app) {
    runOpt.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    run = app.add_subcommand("run", "Run cases and write a report");
    backendFlags.addTo(run);
    apiFlag.addTo(
        run, "APIs to run (" + knownClientApis() + "; default: every API the backend can create)");
    run->add_option("--filter", runOpt.filters, "Shell-style glob over the id (repeatable)");
    run->add_option("--out", outDir, "Report directory")->capture_default_str();
    run->add_option("--jobs", runOpt.jobs, "Worker processes in parallel")
        ->check(CLI::Range(1, 256))
        ->capture_default_str();
    run->add_option("--timeout", runOpt.timeoutS, "Seconds before a case's process is killed")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    run->add_option("--size", size, "Framebuffer size, WIDTHxHEIGHT")->capture_default_str();
    run->add_option("--images", images,
                    "Which cases keep their PNG/EXR images: all, or failing (those that do not "
                    "pass), or none")
        ->check(CLI::IsMember({"all", "failing", "none"}))
        ->capture_default_str();
    run->add_option("--baseline", baselineFile,
                    "Known failures: lines case-id,Fail|Crash|Timeout|Warn");
    run->add_option("--skips", skipsFile, "Cases not to run: one regular expression per line");
    run->add_option("--flakes", flakesFile, "Known flaky cases: one regular expression per line");
    run->add_option("--against", againstRun,
                    "An earlier run (its directory or results.json): a quality metric worse than "
                    "there beyond its noise band, or a rule failing that passed there, fails");
    run->add_option("--retries", runOpt.gate.retries,
                    "Extra attempts, each in a fresh process, for an unexpected failure")
        ->check(CLI::Range(0, 20))
        ->capture_default_str();
    run->add_option("--shard", shard,
                    "Run the K-th of N interleaved parts (default: "
                    "CI_NODE_INDEX/CI_NODE_TOTAL when set)");
}

void Commands::addReportCompareMerge(CLI::App& app) {
    report = app.add_subcommand("report", "Rebuild index.html and junit.xml of a report");
    report->add_option("DIR", reportDir, "Report directory holding results.json")->required();

    compare = app.add_subcommand("compare", "Compare two runs: regressions, fixes, drifts");
    compare->add_option("OLD", compareOld, "results.json or its directory")->required();
    compare->add_option("NEW", compareNew, "results.json or its directory")->required();
    compare->add_option("--out", compareOut, "Write an HTML comparison into this directory");
    compare->add_option("--threshold", threshold, "Metric drift worth reporting, in percent")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();

    matrix = app.add_subcommand("matrix", "Several runs side by side: what differs between them");
    matrix
        ->add_option("RUN", matrixRuns,
                     "[NAME=]DIR: a report directory (or its results.json), columns in this "
                     "order (earlier -> later)")
        ->required();
    matrix->add_option("--out", matrixOut, "Directory for index.html and matrix.json")->required();

    merge = app.add_subcommand("merge", "Combine shard reports into one");
    merge->add_option("DIR", mergeInputs, "Shard report directories")->required();
    merge->add_option("--out", mergeOut, "Merged report directory")->required();
    merge->add_flag("--allow-mixed", mergeOpt.allowMixed,
                    "Accept shards from different renderers, versions or glassay builds");
}

void Commands::addWorker(CLI::App& app) {
    worker = app.add_subcommand("worker", "");  // internal: started by `run`
    worker->group("");
    backendFlags.addTo(worker);
    worker->add_option("--out", outDir);
    worker->add_option("--size", size);
    worker->add_option("--images", images)->check(CLI::IsMember({"all", "failing", "none"}));
}

int Commands::execute(const Registry& registry) {
    if (*list) {
        const std::vector<ClientApi> apis = apiFlag.apis();
        for (const Case* c : registry.select(filters, apis))
            std::printf("%s\n", c->info.id.c_str());
        return 0;
    }
    if (*info) {
        const nlohmann::json j = runner::probeContext(backendFlags.options(), 60, apiFlag.apis());
        std::cout << (json ? j.dump(2) + "\n" : infoText(j));
        return 0;
    }
    if (*report) {
        const std::filesystem::path dir = reportDir;
        const auto results = reports::readResultsJson(dir / "results.json");
        reports::writeHtml(dir, results);
        reports::writeJunit(dir, results);
        std::printf("glassay: report: %s\n", (dir / "index.html").c_str());
        return 0;
    }
    if (*compare) {
        return compareCommand(
            compareOld, compareNew,
            compareOut.empty() ? std::nullopt : std::optional<std::string>(compareOut), threshold);
    }
    if (*matrix) return matrixCommand(matrixRuns, matrixOut);
    if (*merge) {
        for (const std::string& in : mergeInputs) mergeOpt.inputs.push_back(in);
        mergeOpt.out = mergeOut;
        return gate::mergeRuns(mergeOpt, registry);
    }
    if (*bench) return benchCommand(benchOpt, registry);
    if (*worker) {
        workerArgs.backend = backendFlags.options();
        workerArgs.settings.outDir = outDir;
        workerArgs.settings.images = *imagePolicyFromString(images);
        parseSize(size, workerArgs.settings);
        return runner::workerMain(workerArgs, registry);
    }
    return runCommand(registry);
}

int Commands::runCommand(const Registry& registry) {
    runOpt.backend = backendFlags.options();
    runOpt.apis = apiFlag.apis();
    // Every list is read before anything starts: a bad line stops the run here.
    if (!baselineFile.empty()) {
        runOpt.gate.baseline = gate::Baseline::read(baselineFile);
        runOpt.gate.baselinePath = baselineFile;
    }
    if (!skipsFile.empty()) {
        runOpt.gate.skips = gate::PatternList::read(skipsFile);
        runOpt.gate.skipsPath = skipsFile;
    }
    if (!flakesFile.empty()) {
        runOpt.gate.flakes = gate::PatternList::read(flakesFile);
        runOpt.gate.flakesPath = flakesFile;
    }
    if (!againstRun.empty() && gtest)
        // deqp-runner reads each test's own status: a comparison with another run is not one.
        throw runner::UsageError(
            "--against is not a GoogleTest flag: compare the runs with glassay compare, or run "
            "glassay run --against outside deqp-runner");
    if (!againstRun.empty()) runOpt.gate.against = gate::Against::read(againstRun);
    runOpt.shard = gate::chooseShard(shard);
    runOpt.settings.outDir = std::filesystem::absolute(outDir);
    runOpt.settings.images = *imagePolicyFromString(images);
    parseSize(size, runOpt.settings);
    if (gtest)
        return gtestCommand(
            *gtest, runOpt, registry,
            {run->count("--out") > 0, run->count("--timeout") > 0, run->count("--retries") > 0});
    return runner::runSuite(runOpt, registry);
}

}  // namespace

int main(int argc, char** argv) {
    Registry registry;
    cases::addAll(registry);

    CLI::App app{
        "glassay: GL conformance for cube maps, anisotropic filtering, DOT3 combiners "
        "and stencil shadow volumes"};
    app.set_version_flag("--version", std::string(kVersion));
    app.require_subcommand(1);
    Commands commands;
    commands.addTo(app);

    const std::set<std::string> names = {"list",   "info",  "run",    "report", "compare",
                                         "matrix", "merge", "worker", "bench"};
    if (argc > 1 && argv[1][0] != '-' && !names.count(argv[1]))
        return usageError(fmt::format(
            "unknown command '{}' (known: list, info, run, report, compare, matrix, merge, bench)",
            argv[1]));
    // GoogleTest's flags (deqp-runner's gtest-runner) make the rest `run`'s flags.
    std::vector<std::string> args(argv, argv + argc);
    try {
        commands.gtest = takeGtestFlags(args);
    } catch (const runner::UsageError& e) {
        return usageError(e.what());
    }
    if (commands.gtest) args.insert(args.begin() + 1, "run");
    std::vector<char*> argvParsed;
    for (std::string& a : args) argvParsed.push_back(a.data());
    try {
        app.parse(static_cast<int>(argvParsed.size()), argvParsed.data());
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return usageError(e.what());
    }

    try {
        return commands.execute(registry);
    } catch (const runner::UsageError& e) {
        return usageError(e.what());
    } catch (const backend::BackendOptionError& e) {
        return usageError(e.what());
    } catch (const reports::ResultsError& e) {
        return usageError(e.what());
    } catch (const gate::InputError& e) {
        return usageError(e.what());
    } catch (const runner::NoContextError& e) {
        std::fprintf(stderr, "glassay: %s\n", e.what());
        return kExitNoContext;
    } catch (const std::exception& e) {
        // An unwritable report directory, a full disk: what was written stays as it was.
        return usageError(e.what());
    }
}

}  // namespace glassay::cli
