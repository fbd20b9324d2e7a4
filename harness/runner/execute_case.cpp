#include "harness/runner/execute_case.hpp"

#include <chrono>
#include <exception>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "harness/gl/objects.hpp"
#include "harness/gl/program.hpp"

namespace glassay::runner {

namespace {

// A case is no better than its worst rule: a failed rule fails it, a warned one makes a pass a
// warning. A rule name that cannot be a row "<id>@<rule>", or one given twice, is glassay's bug.
Status noBetterThanItsRules(Status own, const std::vector<reports::RuleResult>& rules) {
    Status worst = own;
    for (std::size_t i = 0; i < rules.size(); ++i) {
        const reports::RuleResult& rule = rules[i];
        if (!reports::validRuleName(rule.name))
            throw std::logic_error(fmt::format("rule name '{}' is not [a-z0-9_]+", rule.name));
        for (std::size_t k = 0; k < i; ++k)
            if (rules[k].name == rule.name)
                throw std::logic_error(fmt::format("rule '{}' given twice", rule.name));
        if (rule.status == Status::Fail && worst != Status::Crash) worst = Status::Fail;
        if (rule.status == Status::Warn && worst == Status::Pass) worst = Status::Warn;
    }
    return worst;
}

// "GL 1.3 with GL_ARB_texture_env_combine"; on ES, where the cases ask for extensions of ES 1.1
// only, just "GL_OES_texture_cube_map".
std::string describe(const Requirement& r, ClientApi api) {
    std::string s;
    if (!isEs(api) || r.version > gl::Version{1, 1})
        s = fmt::format("{} {}.{}", isEs(api) ? specName(api) : "GL", r.version.major,
                        r.version.minor);
    for (const std::string& e : r.extensions) s += (s.empty() ? "" : " with ") + e;
    return s;
}

// Where the spec makes the harness framebuffer's formats renderable, for the message when not.
const char* frameBufferRule(ClientApi api) {
    switch (api) {
        case ClientApi::Gles1:
            return "OES_framebuffer_object with OES_rgb8_rgba8, OES_depth24 and "
                   "OES_packed_depth_stencil (or OES_stencil8) makes them renderable";
        case ClientApi::Gles3:
            return "es_spec_3.2 section 9.4 and table 8.13 require these formats to be "
                   "renderable";
        default:
            return "GL 3.0 section 4.4.4 requires these formats to be renderable";
    }
}

// Successive intervals: each lap() is the time since the previous one.
class Stopwatch {
  public:
    double lap() {
        const auto now = std::chrono::steady_clock::now();
        const double s = std::chrono::duration<double>(now - last_).count();
        last_ = now;
        return s;
    }

