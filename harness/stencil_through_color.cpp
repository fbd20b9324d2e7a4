// CaseContext::readStencilThroughColor: the stencil buffer read without ReadPixels(STENCIL_INDEX),
// which OpenGL ES 1.1 lacks. Only calls both APIs have, so that desktop GL proves it.
#include <array>
#include <vector>

#include "harness/case.hpp"

namespace glassay {

namespace {

// The capabilities that change a full-screen quad's colour or coverage (fixed-function
// fragment operations, es_full_spec_1.1 sections 3.9-4.1, and the desktop ones they lack).
std::vector<GLenum> capabilitiesToDisable(const gl::Api& gl, const gl::Info& info) {
    std::vector<GLenum> caps = {
        GL_DEPTH_TEST, GL_ALPHA_TEST,   GL_BLEND,          GL_FOG,    GL_LIGHTING,
        GL_CULL_FACE,  GL_SCISSOR_TEST, GL_COLOR_LOGIC_OP, GL_DITHER, GL_POLYGON_OFFSET_FILL};
    GLint planes = 0;
    gl.GetIntegerv(GL_MAX_CLIP_PLANES, &planes);
    for (GLint i = 0; i < planes; ++i) caps.push_back(GL_CLIP_PLANE0 + i);
    if (!gl.es() && info.has("GL_EXT_stencil_two_side"))
        caps.push_back(GL_STENCIL_TEST_TWO_SIDE_EXT);
    return caps;
}

// Per texture unit: the targets whose enable would texture the quad.
std::vector<GLenum> textureTargets(const gl::Api& gl, const gl::Info& info) {
    std::vector<GLenum> targets = {GL_TEXTURE_2D};
    if (gl.es() ? info.has("GL_OES_texture_cube_map")
                : info.atLeast(1, 3) || info.has("GL_ARB_texture_cube_map"))
        targets.push_back(GL_TEXTURE_CUBE_MAP);
    if (!gl.es()) {
        targets.push_back(GL_TEXTURE_1D);
        if (info.atLeast(1, 2)) targets.push_back(GL_TEXTURE_3D);
    }
    return targets;
}

// Saves the state the passes change, disables what would alter the quad, and puts it all back.
class SavedState {
  public:
    SavedState(const gl::Api& gl, const gl::Info& info) : gl_(gl) {
        gl.GetBooleanv(GL_COLOR_WRITEMASK, colorMask_.data());
        gl.GetFloatv(GL_COLOR_CLEAR_VALUE, clearColor_.data());
        for (GLenum p : kStencilQueries) stencil_.push_back(get(p));
        gl.GetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture_);
        gl.GetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &clientActiveTexture_);
        gl.GetIntegerv(GL_ARRAY_BUFFER_BINDING, &arrayBuffer_);
        gl.GetIntegerv(GL_VERTEX_ARRAY_SIZE, &vertexSize_);
        gl.GetIntegerv(GL_VERTEX_ARRAY_TYPE, &vertexType_);
        gl.GetIntegerv(GL_VERTEX_ARRAY_STRIDE, &vertexStride_);
        gl.GetPointerv(GL_VERTEX_ARRAY_POINTER, &vertexPointer_);
        GLint units = 1;
        if (gl.ActiveTexture && gl.ClientActiveTexture)
            gl.GetIntegerv(GL_MAX_TEXTURE_UNITS, &units);
        for (GLenum cap : capabilitiesToDisable(gl, info)) keep(cap, false);
        keep(GL_STENCIL_TEST, true);
        for (GLenum array : {GL_COLOR_ARRAY, GL_NORMAL_ARRAY}) keepArray(array, false);
        keepArray(GL_VERTEX_ARRAY, true);
        const std::vector<GLenum> targets = textureTargets(gl, info);
        for (GLint u = 0; u < units; ++u) {
            if (units > 1) {
                gl.ActiveTexture(GL_TEXTURE0 + u);
                gl.ClientActiveTexture(GL_TEXTURE0 + u);
            }
            for (GLenum t : targets) keep(t, false, u);
            keepArray(GL_TEXTURE_COORD_ARRAY, false, u);
        }
        for (GLenum m : {GL_PROJECTION, GL_MODELVIEW}) {
            gl.MatrixMode(m);
            gl.PushMatrix();
            gl.LoadIdentity();
        }
        gl.BindBuffer(GL_ARRAY_BUFFER, 0);
    }

