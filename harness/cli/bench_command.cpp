#include "harness/cli/bench_command.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include <fmt/format.h>

#include "harness/cli/bench_measure.hpp"
#include "harness/cli/bench_summary.hpp"
#include "harness/cli/bench_text.hpp"
#include "harness/gl/client_api.hpp"
#include "harness/runner/runner.hpp"
#include "reports/writers.hpp"

namespace glassay::cli {

namespace {

constexpr int kInterrupted = 130;

void parseBenchSize(const std::string& s, int& w, int& h) {
    char x = 0, extra = 0;
    // Twice the size must stay within --size's range for --scaling.
    if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 16 ||
        h < 16 || w > 4096 || h > 4096)
        throw runner::UsageError("--size " + s + ": expected WIDTHxHEIGHT between 16 and 4096");
}

struct Bench {
    const BenchOptions& opt;
    const Registry& registry;
    std::filesystem::path out;
    RunSpec base;

    Measured run(const std::string& label, int w, int h, int jobs,
                 std::optional<gate::Shard> shard = {}) {
        RunSpec spec = base;
        spec.label = label;
        spec.width = w;
        spec.height = h;
        spec.jobs = jobs;
        spec.shard = shard;
        spec.outDir = (out / label).string();
        std::fprintf(stderr, "glassay bench: running %s\n", label.c_str());
        Measured m = measure(spec, registry);
        if (m.exitCode == kInterrupted) throw Interrupted{};
        return m;
    }
    struct Interrupted {};
};

std::string sizeLabel(int w, int h, int jobs, const std::string& what = "") {
    return fmt::format("{}x{}-j{}{}", w, h, jobs, what);
}

Scaling measureScaling(Bench& b, const Measured& main) {
    Scaling s;
    const int w = main.spec.width, h = main.spec.height;
    // The main run stands for its own point of the grid when it is one.
    auto point = [&](int pw, int ph, int jobs) {
        if (pw == w && ph == h && jobs == main.spec.jobs) return scalingPoint(main);
        return scalingPoint(b.run(sizeLabel(pw, ph, jobs), pw, ph, jobs));
    };
    for (int f : {1, 2})
        for (int jobs : {1, 2}) s.grid.push_back(point(w * f, h * f, jobs));
    // Subsets with the same mix of families: every 4th case, every 2nd, all (jobs 1, so that
    // the time is the sum of the cases' and the line's slope is the cost of one case).
    s.subsets.push_back(
        scalingPoint(b.run(sizeLabel(w, h, 1, "-quarter"), w, h, 1, gate::Shard{1, 4})));
    s.subsets.push_back(
        scalingPoint(b.run(sizeLabel(w, h, 1, "-half"), w, h, 1, gate::Shard{1, 2})));
    for (const ScalingPoint& p : s.grid)
        if (p.width == w && p.height == h && p.jobs == 1) s.subsets.push_back(p);
    s.cases_fit = fitLine(s.subsets);
    return s;
}

}  // namespace

CLI::App* addBenchCommand(CLI::App& app, BenchOptions& o) {
    o.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    auto* b = app.add_subcommand("bench", "Run the suite and show where its time goes");
    b->add_option("--backend", o.backend, "GL backend")
        ->check(CLI::IsMember({"osmesa", "egl"}))
        ->capture_default_str();
    b->add_option("--device", o.device, "EGL device index (eglQueryDevicesEXT order)")
        ->check(CLI::NonNegativeNumber);
    b->add_option("--filter", o.filters, "Shell-style glob over the id (repeatable)");
    b->add_option(
         "--api", o.apis,
         "APIs to run (" + knownClientApis() + "; default: every API the backend can create)")
        ->delimiter(',');
    b->add_option("--jobs", o.jobs, "Worker processes in parallel")
        ->check(CLI::Range(1, 256))
        ->capture_default_str();
    b->add_option("--size", o.size, "Framebuffer size, WIDTHxHEIGHT")->capture_default_str();
    b->add_option("--out", o.out, "Directory for bench.json and the runs' reports")
        ->capture_default_str();
    b->add_option("--timeout", o.timeoutS, "Seconds before a case's process is killed")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    b->add_flag("--scaling", o.scaling,
                "Also run at twice the size, with --jobs 1 and 2, and on subsets of the cases");
    b->add_option("--spawn", o.spawn, "How workers start (default: as glassay run)")
        ->check(CLI::IsMember({"fork", "exec"}));
    b->add_option("--images", o.images,
                  "Which cases keep their images, as glassay run --images: all, failing, none")
        ->check(CLI::IsMember({"all", "failing", "none"}))
        ->capture_default_str();
    return b;
}

int benchCommand(const BenchOptions& o, const Registry& registry) {
    Bench b{o, registry, std::filesystem::absolute(o.out), {}};
    b.base.backend.name = o.backend;
    if (o.device >= 0) b.base.backend.device = o.device;
    b.base.filters = o.filters;
    for (const std::string& name : o.apis) {
        const auto api = clientApiFromString(name);
        if (!api)
            throw runner::UsageError("--api " + name +
                                     ": unknown API (known: " + knownClientApis() + ")");
        b.base.apis.push_back(*api);
    }
    b.base.timeoutS = o.timeoutS;
    b.base.images = *imagePolicyFromString(o.images);
    b.base.spawn = runner::chooseSpawn(
        o.spawn.empty() ? std::nullopt
                        : std::optional(o.spawn == "exec" ? runner::WorkerSpawn::Exec
                                                          : runner::WorkerSpawn::Fork));
    int w = 0, h = 0;
    parseBenchSize(o.size, w, h);
    if (registry.select(o.filters, b.base.apis).empty())
        throw runner::UsageError("no case matches the --filter given");
    std::error_code ec;
    std::filesystem::create_directories(b.out, ec);
    if (ec) throw runner::UsageError("--out " + o.out + ": " + ec.message());

    // A process loads the PNG module once (reports/png_codec.hpp): here, before any run, so that
    // the first run does not pay for all of them; its cost is shown apart.
    double pngModuleS = 0;
    if (b.base.images != ImagePolicy::None) {
        const auto before = std::chrono::steady_clock::now();
        reports::loadPngCodec();
        pngModuleS =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();
    }

    try {
        const Measured main = b.run(sizeLabel(w, h, o.jobs), w, h, o.jobs);
        RunSummary summary = summarize(main);
        summary.runner.png_module = pngModuleS;
        std::string text = benchText(summary, main.results.environment);
        nlohmann::json j = {{"schema", "glassay.bench.v1"},
                            {"environment", reports::toJson(main.results.environment)},
                            {"run", toJson(summary)}};
        j["environment"].erase("extensions");  // results.json keeps them
        if (o.scaling) {
            const Scaling s = measureScaling(b, main);
            text += "\n" + scalingText(s);
            j["scaling"] = toJson(s);
        }
        std::fputs(text.c_str(), stdout);
        reports::writeFileAtomically(b.out / "bench.json", j.dump(2) + "\n");
        std::printf("glassay bench: %s\n", (b.out / "bench.json").c_str());
        return 0;
    } catch (const Bench::Interrupted&) {
        std::fprintf(stderr, "glassay bench: interrupted\n");
        return kInterrupted;
    }
}

}  // namespace glassay::cli
