// Writes a small report directory for the browser test: markup as GL_RENDERER, in messages and in
// what the gate says, in plots, tables and choices; cases with PNG (embedded) and EXR (linked)
// artifacts; every status the gate gives, retries, and the environments of two shards. Also
// REPORT_DIR/compare/index.html, the compare page against an older run in REPORT_DIR/old, and
// REPORT_DIR/matrix/index.html, the matrix of both, with markup in a column's name too.
//   make_sample_report REPORT_DIR
#include <cstdio>
#include <exception>
#include <filesystem>

#include "reports/compare.hpp"
#include "reports/matrix_model.hpp"
#include "reports/writers.hpp"

namespace {

using namespace glassay::reports;
using glassay::core::Image8;
using glassay::core::ImageF;

constexpr const char* kMarkup =
    "<script>document.body.dataset.pwned=1</script>"
    "<img src=x onerror=\"document.body.dataset.pwned=1\">";

Image8 checkerboard(int size, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    Image8 img(size, size, 4);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const bool on = ((x / 4) + (y / 4)) % 2 == 0;
            img.at(x, y, 0) = on ? r : 255 - r;
            img.at(x, y, 1) = on ? g : 255 - g;
            img.at(x, y, 2) = on ? b : 255 - b;
            img.at(x, y, 3) = y < size / 2 ? 255 : 128;  // half translucent
        }
    return img;
}

// Writes `images` as PNGs under cases/<id>/ and records them as artifacts.
void addImages(const std::filesystem::path& dir, CaseResult& c,
               std::initializer_list<std::pair<const char*, Image8>> images) {
    const std::filesystem::path caseDir = std::filesystem::path("cases") / c.id;
    std::filesystem::create_directories(dir / caseDir);
    for (const auto& [name, img] : images) {
        const auto relative = caseDir / (std::string(name) + ".png");
        writePng(dir / relative, img);
        c.artifacts[name] = relative.generic_string();
    }
}

// A case of the feature its id names, with no description, duration or figures.
CaseResult makeCase(const std::string& id, Status status, std::string message = "") {
    CaseResult c;
    c.id = id;
    c.feature = id.substr(0, id.find('.'));
    c.status = status;
    c.message = std::move(message);
    return c;
}

// What the gate says about a case: the baseline line it matched and its sentence.
CaseResult gated(CaseResult c, std::string baseline, std::string gate) {
    c.baseline = std::move(baseline);
    c.gate = std::move(gate);
    return c;
}

// One case per status the gate gives, with baseline entries, retries and markup in what the
// gate says, so that the gate's section and the attempts tables are rendered and checked too.
void addGateCases(const std::filesystem::path& dir, RunResults& r) {
    CaseResult expected =
        gated(makeCase("dot3.combine", Status::ExpectedFail, "combiner output off by 3/255"),
              std::string("Fail (ci/fails.txt:3 ") + kMarkup + ")",
              "expected: ci/fails.txt:3 lists it as Fail and it ended fail");
    addImages(dir, expected, {{"actual", checkerboard(8, 120, 120, 120)}});
    r.cases.push_back(expected);

    r.cases.push_back(gated(makeCase("stencil.wrap", Status::UnexpectedPass),
                            "Crash (ci/fails.txt:7)",
                            "fails the gate: ci/fails.txt:7 lists it as Crash but it ended pass"));

    CaseResult flake =
        gated(makeCase("cubemap.lod", Status::Flake, std::string("lod 3 != 2\n") + kMarkup), "",
              "flaky: ended fail, then pass on attempt 2 of 2 in a fresh process");
    flake.attempts = {{Status::Fail, flake.message, 0.5}, {Status::Pass, "", 0.4}};
    addImages(dir, flake, {{"actual", checkerboard(8, 250, 180, 0)}});
    r.cases.push_back(flake);

    r.cases.push_back(
        gated(makeCase("aniso.ratio", Status::KnownFlake, "timeout after 60 s"), "",
              std::string("ended timeout, but ci/flakes.txt:1 lists /") + kMarkup + "/"));
}

