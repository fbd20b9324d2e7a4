#include "harness/gl/objects.hpp"

namespace glassay::gl {

CaseFramebuffer::CaseFramebuffer(const Api& gl, int width, int height)
    : gl_(gl), color_(gl), depthStencil_(gl), fbo_(gl) {
    gl.BindRenderbuffer(GL_RENDERBUFFER, color_.id());
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    gl.BindRenderbuffer(GL_RENDERBUFFER, depthStencil_.id());
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
    gl.BindRenderbuffer(GL_RENDERBUFFER, 0);

    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.id());
    // Attached twice rather than through DEPTH_STENCIL_ATTACHMENT, which needs GL 3.0:
    // EXT_packed_depth_stencil drivers accept this form too.
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                               depthStencil_.id());
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                               depthStencil_.id());
    status_ = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
}

void CaseFramebuffer::bind() const {
    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    gl_.DrawBuffer(GL_COLOR_ATTACHMENT0);
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
}

}  // namespace glassay::gl
