#pragma once
// A small run with one case per interesting status, shared by the tests.
#include <string>
#include <vector>

#include "reports/results.hpp"

namespace glassay::reports::testing {

// The markup the integration tests inject as GL_RENDERER: it must always appear as text.
inline constexpr const char* kMarkupRenderer =
    "<script>document.body.dataset.pwned=1</script>"
    "<img src=x onerror=\"document.body.dataset.pwned=1\">";

inline CaseResult makeCase(std::string id, std::string feature, Status status,
                           std::string message = "") {
    CaseResult c;
    c.id = std::move(id);
    c.feature = std::move(feature);
    c.description = "description of " + c.id;
    c.status = status;
    c.message = std::move(message);
    c.duration_s = 0.25;
    c.timing = {0.01, 0.02, 0.03, 0.04, 0.05, 0.06};
    return c;
}

inline RunResults makeSampleResults() {
    RunResults r;
    Environment& e = r.environment;
    e.backend = "osmesa";
    e.gl_vendor = "Mesa";
    e.gl_renderer = "llvmpipe (LLVM 15.0.6, 256 bits)";
    e.gl_version = "2.1 Mesa 22.3.6";
    e.glsl_version = "1.20";
    e.extensions = {"GL_ARB_texture_cube_map", "GL_EXT_texture_filter_anisotropic"};
    e.limits = {{"GL_MAX_TEXTURE_SIZE", 8192}, {"GL_MAX_VIEWPORT_DIMS", {16384, 16384}}};
    e.host = "ci-runner";
    e.glassay_version = "0.1.0";
    e.started = "2024-05-01T12:00:00Z";
    e.duration_s = 3.5;

    CaseResult pass = makeCase("cubemap.faces", "cubemap", Status::Pass);
    pass.metrics = {{"max_error", 0.5}, {"psnr_db", 48.25}};
    pass.info = {{"seam_filtering", "per-face"}};
    pass.artifacts = {{"actual", "cases/cubemap.faces/actual.png"}};
    r.cases.push_back(pass);
    r.cases.push_back(makeCase("aniso.ratio", "aniso", Status::Fail, "ratio 2 != 16"));
    r.cases.push_back(makeCase("dot3.basic", "dot3", Status::Warn, "slightly off"));
    r.cases.push_back(makeCase("stencil.ops", "stencil", Status::Skip, "no stencil bits"));
    r.cases.push_back(makeCase("stencil.wrap", "stencil", Status::Crash, "SIGSEGV in glDraw"));
    r.cases.push_back(makeCase("cubemap.lod", "cubemap", Status::Timeout, "over 10 s"));
    return r;
}

// The sample run's environment with `cases` instead of its cases.
inline RunResults runOf(std::vector<CaseResult> cases) {
    RunResults r = makeSampleResults();
    r.cases = std::move(cases);
    return r;
}

// A gated run: one case per gate status beside an unexpected failure and a pass, with baseline
// entries, retries and the environments of two shards.
inline RunResults makeGateResults() {
    RunResults r = makeSampleResults();
    r.cases.clear();
    r.cases.push_back(makeCase("cubemap.faces", "cubemap", Status::Pass));
    CaseResult expected = makeCase("aniso.ratio", "aniso", Status::ExpectedFail, "ratio 2 != 16");
    expected.baseline = "Fail (ci/fails.txt:3)";
    expected.gate = "expected: ci/fails.txt:3 lists it as Fail and it ended fail";
    r.cases.push_back(expected);
    CaseResult flake = makeCase("dot3.basic", "dot3", Status::Flake, "first try: off by 3");
    flake.attempts = {{Status::Fail, "first try: off by 3\nsecond line", 0.5},
                      {Status::Pass, "", 0.25}};
    flake.gate = "flaky: ended fail, then pass on attempt 2 of 2 in a fresh process";
    r.cases.push_back(flake);
    CaseResult known = makeCase("stencil.ops", "stencil", Status::KnownFlake, "SIGSEGV");
    known.gate = "ended crash, but ci/flakes.txt:1 lists /stencil\\.ops/ as flaky";
    r.cases.push_back(known);
    CaseResult unexpectedPass = makeCase("stencil.wrap", "stencil", Status::UnexpectedPass);
    unexpectedPass.baseline = "Crash (ci/fails.txt:7)";
    unexpectedPass.gate = "fails the gate: ci/fails.txt:7 lists it as Crash but it ended pass";
    r.cases.push_back(unexpectedPass);
    CaseResult fail = makeCase("cubemap.lod", "cubemap", Status::Fail, "lod off\nmore detail");
    fail.attempts = {{Status::Fail, "lod off", 1.5},
                     {Status::Fail, "lod off", 1.25},
                     {Status::Fail, "lod off", 1.0}};
    fail.gate = "fails the gate: unexpected fail on all 3 attempts";
    r.cases.push_back(fail);
    for (const char* shard : {"1/2", "2/2"}) {
        nlohmann::json e = toJson(r.environment);
        e.erase("extensions");
        e["shard"] = shard;
        e["host"] = std::string("runner-") + shard[0];
        r.environment.shards.push_back(e);
    }
    r.gate = {
        {"baseline", "ci/fails.txt"}, {"retries", 2}, {"stale", {"ci/fails.txt:9 gone.case"}}};
    return r;
}

}  // namespace glassay::reports::testing
