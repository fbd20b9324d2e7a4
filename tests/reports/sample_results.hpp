#pragma once
// A small run with one case per interesting status, shared by the tests.
#include <string>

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
    c.timing = {0.01, 0.02, 0.03, 0.04, 0.05};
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

}  // namespace glassay::reports::testing
