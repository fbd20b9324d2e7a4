#include "harness/cli/bench_summary.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace glassay::cli {

namespace {

using runner::CaseCost;

// The worker's split of one case's time; the phases come from the case's own timing.
Costs costsOf(const reports::CaseResult& r, const CaseCost* cost) {
    Costs c;
    c.cases = 1;
    c.files = static_cast<int>(r.artifacts.size());
    c.duration = r.duration_s;
    const reports::Timing& t = r.timing;
    c.render = t.render_s;
    c.readback = t.readback_s;
    c.reference = t.reference_s;
    c.analysis = t.analysis_s;
    c.artifacts = t.artifacts_s;
    c.setup = t.setup_s;
    if (!cost) {
        c.other =
            std::max(0.0, r.duration_s - c.setup - c.gl() - c.reference - c.analysis - c.artifacts);
        return c;
    }
    const runner::HarnessTiming& h = cost->harness;
    // The harness's framebuffer is timed inside the setup phase too: charge it once, to fbo.
    c.fbo = h.fbo_s;
    c.setup = std::max(0.0, t.setup_s - h.fbo_s);
    const double phasesInBody = c.setup + c.gl() + c.reference + c.analysis + c.artifacts;
    c.unphased = std::max(0.0, h.body_s - phasesInBody);
    c.context = h.context_s;
    c.teardown = h.teardown_s;
    c.clean = h.clean_s;
    c.memo_hits = h.memo_hits;
    c.memo_misses = h.memo_misses;
    c.other =
        std::max(0.0, r.duration_s - h.clean_s - h.context_s - h.fbo_s - h.body_s - h.teardown_s);
    return c;
}

void add(Costs& a, const Costs& b) {
    a.cases += b.cases;
    a.files += b.files;
    a.duration += b.duration;
    a.setup += b.setup;
    a.render += b.render;
    a.readback += b.readback;
    a.reference += b.reference;
    a.analysis += b.analysis;
    a.artifacts += b.artifacts;
    a.unphased += b.unphased;
    a.context += b.context;
    a.fbo += b.fbo;
    a.teardown += b.teardown;
    a.clean += b.clean;
    a.other += b.other;
    a.memo_hits += b.memo_hits;
    a.memo_misses += b.memo_misses;
}

// The parts that are not GL work, by name, largest first.
std::vector<std::pair<std::string, double>> nonGlParts(const Costs& c) {
    std::vector<std::pair<std::string, double>> parts = {
        {"setup", c.setup},         {"reference", c.reference}, {"analysis", c.analysis},
        {"artifacts", c.artifacts}, {"unscoped", c.unphased},   {"context", c.context},
        {"framebuffer", c.fbo},     {"teardown", c.teardown},   {"clean", c.clean},
        {"other", c.other}};
    std::stable_sort(parts.begin(), parts.end(),
                     [](const auto& a, const auto& b) { return a.second > b.second; });
    return parts;
}

// "cubemap.explicit" for cubemap.explicit.faces_16, "gles1.cubemap.explicit" on ES 1.1.
std::string groupOf(const std::string& id) {
    const std::size_t prefix = id.size() - idWithoutApi(id).size();
    const auto dot = id.find('.', prefix);
    const auto second = dot == std::string::npos ? dot : id.find('.', dot + 1);
    return id.substr(0, second);
}

nlohmann::json toJson(const Costs& c) {
    return {{"cases", c.cases},
            {"artifact_files", c.files},
            {"duration_s", c.duration},
            {"setup_s", c.setup},
            {"render_s", c.render},
            {"readback_s", c.readback},
            {"reference_s", c.reference},
            {"analysis_s", c.analysis},
            {"artifacts_s", c.artifacts},
            {"unscoped_s", c.unphased},
            {"context_s", c.context},
            {"fbo_s", c.fbo},
            {"teardown_s", c.teardown},
            {"clean_s", c.clean},
            {"other_s", c.other},
            {"memo_hits", c.memo_hits},
            {"memo_misses", c.memo_misses},
            {"gl_share", c.duration > 0 ? c.gl() / c.duration : 0}};
}

nlohmann::json toJson(const CaseRow& r) {
    return {{"id", r.id},
            {"status", r.status},
            {"duration_s", r.duration},
            {"gl_s", r.gl},
            {"largest_non_gl", r.top_other},
            {"largest_non_gl_s", r.top_other_s}};
}

nlohmann::json toJson(const ScalingPoint& p) {
    nlohmann::json fam = nlohmann::json::object();
    for (const auto& [f, c] : p.families) fam[f] = toJson(c);
    return {{"label", p.label}, {"width", p.width}, {"height", p.height},       {"jobs", p.jobs},
            {"cases", p.cases}, {"wall_s", p.wall}, {"total", toJson(p.total)}, {"families", fam}};
}

}  // namespace

