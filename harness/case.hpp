#pragma once
// What a case is: an id, what it needs from the GL, and a body that returns a verdict.
// Cases see the GL only through CaseContext; they never touch a platform API.
#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/image.hpp"
#include "harness/gl/api.hpp"
#include "harness/gl/info.hpp"
#include "harness/reference_memo.hpp"
#include "harness/requirements.hpp"
#include "reports/results.hpp"

namespace glassay {

using reports::Status;

struct CaseInfo {
    // [api.]feature.group.variant: "cubemap.limits.max_size" on desktop GL,
    // "gles1.cubemap.limits.max_size" on OpenGL ES 1.1 (harness/gl/client_api.hpp).
    std::string id;
    std::string description;
    // Satisfied when any alternative holds; empty means GL 1.0 (harness/requirements.hpp).
    Requirements requiresAnyOf;
    ClientApi api = ClientApi::Gl;  // the context it runs in
};

struct Verdict {
    Status status = Status::Pass;
    std::string message;
    std::map<std::string, double> metrics;
    // Choices the spec leaves to the implementation. Keys starting "choice." are also gathered
    // into the report's table of implementation choices (e.g. "choice.cube_tie_rule").
    std::map<std::string, std::string> info;
    std::vector<reports::Plot> plots;
    std::vector<reports::Table> tables;
    // The independent rules a case checks, when it checks several: each is a row
    // "<id>@<rule>" that a baseline can list, so that a rule newly broken in a case that already
    // fails is not hidden by the case's line. The runner makes the case's status no better than
    // its worst rule's. Names are [a-z0-9_]+ and public like ids: never rename one.
    std::vector<reports::RuleResult> rules;
    // Metrics that measure quality: which way is better and the band of noise, so that a run
    // against an earlier one (`run --against`, `compare`) reports a worsening as a regression.
    std::map<std::string, reports::QualityMetric> quality;

    void addRule(std::string name, Status s, std::string msg) {
        rules.push_back({std::move(name), s, std::move(msg), {}, {}});
    }
    // metrics[name] = value, declared a quality metric of `rule`.
    void addQuality(const std::string& name, double value, reports::Better better, double band,
                    std::string rule = {}) {
        metrics[name] = value;
        quality[name] = {std::move(rule), better, band};
    }

    static Verdict pass(std::string msg = {}) { return make(Status::Pass, std::move(msg)); }
    static Verdict fail(std::string msg) { return make(Status::Fail, std::move(msg)); }
    static Verdict warn(std::string msg) { return make(Status::Warn, std::move(msg)); }
    static Verdict skip(std::string msg) { return make(Status::Skip, std::move(msg)); }

  private:
    static Verdict make(Status s, std::string msg) {
        Verdict v;
        v.status = s;
        v.message = std::move(msg);
        return v;
    }
};

// Artifacts: encoding and writing images (savePng, saveExr), which open this phase themselves.
enum class Phase { Setup, Render, Readback, Reference, Analysis, Artifacts };

// Which cases keep their images. Failing holds a case's images in memory until its verdict and
// writes them only when it does not pass: a CI gate that looks only at failures skips the
// encoding, which costs more than drawing them (docs/benchmark.md).
enum class ImagePolicy { All, Failing, None };
std::string_view toString(ImagePolicy p);
std::optional<ImagePolicy> imagePolicyFromString(std::string_view s);

class CaseContext;

// Adds the time until it is destroyed to one phase of the case's timing. Leaving the Render phase
// calls glFinish, so that queued GL work is charged to rendering and not to whatever comes next.
// Scopes nest: time goes to the innermost open phase only (a readback inside a render scope is
// readback, not both), so the phases add up to at most the case's duration.
class PhaseScope {
  public:
    PhaseScope(CaseContext& ctx, Phase phase);
    ~PhaseScope();
    PhaseScope(const PhaseScope&) = delete;
    PhaseScope& operator=(const PhaseScope&) = delete;

  private:
    using Clock = std::chrono::steady_clock;
    void charge(Clock::time_point now);  // the time since start_ to this phase; restarts

