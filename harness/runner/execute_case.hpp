#pragma once
// Runs one case in the current process: fresh context, the harness FBO, the body, teardown.
#include <filesystem>
#include <string>

#include "harness/backend/backend.hpp"
#include "harness/case.hpp"
#include "reports/results.hpp"

namespace glassay::runner {

struct CaseSettings {
    std::filesystem::path outDir;  // the report directory; artifacts go to outDir/cases/<id>/
    int width = 256, height = 256;
    ImagePolicy images = ImagePolicy::All;
};

// The harness's own work around a case body, which no phase of the case covers (except the
// framebuffer, which is also inside the case's setup phase).
struct HarnessTiming {
    double clean_s = 0;     // removing artifacts of an earlier run
    double context_s = 0;   // a fresh context: create, make current, load entry points, query
    double fbo_s = 0;       // the harness framebuffer: create, check, bind, clear
    double body_s = 0;      // the case body as a whole, its phases included
    double teardown_s = 0;  // framebuffer and context destroyed
    // Reference results the case took from the worker's memo, and those it computed.
    int memo_hits = 0, memo_misses = 0;
};

// `attempt` 1 is the case's own run; a retry (2, 3, ...) keeps its artifacts apart, in
// cases/<id>/attempt-<n>/, so that the first attempt's images survive it.
// `timing`, when given, receives the harness's split of the time.
// `memo`, when given, keeps reference results for the next cases of this process.
reports::CaseResult executeCase(const Case& c, backend::Backend& backend, const CaseSettings& s,
                                int attempt = 1, HarnessTiming* timing = nullptr,
                                ReferenceMemo* memo = nullptr);

// Why the context cannot run the case ("needs GL 1.3 or GL_ARB_texture_cube_map; ..."), or
// empty when one of its requirements holds.
std::string unmetRequirement(const CaseInfo& info, const gl::Info& gl);

// A fresh context's description: what `glassay info` prints and results.json's environment.
// Throws backend::ApiUnavailable, backend::ContextError.
nlohmann::json describeContext(backend::Backend& backend, ClientApi api = ClientApi::Gl);

}  // namespace glassay::runner
