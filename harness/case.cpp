#include "harness/case.hpp"

#include <filesystem>

#include "reports/writers.hpp"

namespace glassay {

PhaseScope::PhaseScope(CaseContext& ctx, Phase phase)
    : ctx_(ctx), phase_(phase), start_(Clock::now()) {
    if (!ctx_.openPhases_.empty()) ctx_.openPhases_.back()->charge(start_);
    ctx_.openPhases_.push_back(this);
}

PhaseScope::~PhaseScope() {
    if (phase_ == Phase::Render) ctx_.gl.Finish();
    const Clock::time_point now = Clock::now();
    charge(now);
    ctx_.openPhases_.pop_back();
    if (!ctx_.openPhases_.empty()) ctx_.openPhases_.back()->start_ = now;
}

void PhaseScope::charge(Clock::time_point now) {
    ctx_.addTime(phase_, std::chrono::duration<double>(now - start_).count());
    start_ = now;
}

std::string_view toString(ImagePolicy p) {
    switch (p) {
        case ImagePolicy::All:
            return "all";
        case ImagePolicy::Failing:
            return "failing";
        case ImagePolicy::None:
            return "none";
    }
    return "all";
}

std::optional<ImagePolicy> imagePolicyFromString(std::string_view s) {
    for (ImagePolicy p : {ImagePolicy::All, ImagePolicy::Failing, ImagePolicy::None})
        if (toString(p) == s) return p;
    return std::nullopt;
}

CaseContext::CaseContext(const gl::Api& api, const gl::Info& info, int width, int height,
                         std::string artifactDir, std::string artifactPrefix, ImagePolicy images,
                         ReferenceMemo* memo)
    : gl(api),
      glInfo(info),
      width_(width),
      height_(height),
      images_(images),
      memo_(memo),
      artifactDir_(std::move(artifactDir)),
      artifactPrefix_(std::move(artifactPrefix)) {}

void CaseContext::addTime(Phase p, double s) {
    switch (p) {
        case Phase::Setup:
            timing_.setup_s += s;
            break;
        case Phase::Render:
            timing_.render_s += s;
            break;
        case Phase::Readback:
            timing_.readback_s += s;
            break;
        case Phase::Reference:
            timing_.reference_s += s;
            break;
        case Phase::Analysis:
            timing_.analysis_s += s;
            break;
        case Phase::Artifacts:
            timing_.artifacts_s += s;
            break;
    }
}

core::Image8 CaseContext::readColor() {
    auto t = phase(Phase::Readback);
    core::Image8 img(width_, height_, 4);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, img.data.data());
    return img;
}

bool CaseContext::readsStencilPixels() const {
    if (api() == ClientApi::Gles1) return false;
    // NV_read_stencil adds STENCIL_INDEX (as STENCIL_INDEX_OES, the same value) to ES's ReadPixels.
    return api() != ClientApi::Gles3 || glInfo.has("GL_NV_read_stencil");
}

core::Image8 CaseContext::readStencil() {
    if (!readsStencilPixels()) return readStencilThroughColor();
    return readStencilPixels();
}

core::Image8 CaseContext::readStencilPixels() {
    auto t = phase(Phase::Readback);
    core::Image8 img(width_, height_, 1);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width_, height_, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, img.data.data());
    return img;
}

void CaseContext::savePng(const std::string& name, const core::Image8& img, std::string caption) {
    auto t = phase(Phase::Artifacts);
    if (!caption.empty()) captions_[name] = std::move(caption);
    if (images_ == ImagePolicy::All) writePng(name, img);
    if (images_ == ImagePolicy::Failing) heldPng_.emplace_back(name, img);
}

void CaseContext::saveExr(const std::string& name, const core::ImageF& img) {
    auto t = phase(Phase::Artifacts);
    if (images_ == ImagePolicy::All) writeExr(name, img);
    if (images_ == ImagePolicy::Failing) heldExr_.emplace_back(name, img);
}

void CaseContext::keepHeldImages(Status verdict) {
    auto t = phase(Phase::Artifacts);
    if (verdict != Status::Pass) {
        for (const auto& [name, img] : heldPng_) writePng(name, img);
        for (const auto& [name, img] : heldExr_) writeExr(name, img);
    }
    heldPng_.clear();
    heldExr_.clear();
}

std::map<std::string, std::string> CaseContext::captions() const {
    std::map<std::string, std::string> written;
    for (const auto& [name, caption] : captions_)
        if (artifacts_.contains(name)) written[name] = caption;
    return written;
}

void CaseContext::writePng(const std::string& name, const core::Image8& img) {
    std::filesystem::create_directories(artifactDir_);
    reports::writePng(std::filesystem::path(artifactDir_) / (name + ".png"), img);
    artifacts_[name] = artifactPrefix_ + "/" + name + ".png";
}

void CaseContext::writeExr(const std::string& name, const core::ImageF& img) {
    std::filesystem::create_directories(artifactDir_);
    reports::writeExr(std::filesystem::path(artifactDir_) / (name + ".exr"), img);
    artifacts_[name] = artifactPrefix_ + "/" + name + ".exr";
}

}  // namespace glassay
