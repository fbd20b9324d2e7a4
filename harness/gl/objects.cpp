#include "harness/gl/objects.hpp"

namespace glassay::gl {

CaseFramebuffer::CaseFramebuffer(const Api& gl, int width, int height, DepthStencil layout)
    : gl_(gl), color_(gl), depthStencil_(gl), stencil_(gl), fbo_(gl) {
    // On OpenGL ES 1.1 the same calls are OES_framebuffer_object's, with OES_rgb8_rgba8's RGBA8
    // and OES_packed_depth_stencil's DEPTH24_STENCIL8 (the same token values as desktop's).
    gl.BindRenderbuffer(GL_RENDERBUFFER, color_.id());
    gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    gl.BindRenderbuffer(GL_RENDERBUFFER, depthStencil_.id());
    const bool packed = layout == DepthStencil::Packed;
    gl.RenderbufferStorage(GL_RENDERBUFFER, packed ? GL_DEPTH24_STENCIL8 : GL_DEPTH_COMPONENT24,
                           width, height);
    if (!packed) {
        gl.BindRenderbuffer(GL_RENDERBUFFER, stencil_.id());
        gl.RenderbufferStorage(GL_RENDERBUFFER, GL_STENCIL_INDEX8, width, height);
    }
    gl.BindRenderbuffer(GL_RENDERBUFFER, 0);

    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_.id());
    // Attached twice rather than through DEPTH_STENCIL_ATTACHMENT, which needs GL 3.0:
    // EXT_packed_depth_stencil drivers (and OES_packed_depth_stencil ones) accept this form too.
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                               depthStencil_.id());
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                               packed ? depthStencil_.id() : stencil_.id());
    status_ = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
}

void CaseFramebuffer::bind() const {
    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
    if (gl_.es()) return;  // ES 1.1 has one colour attachment and no DrawBuffer/ReadBuffer
    gl_.DrawBuffer(GL_COLOR_ATTACHMENT0);
    gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
}

}  // namespace glassay::gl