RunSummary summarize(const Measured& m) {
    RunSummary s;
    s.label = m.spec.label;
    s.width = m.spec.width;
    s.height = m.spec.height;
    s.jobs = m.spec.jobs;
    s.wall = m.stats.wall_s;
    s.spawn = m.stats.spawn == runner::WorkerSpawn::Fork ? "fork" : "exec";
    s.images = std::string(toString(m.spec.images));
    std::map<std::string, const CaseCost*> costById;
    for (const CaseCost& c : m.stats.cases) costById[c.id] = &c;  // no retries: one each

    std::vector<CaseRow> rows;
    for (const reports::CaseResult& r : m.results.cases) {
        auto it = costById.find(r.id);
        const CaseCost* cost = it == costById.end() ? nullptr : it->second;
        const Costs c = costsOf(r, cost);
        add(s.total, c);
        add(s.families[r.feature], c);
        add(s.apis[r.api], c);
        add(s.groups[groupOf(r.id)], c);
        if (cost) {
            s.runner.roundtrip += std::max(0.0, cost->roundtrip_s - r.duration_s);
            s.runner.to_worker += cost->to_worker_s;
            s.runner.to_runner += cost->to_runner_s;
        }
        CaseRow row;
        row.id = r.id;
        row.status = std::string(reports::toString(r.status));
        row.duration = r.duration_s;
        row.gl = c.gl();
        const auto parts = nonGlParts(c);
        row.top_other = parts.front().first;
        row.top_other_s = parts.front().second;
        rows.push_back(row);
    }

    for (const runner::WorkerStartup& w : m.stats.workers) {
        if (w.probe) continue;
        ++s.runner.workers;
        s.runner.worker_start += w.to_main_s + w.backend_s;
        s.runner.worker_to_main += w.to_main_s;
    }
    s.runner.probe = m.stats.probe_s;
    s.runner.results_json = m.stats.results_json_s;
    s.runner.results_json_writes = m.stats.results_json_writes;
    s.runner.final_reports = m.stats.final_reports_s;

    const double n = std::max(1, s.total.cases);
    s.fixed_per_case = (s.total.harness() + s.runner.probe + s.runner.worker_start +
                        s.runner.roundtrip + s.runner.results_json) /
                       n;
    const double phases =
        s.total.setup + s.total.gl() + s.total.reference + s.total.analysis + s.total.artifacts;
    s.overhead_per_case = (s.wall * s.jobs - phases) / n;
    s.worker_max_rss_mib = static_cast<double>(m.stats.worker_max_rss_kib) / 1024.0;
    s.runner_max_rss_mib = m.self_max_rss_mib;
    s.children_max_rss_mib = m.children_max_rss_mib;
    s.load_before = m.load_before;
    s.load_after = m.load_after;

    auto top = [&](auto key) {
        std::vector<CaseRow> sorted = rows;
        std::stable_sort(sorted.begin(), sorted.end(),
                         [&](const CaseRow& a, const CaseRow& b) { return key(a) > key(b); });
        if (sorted.size() > 10) sorted.resize(10);
        return sorted;
    };
    s.slowest = top([](const CaseRow& r) { return r.duration; });
    s.most_non_gl = top([](const CaseRow& r) { return r.duration - r.gl; });
    return s;
}