    CaseContext& ctx_;
    Phase phase_;
    Clock::time_point start_;
};

// What the harness hands a case body: the GL of a fresh context, with the harness's FBO
// (RGBA8 + DEPTH24_STENCIL8, width() x height()) bound for drawing and reading.
class CaseContext {
  public:
    CaseContext(const gl::Api& api, const gl::Info& info, int width, int height,
                std::string artifactDir, std::string artifactPrefix,
                ImagePolicy images = ImagePolicy::All, ReferenceMemo* memo = nullptr);

    const gl::Api& gl;
    const gl::Info& glInfo;
    ClientApi api() const { return gl.client; }
    bool es() const { return gl.es(); }
    int width() const { return width_; }
    int height() const { return height_; }

    PhaseScope phase(Phase p) { return PhaseScope(*this, p); }

    // Reference results shared with the other cases this worker runs (see reference_memo.hpp).
    ReferenceMemo& memo() { return memo_ ? *memo_ : ownMemo_; }

    // Read the bound framebuffer: RGBA8 color, or the stencil index as one 8-bit channel.
    // OpenGL ES cannot read stencil (es_full_spec_1.1 section 4.3.1 and es_spec_3.2 16.1.2 allow
    // colour formats only) unless NV_read_stencil adds it: without, readStencil is
    // readStencilThroughColor.
    core::Image8 readColor();
    core::Image8 readStencil();
    // Whether ReadPixels(STENCIL_INDEX) exists here (desktop, or ES 3 with NV_read_stencil), and
    // that read itself.
    bool readsStencilPixels() const;
    core::Image8 readStencilPixels();
    // The stencil index rebuilt from eight colour passes, one per bit: a quad where
    // StencilFunc(EQUAL, bit, bit) passes writes one channel. It draws over the colour buffer
    // (read colour first) and leaves stencil, depth, matrices and the state it changes as they
    // were. Every API has it, so desktop cases can prove it against ReadPixels(STENCIL_INDEX); on
    // ES 3 and the core profile the quads are drawn by a GLSL program (the current program and
    // vertex array are put back too).
    core::Image8 readStencilThroughColor();

    // Artifacts land in the report as cases/<id>/<name>.png or .exr, now or (ImagePolicy::Failing)
    // when keepHeldImages is called.
    // `caption` says what the image shows where its name does not (CaseResult::captions); it is
    // recorded only if the image is written.
    void savePng(const std::string& name, const core::Image8& img, std::string caption = {});
    void saveExr(const std::string& name, const core::ImageF& img);
    // Writes the images held back by ImagePolicy::Failing when `verdict` is not a pass.
    void keepHeldImages(Status verdict);

    const reports::Timing& timing() const { return timing_; }
    const std::map<std::string, std::string>& artifacts() const { return artifacts_; }
    // The captions of the written images only.
    std::map<std::string, std::string> captions() const;

  private:
    friend class PhaseScope;
    void addTime(Phase p, double seconds);

    core::Image8 readStencilThroughColorGlsl();
    // The eight passes and two reads both readbacks share; drawQuad covers the framebuffer.
    core::Image8 stencilFromBitPasses(const std::function<void()>& drawQuad);
    void writePng(const std::string& name, const core::Image8& img);
    void writeExr(const std::string& name, const core::ImageF& img);

    std::vector<PhaseScope*> openPhases_;  // innermost last
    int width_, height_;
    ImagePolicy images_;
    ReferenceMemo* memo_;
    ReferenceMemo ownMemo_{false};  // without a worker's memo: nothing outlives the case
    std::vector<std::pair<std::string, core::Image8>> heldPng_;
    std::vector<std::pair<std::string, core::ImageF>> heldExr_;
    std::string artifactDir_;     // absolute directory for this case's files
    std::string artifactPrefix_;  // the same directory relative to the report root
    reports::Timing timing_;
    std::map<std::string, std::string> artifacts_;
    std::map<std::string, std::string> captions_;  // of every image saved, written or not
};

using CaseBody = std::function<Verdict(CaseContext&)>;

struct Case {
    CaseInfo info;
    CaseBody body;
    std::string feature() const {
        const std::string_view id = idWithoutApi(info.id);
        return std::string(id.substr(0, id.find('.')));
    }
};

}  // namespace glassay