  private:
    std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

struct LoadedContext {
    std::unique_ptr<backend::Context> context;
    gl::Api api;
    gl::Info info;
};

LoadedContext load(backend::Backend& backend, ClientApi api) {
    LoadedContext l;
    l.context = backend.createContext(api);
    l.api.load(l.context->loader(), l.context->loaderData(), api);
    l.info = gl::queryInfo(l.api);
    return l;
}

}  // namespace

std::string unmetRequirement(const CaseInfo& info, const gl::Info& gl) {
    if (info.requiresAnyOf.empty()) return {};
    std::string wanted;
    for (const Requirement& r : info.requiresAnyOf) {
        bool ok = gl.version >= r.version;
        for (const std::string& e : r.extensions) ok = ok && gl.has(e);
        if (ok) return {};
        wanted += (wanted.empty() ? "" : " or ") + describe(r, gl.api);
    }
    return fmt::format("needs {}; the context is {} without it", wanted, gl.versionText());
}

reports::CaseResult executeCase(const Case& c, backend::Backend& backend, const CaseSettings& s,
                                int attempt, HarnessTiming* timing, ReferenceMemo* memo) {
    const auto start = std::chrono::steady_clock::now();
    HarnessTiming unused;
    HarnessTiming& t = timing ? *timing : unused;
    t = {};
    Stopwatch watch;
    reports::CaseResult r;
    r.id = c.info.id;
    r.api = std::string(toString(c.info.api));
    r.feature = c.feature();
    r.description = c.info.description;
    auto finish = [&] {
        r.duration_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return r;
    };

    const std::string prefix =
        "cases/" + c.info.id + (attempt > 1 ? "/attempt-" + std::to_string(attempt) : "");
    // Artifacts of an earlier run into the same directory must not pass for this run's.
    std::error_code ec;
    std::filesystem::remove_all(s.outDir / prefix, ec);
    t.clean_s = watch.lap();

    LoadedContext l;
    try {
        l = load(backend, c.info.api);
        t.context_s = watch.lap();
    } catch (const backend::ContextError& e) {
        r.status = Status::Crash;
        r.message = std::string("no GL context for this case: ") + e.what();
        return finish();
    }
    if (std::string why = unmetRequirement(c.info, l.info); !why.empty()) {
        r.status = Status::Skip;
        r.message = why;
        return finish();
    }

    CaseContext ctx(l.api, l.info, s.width, s.height, (s.outDir / prefix).string(), prefix,
                    s.images, memo);
    const int memoHitsBefore = memo ? memo->hits() : 0;
    const int memoMissesBefore = memo ? memo->misses() : 0;
    std::optional<gl::CaseFramebuffer> fbo;
    {
        auto setup = ctx.phase(Phase::Setup);
        const bool separate =
            l.api.client == ClientApi::Gles1 && !l.info.has("GL_OES_packed_depth_stencil");
        fbo.emplace(l.api, s.width, s.height,
                    separate ? gl::CaseFramebuffer::DepthStencil::Separate
                             : gl::CaseFramebuffer::DepthStencil::Packed);
        if (fbo->status() != GL_FRAMEBUFFER_COMPLETE) {
            r.status = Status::Fail;
            r.message = fmt::format(
                "the harness framebuffer (RGBA8 color, {}, {}x{}) is incomplete: status 0x{:04X}; "
                "{}",
                separate ? "DEPTH_COMPONENT24 and STENCIL_INDEX8" : "DEPTH24_STENCIL8", s.width,
                s.height, fbo->status(), frameBufferRule(l.api.client));
            return finish();
        }
        fbo->bind();
        l.api.Viewport(0, 0, s.width, s.height);
        l.api.ClearColor(0, 0, 0, 0);
        if (l.api.es())
            l.api.ClearDepthf(1.0f);
        else
            l.api.ClearDepth(1.0);
        l.api.ClearStencil(0);
        l.api.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    }
    t.fbo_s = watch.lap();
    auto internalError = [&](const std::exception& e) {
        r.status = Status::Fail;
        r.message = std::string("internal error in glassay (not a driver verdict): ") + e.what();
    };
    try {
        Verdict v = c.body(ctx);
        r.status = v.status;
        r.message = std::move(v.message);
        r.metrics = std::move(v.metrics);
        r.info = std::move(v.info);
        r.plots = std::move(v.plots);
        r.tables = std::move(v.tables);
        r.rules = std::move(v.rules);
        r.quality = std::move(v.quality);
        r.status = noBetterThanItsRules(r.status, r.rules);
    } catch (const gl::ProgramBuildError& e) {
        r.status = Status::Fail;
        r.message = e.what();
    } catch (const std::exception& e) {
        internalError(e);
    }
    // Apart from the body: a case that threw still keeps the images it saved before.
    try {
        ctx.keepHeldImages(r.status);
    } catch (const std::exception& e) {
        internalError(e);
    }
    t.body_s = watch.lap();
    if (memo) {
        t.memo_hits = memo->hits() - memoHitsBefore;
        t.memo_misses = memo->misses() - memoMissesBefore;
    }
    fbo.reset();
    r.timing = ctx.timing();
    r.artifacts = ctx.artifacts();
    r.captions = ctx.captions();
    l = {};
    t.teardown_s = watch.lap();
    return finish();
}

nlohmann::json describeContext(backend::Backend& backend, ClientApi api) {
    LoadedContext l = load(backend, api);
    return {{"api", toString(api)},
            {"backend", backend.name()},
            {"backend_detail", backend.detail()},
            {"gl_vendor", l.info.vendor},
            {"gl_renderer", l.info.renderer},
            {"gl_version", l.info.versionString},
            {"glsl_version", l.info.glslVersion},
            {"compatibility_profile", l.info.compatibilityProfile},
            {"extensions", l.info.extensions},
            {"limits", l.info.limits}};
}

}  // namespace glassay::runner
