#include "harness/cli/bench_text.hpp"

#include <functional>

#include <fmt/format.h>

#include "harness/registry.hpp"

namespace glassay::cli {

namespace {

double pct(double part, double whole) {
    return whole > 0 ? 100.0 * part / whole : 0;
}

// The families in registry order, then any other feature the run had.
std::vector<std::string> familyOrder(const std::map<std::string, Costs>& families) {
    std::vector<std::string> order;
    for (std::string_view f : kFeatures)
        if (families.count(std::string(f))) order.emplace_back(f);
    for (const auto& [f, c] : families)
        if (std::find(order.begin(), order.end(), f) == order.end()) order.push_back(f);
    return order;
}

std::string phaseTable(const RunSummary& s) {
    const std::vector<std::string> fams = familyOrder(s.families);
    std::string out =
        fmt::format("{:<34}{:>9}{:>7}", "in the workers (core-seconds)", "total", "%");
    for (const std::string& f : fams) out += fmt::format("{:>10}", f);
    out += "\n";
    using Part = std::function<double(const Costs&)>;
    const std::pair<const char*, Part> rows[] = {
        {"setup (the case's own)", [](const Costs& c) { return c.setup; }},
        {"render", [](const Costs& c) { return c.render; }},
        {"readback", [](const Costs& c) { return c.readback; }},
        {"reference", [](const Costs& c) { return c.reference; }},
        {"analysis", [](const Costs& c) { return c.analysis; }},
        {"artifacts (PNG/EXR images)", [](const Costs& c) { return c.artifacts; }},
        {"unscoped (body, no phase)", [](const Costs& c) { return c.unphased; }},
        {"context (fresh per case)", [](const Costs& c) { return c.context; }},
        {"framebuffer (harness FBO)", [](const Costs& c) { return c.fbo; }},
        {"teardown, cleaning, other",
         [](const Costs& c) { return c.teardown + c.clean + c.other; }},
        {"= case durations", [](const Costs& c) { return c.duration; }},
        {"cases", [](const Costs& c) { return double(c.cases); }},
        {"artifact files", [](const Costs& c) { return double(c.files); }},
        {"reference results reused", [](const Costs& c) { return double(c.memo_hits); }},
        {"reference results computed", [](const Costs& c) { return double(c.memo_misses); }},
    };
    for (const auto& [name, part] : rows) {
        const std::string_view n(name);
        const bool count = n == "cases" || n == "artifact files" || n.starts_with("reference r");
        out += count ? fmt::format("  {:<32}{:>9.0f}{:>7}", name, part(s.total), "")
                     : fmt::format("  {:<32}{:>9.3f}{:>6.1f}%", name, part(s.total),
                                   pct(part(s.total), s.total.duration));
        for (const std::string& f : fams)
            out += count ? fmt::format("{:>10.0f}", part(s.families.at(f)))
                         : fmt::format("{:>10.3f}", part(s.families.at(f)));
        out += "\n";
    }
    out += "  GL share (render + readback)  ";
    out += fmt::format("{:>13.1f}%", pct(s.total.gl(), s.total.duration));
    for (const std::string& f : fams) {
        const Costs& c = s.families.at(f);
        out += fmt::format("{:>9.1f}%", pct(c.gl(), c.duration));
    }
    // The same without the harness's fixed cost per case (fresh context, FBO, teardown), which
    // has its own line below: the share of what the cases themselves spend.
    out += "\n  GL share, harness cost aside  ";
    out += fmt::format("{:>13.1f}%", pct(s.total.gl(), s.total.duration - s.total.harness()));
    for (const std::string& f : fams) {
        const Costs& c = s.families.at(f);
        out += fmt::format("{:>9.1f}%", pct(c.gl(), c.duration - c.harness()));
    }
    // Per framebuffer pixel, what scales with the size: how the reference's cost per pixel
    // compares with the GL's decides the share at any size.
    const double pixels = double(s.width) * s.height;
    auto perPixel = [&](const char* name, auto part) {
        out += fmt::format("\n  {:<32}", name);
        auto ns = [&](const Costs& c) { return c.cases ? 1e9 * part(c) / (c.cases * pixels) : 0; };
        out += fmt::format("{:>9.1f}{:>7}", ns(s.total), "");
        for (const std::string& f : fams) out += fmt::format("{:>10.1f}", ns(s.families.at(f)));
    };
    if (pixels > 0) {
        perPixel("GL, ns per case and pixel", [](const Costs& c) { return c.gl(); });
        perPixel("reference, ns per case and pixel", [](const Costs& c) { return c.reference; });
    }
    return out + "\n";
}

std::string runnerTable(const RunSummary& s) {
    const RunnerCosts& r = s.runner;
    std::string out = "in the runner, outside the cases (seconds)\n";
    out += fmt::format("  {:<52}{:>8.3f}\n", "probe worker: start, context, description", r.probe);
    out += fmt::format("  {:<52}{:>8.3f}  (to the worker loop {:.3f})\n",
                       fmt::format("{} more workers ({}): start to backend open", r.workers,
                                   s.spawn == "fork" ? "forked" : "exec'd"),
                       r.worker_start, r.worker_to_main);
    out += fmt::format("  {:<52}{:>8.3f}  (request waits {:.3f}, answer waits {:.3f})\n",
                       "request to result beyond the case (IPC, JSON)", r.roundtrip, r.to_worker,
                       r.to_runner);
    out += fmt::format("  {:<52}{:>8.3f}\n",
                       fmt::format("results.json, rewritten {} times", r.results_json_writes),
                       r.results_json);
    out +=
        fmt::format("  {:<52}{:>8.3f}\n", "index.html, junit.xml, failures.txt", r.final_reports);
    if (r.png_module > 0)
        out += fmt::format("  {:<52}{:>8.3f}  (once per process, before the runs; not in wall)\n",
                           "PNG module loaded (OpenImageIO)", r.png_module);
    return out;
}

std::string caseTable(const std::string& title, const std::vector<CaseRow>& rows) {
    std::string out = fmt::format("{:<50}{:>10}{:>8}{:>9}  {}\n", title, "duration", "GL", "non-GL",
                                  "largest non-GL part");
    for (const CaseRow& r : rows)
        out += fmt::format("  {:<48}{:>8.3f} s{:>7.0f}%{:>7.3f} s  {} {:.3f} s{}\n", r.id,
                           r.duration, pct(r.gl, r.duration), r.duration - r.gl, r.top_other,
                           r.top_other_s, r.status == "pass" ? "" : " (" + r.status + ")");
    return out;
}

// Where each API's time goes: its cases cost a fresh context of their own API each.
std::string apiTable(const RunSummary& s) {
    std::string out = fmt::format("{:<30}{:>6}{:>10}{:>9}{:>9}{:>9}{:>9}{:>9}{:>8}\n",
                                  "per API (core-seconds)", "cases", "durations", "context", "FBO",
                                  "render", "readback", "refer.", "share");
    std::vector<std::string> order;
    for (ClientApi a : kClientApis)
        if (s.apis.count(std::string(toString(a)))) order.emplace_back(toString(a));
    for (const auto& [a, c] : s.apis)
        if (std::find(order.begin(), order.end(), a) == order.end()) order.push_back(a);
    for (const std::string& a : order) {
        const Costs& c = s.apis.at(a);
        out +=
            fmt::format("  {:<28}{:>6}{:>10.3f}{:>9.3f}{:>9.3f}{:>9.3f}{:>9.3f}{:>9.3f}{:>7.1f}%\n",
                        a, c.cases, c.duration, c.context, c.fbo, c.render, c.readback, c.reference,
                        pct(c.duration, s.total.duration));
    }
    return out;
}

std::string groupTable(const RunSummary& s) {
    std::vector<std::pair<std::string, const Costs*>> groups;
    for (const auto& [g, c] : s.groups) groups.push_back({g, &c});
    std::stable_sort(groups.begin(), groups.end(), [](const auto& a, const auto& b) {
        return a.second->duration - a.second->gl() > b.second->duration - b.second->gl();
    });
    if (groups.size() > 10) groups.resize(10);
    std::string out =
        fmt::format("{:<30}{:>6}{:>9}{:>7}{:>9}{:>9}{:>9}{:>9}{:>9}\n", "groups by non-GL time (s)",
                    "cases", "non-GL", "GL", "setup", "refer.", "analys.", "artif.", "harness");
    for (const auto& [g, c] : groups)
        out +=
            fmt::format("  {:<28}{:>6}{:>9.3f}{:>6.0f}%{:>9.3f}{:>9.3f}{:>9.3f}{:>9.3f}{:>9.3f}\n",
                        g, c->cases, c->duration - c->gl(), pct(c->gl(), c->duration), c->setup,
                        c->reference, c->analysis, c->artifacts, c->unphased + c->harness());
    return out;
}

}  // namespace

std::string benchText(const RunSummary& s, const reports::Environment& e) {
    std::string out = fmt::format(
        "glassay bench: {} cases on {}, {}, {}; {}x{}, --jobs {}, workers {}, "
        "--images {}\n",
        s.total.cases, e.backend, e.gl_renderer, e.gl_version, s.width, s.height, s.jobs,
        s.spawn == "fork" ? "forked from the runner" : "exec'd", s.images);
    out += fmt::format("load average {:.2f} before, {:.2f} after\n\n", s.load_before, s.load_after);
    out += fmt::format("wall {:.2f} s, {:.1f} cases/s; case durations sum to {:.2f} s\n\n", s.wall,
                       s.wall > 0 ? s.total.cases / s.wall : 0, s.total.duration);
    out += phaseTable(s) + "\n" + apiTable(s) + "\n" + runnerTable(s) + "\n";
    out += fmt::format(
        "fixed cost per case: {:.1f} ms (process, context, FBO, bookkeeping, core time)\n"
        "wall x jobs - case phases, per case: {:.1f} ms (idle cores included)\n",
        1e3 * s.fixed_per_case, 1e3 * s.overhead_per_case);
    out += fmt::format(
        "peak memory: largest worker {:.0f} MiB, runner {:.0f} MiB "
        "(getrusage RUSAGE_CHILDREN {:.0f} MiB)\n\n",
        s.worker_max_rss_mib, s.runner_max_rss_mib, s.children_max_rss_mib);
    out += caseTable("slowest ten cases", s.slowest) + "\n";
    out += caseTable("most non-GL time", s.most_non_gl) + "\n";
    out += groupTable(s);
    return out;
}

std::string scalingText(const Scaling& s) {
    std::string out = "scaling: the same cases at two sizes and with --jobs 1 and 2\n";
    out += fmt::format("  {:<14}{:>10}{:>7}{:>7}{:>9}{:>11}{:>9}{:>11}{:>9}\n", "run", "pixels",
                       "jobs", "cases", "wall s", "durations", "GL s", "ref+anal.", "harness");
    auto line = [](const ScalingPoint& p) {
        return fmt::format("  {:<14}{:>10}{:>7}{:>7}{:>9.2f}{:>11.2f}{:>9.2f}{:>11.2f}{:>9.2f}\n",
                           p.label, p.width * p.height, p.jobs, p.cases, p.wall, p.total.duration,
                           p.total.gl(), p.total.reference + p.total.analysis, p.total.harness());
    };
    for (const ScalingPoint& p : s.grid) out += line(p);
    // Growth with pixels at each job count, and with jobs at each size.
    for (const ScalingPoint& a : s.grid)
        for (const ScalingPoint& b : s.grid) {
            if (a.jobs != b.jobs || b.width * b.height <= a.width * a.height) continue;
            const double px = double(b.width * b.height) / (a.width * a.height);
            auto ratio = [](double x, double y) { return y > 0 ? x / y : 0; };
            out += fmt::format(
                "  {}x pixels, --jobs {}: wall x{:.2f}, GL x{:.2f}, reference+analysis x{:.2f}, "
                "artifacts x{:.2f}, harness x{:.2f}\n",
                px, a.jobs, ratio(b.wall, a.wall), ratio(b.total.gl(), a.total.gl()),
                ratio(b.total.reference + b.total.analysis, a.total.reference + a.total.analysis),
                ratio(b.total.artifacts, a.total.artifacts),
                ratio(b.total.harness(), a.total.harness()));
            std::string fam = "    per family, case durations:";
            for (const std::string& f : familyOrder(a.families)) {
                if (!b.families.count(f)) continue;
                fam += fmt::format(" {} {:.2f} -> {:.2f} s (x{:.2f});", f,
                                   a.families.at(f).duration, b.families.at(f).duration,
                                   ratio(b.families.at(f).duration, a.families.at(f).duration));
            }
            out += fam + "\n";
        }
    for (const ScalingPoint& a : s.grid)
        for (const ScalingPoint& b : s.grid)
            if (a.width == b.width && a.height == b.height && a.jobs == 1 && b.jobs == 2)
                out += fmt::format("  --jobs 1 -> 2 at {}x{}: wall speedup x{:.2f}\n", a.width,
                                   a.height, b.wall > 0 ? a.wall / b.wall : 0);
    if (!s.subsets.empty()) {
        out += fmt::format("cases (interleaved subsets, --jobs {}, {}x{}):", s.subsets[0].jobs,
                           s.subsets[0].width, s.subsets[0].height);
        for (const ScalingPoint& p : s.subsets)
            out += fmt::format(" {} in {:.2f} s;", p.cases, p.wall);
        out += fmt::format(
            "\n  fit: wall = {:.2f} s + {:.1f} ms x cases; largest deviation from the line "
            "{:.1f}%\n",
            s.cases_fit.intercept, 1e3 * s.cases_fit.slope, 100 * s.cases_fit.max_residual);
    }
    return out;
}

}  // namespace glassay::cli