    ~SavedState() {
        for (GLenum m : {GL_PROJECTION, GL_MODELVIEW}) {
            gl_.MatrixMode(m);
            gl_.PopMatrix();
        }
        for (const Enable& e : enables_) {
            if (e.unit >= 0) gl_.ActiveTexture(GL_TEXTURE0 + e.unit);
            e.was ? gl_.Enable(e.cap) : gl_.Disable(e.cap);
        }
        for (const Enable& e : arrays_) {
            if (e.unit >= 0) gl_.ClientActiveTexture(GL_TEXTURE0 + e.unit);
            e.was ? gl_.EnableClientState(e.cap) : gl_.DisableClientState(e.cap);
        }
        gl_.ActiveTexture(activeTexture_);
        gl_.ClientActiveTexture(clientActiveTexture_);
        gl_.VertexPointer(vertexSize_, vertexType_, vertexStride_, vertexPointer_);
        gl_.BindBuffer(GL_ARRAY_BUFFER, arrayBuffer_);
        gl_.ColorMask(colorMask_[0], colorMask_[1], colorMask_[2], colorMask_[3]);
        gl_.ClearColor(clearColor_[0], clearColor_[1], clearColor_[2], clearColor_[3]);
        gl_.StencilFunc(stencil_[0], stencil_[1], stencil_[2]);
        gl_.StencilOp(stencil_[3], stencil_[4], stencil_[5]);
        gl_.StencilMask(stencil_[6]);
    }
    SavedState(const SavedState&) = delete;
    SavedState& operator=(const SavedState&) = delete;

  private:
    static constexpr GLenum kStencilQueries[] = {GL_STENCIL_FUNC,
                                                 GL_STENCIL_REF,
                                                 GL_STENCIL_VALUE_MASK,
                                                 GL_STENCIL_FAIL,
                                                 GL_STENCIL_PASS_DEPTH_FAIL,
                                                 GL_STENCIL_PASS_DEPTH_PASS,
                                                 GL_STENCIL_WRITEMASK};
    struct Enable {
        GLenum cap;
        bool was;
        int unit;  // texture unit it belongs to, or -1
    };
    GLint get(GLenum p) const {
        GLint v = 0;
        gl_.GetIntegerv(p, &v);
        return v;
    }
    void keep(GLenum cap, bool on, int unit = -1) {
        enables_.push_back({cap, gl_.IsEnabled(cap) == GL_TRUE, unit});
        on ? gl_.Enable(cap) : gl_.Disable(cap);
    }
    void keepArray(GLenum array, bool on, int unit = -1) {
        arrays_.push_back({array, gl_.IsEnabled(array) == GL_TRUE, unit});
        on ? gl_.EnableClientState(array) : gl_.DisableClientState(array);
    }

    const gl::Api& gl_;
    std::array<GLboolean, 4> colorMask_{};
    std::array<GLfloat, 4> clearColor_{};
    std::vector<GLint> stencil_;
    std::vector<Enable> enables_, arrays_;
    GLint activeTexture_ = GL_TEXTURE0, clientActiveTexture_ = GL_TEXTURE0, arrayBuffer_ = 0;
    GLint vertexSize_ = 4, vertexType_ = GL_FLOAT, vertexStride_ = 0;
    void* vertexPointer_ = nullptr;
};

}  // namespace

core::Image8 CaseContext::readStencilThroughColor() {
    if (gl.shaderOnly()) return readStencilThroughColorGlsl();
    auto t = phase(Phase::Readback);
    SavedState saved(gl, glInfo);
    static constexpr GLfloat kQuad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    gl.VertexPointer(2, GL_FLOAT, 0, kQuad);
    gl.Color4f(1, 1, 1, 1);
    return stencilFromBitPasses([&] { gl.DrawArrays(GL_TRIANGLE_STRIP, 0, 4); });
}

core::Image8 CaseContext::stencilFromBitPasses(const std::function<void()>& drawQuad) {
    core::Image8 stencil(width_, height_, 1);
    gl.StencilMask(0);
    gl.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    // Bits 0-3 land in R, G, B, A of one image, bits 4-7 in those of a second.
    for (int group = 0; group < 2; ++group) {
        gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        gl.ClearColor(0, 0, 0, 0);
        gl.Clear(GL_COLOR_BUFFER_BIT);
        for (int channel = 0; channel < 4; ++channel) {
            const GLuint bit = 1u << (group * 4 + channel);
            gl.ColorMask(channel == 0, channel == 1, channel == 2, channel == 3);
            gl.StencilFunc(GL_EQUAL, static_cast<GLint>(bit), bit);
            drawQuad();
        }
        const core::Image8 bits = readColor();
        for (int i = 0; i < width_ * height_; ++i)
            for (int channel = 0; channel < 4; ++channel)
                if (bits.data[i * 4 + channel] >= 128)
                    stencil.data[i] |= static_cast<std::uint8_t>(1u << (group * 4 + channel));
    }
    return stencil;
}

}  // namespace glassay