ScalingPoint scalingPoint(const Measured& m) {
    const RunSummary s = summarize(m);
    ScalingPoint p;
    p.label = s.label;
    p.width = s.width;
    p.height = s.height;
    p.jobs = s.jobs;
    p.cases = s.total.cases;
    p.wall = s.wall;
    p.total = s.total;
    p.families = s.families;
    return p;
}

LineFit fitLine(const std::vector<ScalingPoint>& points) {
    LineFit f;
    const double n = static_cast<double>(points.size());
    if (points.size() < 2) return f;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const ScalingPoint& p : points) {
        sx += p.cases;
        sy += p.wall;
        sxx += double(p.cases) * p.cases;
        sxy += p.cases * p.wall;
    }
    const double d = n * sxx - sx * sx;
    if (d == 0) return f;
    f.slope = (n * sxy - sx * sy) / d;
    f.intercept = (sy - f.slope * sx) / n;
    for (const ScalingPoint& p : points) {
        const double fitted = f.intercept + f.slope * p.cases;
        if (p.wall > 0)
            f.max_residual = std::max(f.max_residual, std::abs(p.wall - fitted) / p.wall);
    }
    return f;
}

nlohmann::json toJson(const RunSummary& s) {
    nlohmann::json fam = nlohmann::json::object(), groups = nlohmann::json::object();
    for (const auto& [f, c] : s.families) fam[f] = toJson(c);
    for (const auto& [g, c] : s.groups) groups[g] = toJson(c);
    nlohmann::json apis = nlohmann::json::object();
    for (const auto& [a, c] : s.apis) apis[a] = toJson(c);
    nlohmann::json slow = nlohmann::json::array(), nonGl = nlohmann::json::array();
    for (const CaseRow& r : s.slowest) slow.push_back(toJson(r));
    for (const CaseRow& r : s.most_non_gl) nonGl.push_back(toJson(r));
    const RunnerCosts& rc = s.runner;
    return {{"label", s.label},
            {"width", s.width},
            {"height", s.height},
            {"jobs", s.jobs},
            {"spawn", s.spawn},
            {"images", s.images},
            {"wall_s", s.wall},
            {"cases_per_s", s.wall > 0 ? s.total.cases / s.wall : 0},
            {"total", toJson(s.total)},
            {"families", fam},
            {"apis", apis},
            {"groups", groups},
            {"runner",
             {{"probe_s", rc.probe},
              {"workers", rc.workers},
              {"worker_start_s", rc.worker_start},
              {"worker_to_main_s", rc.worker_to_main},
              {"roundtrip_beyond_case_s", rc.roundtrip},
              {"request_to_worker_s", rc.to_worker},
              {"answer_to_runner_s", rc.to_runner},
              {"results_json_s", rc.results_json},
              {"results_json_writes", rc.results_json_writes},
              {"final_reports_s", rc.final_reports},
              {"png_module_load_s", rc.png_module}}},
            {"fixed_per_case_s", s.fixed_per_case},
            {"overhead_per_case_s", s.overhead_per_case},
            {"gl_share", s.total.duration > 0 ? s.total.gl() / s.total.duration : 0},
            {"memory_mib",
             {{"largest_worker", s.worker_max_rss_mib},
              {"runner", s.runner_max_rss_mib},
              {"rusage_children", s.children_max_rss_mib}}},
            {"load_average", {{"before", s.load_before}, {"after", s.load_after}}},
            {"slowest", slow},
            {"most_non_gl", nonGl}};
}

nlohmann::json toJson(const Scaling& s) {
    nlohmann::json grid = nlohmann::json::array(), subsets = nlohmann::json::array();
    for (const ScalingPoint& p : s.grid) grid.push_back(toJson(p));
    for (const ScalingPoint& p : s.subsets) subsets.push_back(toJson(p));
    return {{"grid", grid},
            {"subsets", subsets},
            {"cases_fit",
             {{"intercept_s", s.cases_fit.intercept},
              {"per_case_s", s.cases_fit.slope},
              {"max_residual", s.cases_fit.max_residual}}}};
}

}  // namespace glassay::cli