// A case with rules, one of them failing with markup in its message and the gate's sentence, and
// a quality regression against the old run (which sampleOldRun gives it), so that the rules
// table, the regressions on top of the case and the compare page's quality section are checked.
void addRuleCase(RunResults& r) {
    CaseResult c = gated(
        makeCase("aniso.quality.sharpness_vs_ideal", Status::Fail, "sharper than the ideal allows"),
        "Warn (ci/fails.txt:2)", std::string("fails the gate: a quality regression ") + kMarkup);
    c.rules = {{"level_16", Status::Fail, std::string("rms 8.4\n") + kMarkup, "",
                std::string("fails the gate: ") + kMarkup},
               {"level_8", Status::ExpectedFail, "rms 0.5", "Warn (ci/fails.txt:2)", "expected"}};
    c.metrics = {{"rms_error_k16", 8.4}};
    c.quality = {{"rms_error_k16", {"level_16", Better::Lower, 1}}};
    c.regressions = {{"rms_error_k16", "level_16", Better::Lower, 1, 0.47, 8.4}};
    r.cases.push_back(c);
}

RunResults sampleRun(const std::filesystem::path& dir) {
    RunResults r;
    Environment& e = r.environment;
    e.backend = "osmesa";
    e.gl_vendor = "Sample vendor & <b>co</b>";
    e.gl_renderer = kMarkup;
    e.gl_version = "2.1 sample";
    e.glsl_version = "1.20";
    e.extensions = {"GL_ARB_texture_cube_map", "GL_EXT_texture_filter_anisotropic", kMarkup};
    e.limits = {{"GL_MAX_TEXTURE_SIZE", 4096}, {"GL_MAX_VIEWPORT_DIMS", {4096, 4096}}};
    e.host = "sample-host";
    e.glassay_version = "0.0.0-sample";
    e.started = "2024-01-01T00:00:00Z";
    e.duration_s = 1.25;

    CaseResult fail = makeCase("cubemap.seams", Status::Fail,
                               std::string("max error 0.5 > 0.1 at (3, 4)\n") + kMarkup);
    fail.description = "Cube map seams are filtered across faces";
    fail.duration_s = 0.4;
    fail.metrics = {{"max_error", 0.5}, {"mean_error", 0.02}};
    fail.info = {{"note", kMarkup}, {std::string("choice.") + kMarkup, kMarkup}};
    fail.plots.push_back({kMarkup,
                          "tilt (degrees)",
                          kMarkup,
                          {{"trilinear", {{0, 0.01}, {45, 0.03}, {80, 0.08}}},
                           {kMarkup, {{0, 0.01}, {45, 0.02}, {80, 0.04}}}}});
    fail.tables.push_back({kMarkup, {"filter", kMarkup}, {{"bilinear", kMarkup}}});
    addImages(dir, fail,
              {{"actual", checkerboard(16, 200, 40, 40)},
               {"expected", checkerboard(16, 40, 200, 40)},
               {"error", checkerboard(16, 255, 255, 0)}});
    fail.captions = {
        {"expected", std::string("expected: middle of the allowed interval ") + kMarkup}};
    // Retries that ended alike: one line, not the message again per attempt.
    fail.attempts = {{Status::Fail, fail.message, 0.4}, {Status::Fail, fail.message, 0.5}};
    writeExr(dir / "cases" / fail.id / "actual.exr", ImageF(16, 16, 4, 0.5f));
    fail.artifacts["actual_float"] = "cases/" + fail.id + "/actual.exr";
    r.cases.push_back(fail);

    CaseResult pass = makeCase("stencil.ops", Status::Pass);
    pass.description = "Stencil operations";
    pass.duration_s = 0.1;
    addImages(dir, pass, {{"actual", checkerboard(8, 30, 30, 220)}});
    r.cases.push_back(pass);

    CaseResult crash =
        gated(makeCase("aniso.max", Status::Crash, "SIGSEGV \x01\x1b[0m in glTexParameterf"), "",
              std::string("fails the gate: unexpected crash on all 2 attempts ") + kMarkup);
    crash.attempts = {{Status::Crash, crash.message, 0.2}, {Status::Crash, kMarkup, 0.3}};
    r.cases.push_back(crash);

    addGateCases(dir, r);
    addRuleCase(r);
    // A merged report: the shards' environments, one with markup from its driver.
    for (const char* shard : {"1/2", "2/2"}) {
        nlohmann::json s = toJson(e);
        s.erase("extensions");
        s["shard"] = shard;
        r.environment.shards.push_back(s);
    }
    r.environment.shards[1]["gl_renderer"] = kMarkup;
    r.gate = {{"baseline", "ci/fails.txt"},
              {"flakes", "ci/flakes.txt"},
              {"retries", 2},
              {"stale", {std::string("ci/fails.txt:9 ") + kMarkup}}};
    return r;
}

