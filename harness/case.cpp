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

CaseContext::CaseContext(const gl::Api& api, const gl::Info& info, int width, int height,
                         std::string artifactDir, std::string artifactPrefix)
    : gl(api),
      glInfo(info),
      width_(width),
      height_(height),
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
    }
}

analysis::Image8 CaseContext::readColor() {
    auto t = phase(Phase::Readback);
    analysis::Image8 img(width_, height_, 4);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, img.data.data());
    return img;
}

analysis::Image8 CaseContext::readStencil() {
    auto t = phase(Phase::Readback);
    analysis::Image8 img(width_, height_, 1);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl.ReadPixels(0, 0, width_, height_, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, img.data.data());
    return img;
}

void CaseContext::savePng(const std::string& name, const analysis::Image8& img) {
    std::filesystem::create_directories(artifactDir_);
    reports::writePng(std::filesystem::path(artifactDir_) / (name + ".png"), img);
    artifacts_[name] = artifactPrefix_ + "/" + name + ".png";
}

void CaseContext::saveExr(const std::string& name, const analysis::ImageF& img) {
    std::filesystem::create_directories(artifactDir_);
    reports::writeExr(std::filesystem::path(artifactDir_) / (name + ".exr"), img);
    artifacts_[name] = artifactPrefix_ + "/" + name + ".exr";
}

}  // namespace glassay
