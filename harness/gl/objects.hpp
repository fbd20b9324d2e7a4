#pragma once
// RAII handles for GL objects. Each owns one name and deletes it with the Api it came from.
#include <utility>

#include "harness/gl/api.hpp"

namespace glassay::gl {

template <auto Gen, auto Delete>
class Handle {
  public:
    explicit Handle(const Api& gl) : gl_(&gl) { (gl.*Gen)(1, &id_); }
    ~Handle() {
        if (id_) (gl_->*Delete)(1, &id_);
    }
    Handle(Handle&& o) noexcept : gl_(o.gl_), id_(std::exchange(o.id_, 0)) {}
    Handle& operator=(Handle&& o) noexcept {
        std::swap(gl_, o.gl_);
        std::swap(id_, o.id_);
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;

    GLuint id() const { return id_; }

  private:
    const Api* gl_;
    GLuint id_ = 0;
};

using Texture = Handle<&Api::GenTextures, &Api::DeleteTextures>;
using Framebuffer = Handle<&Api::GenFramebuffers, &Api::DeleteFramebuffers>;
using Renderbuffer = Handle<&Api::GenRenderbuffers, &Api::DeleteRenderbuffers>;
using Sampler = Handle<&Api::GenSamplers, &Api::DeleteSamplers>;

// The framebuffer every case draws into: RGBA8 color and DEPTH24_STENCIL8, the same on every
// backend. The default framebuffer is never used (a surfaceless one has no stencil).
class CaseFramebuffer {
  public:
    // Packed: one DEPTH24_STENCIL8 renderbuffer on both attachments. Separate: DEPTH_COMPONENT24
    // and STENCIL_INDEX8, for an ES 1.1 driver without OES_packed_depth_stencil.
    enum class DepthStencil { Packed, Separate };
    CaseFramebuffer(const Api& gl, int width, int height,
                    DepthStencil layout = DepthStencil::Packed);
    // GL_FRAMEBUFFER_COMPLETE, or the status that prevented completeness.
    GLenum status() const { return status_; }
    void bind() const;

  private:
    const Api& gl_;
    Renderbuffer color_, depthStencil_, stencil_;
    Framebuffer fbo_;
    GLenum status_ = 0;
};

}  // namespace glassay::gl