// The run before: some cases better, some worse, one gone, other images, another driver; so
// that the compare page has every kind of section, with before/after images.
RunResults sampleOldRun(const std::filesystem::path& oldDir) {
    RunResults old = sampleRun(oldDir);
    old.environment.gl_renderer = std::string("older ") + kMarkup;
    old.environment.extensions.push_back("GL_ARB_dropped");
    old.environment.limits["GL_MAX_TEXTURE_SIZE"] = 2048;
    old.environment.shards = nlohmann::json::array();
    for (CaseResult& c : old.cases) {
        if (c.id == "cubemap.seams") {
            c.status = Status::Pass;
            c.message.clear();
            c.metrics["max_error"] = 0.05;
            addImages(oldDir, c, {{"actual", checkerboard(16, 40, 200, 40)}});
        } else if (c.id == "stencil.ops") {
            c.status = Status::Fail;
            c.message = std::string("stencil value 3 != 2 ") + kMarkup;
        } else if (c.id == "aniso.max") {
            c.status = Status::Skip;
            c.message = "needs GL_EXT_texture_filter_anisotropic";
        } else if (c.id == "aniso.quality.sharpness_vs_ideal") {
            c.status = Status::Warn;
            c.rules[0].status = Status::Warn;
            c.metrics["rms_error_k16"] = 0.47;
            c.regressions.clear();
        } else if (c.id == "dot3.combine") {
            c.id = std::string("dot3.removed") + kMarkup;
        }
    }
    return old;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s REPORT_DIR\n", argv[0]);
        return 2;
    }
    try {
        const std::filesystem::path dir = argv[1];
        std::filesystem::create_directories(dir);
        const RunResults r = sampleRun(dir);
        writeResultsJson(dir, r);
        writeJunit(dir, r);
        writeHtml(dir, r);

        // DIR/compare/index.html: the compare page between DIR/old and DIR.
        const std::filesystem::path oldDir = dir / "old";
        std::filesystem::create_directories(oldDir);
        const RunResults old = sampleOldRun(oldDir);
        writeResultsJson(oldDir, old);
        std::filesystem::create_directories(dir / "compare");
        writeCompareHtml(dir / "compare", compareRuns(old, r, 0.05), oldDir, dir);

        // DIR/matrix/: the matrix page of DIR/old and DIR.
        std::vector<MatrixRun> runs = {loadMatrixRun(oldDir), loadMatrixRun(dir)};
        // An older glassay with another schema: its column says so, the page still renders.
        runs[0].glassayVersion = std::string("0.0.1 ") + kMarkup;
        runs[0].schema = std::string("glassay.results.v0 ") + kMarkup;
        nameColumns(runs, {std::string("old ") + kMarkup, ""});
        std::filesystem::create_directories(dir / "matrix");
        writeMatrix(dir / "matrix", buildMatrix(std::move(runs)), kMarkup);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "make_sample_report: %s\n", e.what());
        return 1;
    }
    return 0;
}
