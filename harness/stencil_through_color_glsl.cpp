// CaseContext::readStencilThroughColor on the shader-only APIs (OpenGL ES 3, core profile): the
// same eight colour passes as the fixed-function version, drawn by a one-line GLSL program from a
// vertex array object, with the state they change saved and put back.
#include <array>
#include <stdexcept>
#include <vector>

#include "harness/case.hpp"
#include "harness/gl/program.hpp"

namespace glassay {

namespace {

// The fragment operations that change a full-screen quad's colour or coverage
// (es_spec_3.2 chapters 13-15, glspec46.core chapters 14 and 17).
std::vector<GLenum> capabilitiesToDisable(const gl::Api& gl) {
    std::vector<GLenum> caps = {GL_DEPTH_TEST,
                                GL_BLEND,
                                GL_CULL_FACE,
                                GL_SCISSOR_TEST,
                                GL_DITHER,
                                GL_POLYGON_OFFSET_FILL,
                                GL_SAMPLE_ALPHA_TO_COVERAGE,
                                GL_SAMPLE_COVERAGE,
                                GL_RASTERIZER_DISCARD};
    if (!gl.es()) caps.push_back(GL_COLOR_LOGIC_OP);
    return caps;
}

class SavedShaderState {
  public:
    explicit SavedShaderState(const gl::Api& gl) : gl_(gl) {
        gl.GetBooleanv(GL_COLOR_WRITEMASK, colorMask_.data());
        gl.GetFloatv(GL_COLOR_CLEAR_VALUE, clearColor_.data());
        gl.GetIntegerv(GL_CURRENT_PROGRAM, &program_);
        for (GLenum p : kStencilQueries) stencil_.push_back(get(p));
        for (GLenum cap : capabilitiesToDisable(gl)) keep(cap, false);
        keep(GL_STENCIL_TEST, true);
    }
    ~SavedShaderState() {
        for (const auto& [cap, was] : enables_) was ? gl_.Enable(cap) : gl_.Disable(cap);
        gl_.UseProgram(static_cast<GLuint>(program_));
        gl_.ColorMask(colorMask_[0], colorMask_[1], colorMask_[2], colorMask_[3]);
        gl_.ClearColor(clearColor_[0], clearColor_[1], clearColor_[2], clearColor_[3]);
        const GLint* f = stencil_.data();
        gl_.StencilFuncSeparate(GL_FRONT, f[0], f[1], static_cast<GLuint>(f[2]));
        gl_.StencilOpSeparate(GL_FRONT, f[3], f[4], f[5]);
        gl_.StencilMaskSeparate(GL_FRONT, static_cast<GLuint>(f[6]));
        const GLint* b = f + 7;
        gl_.StencilFuncSeparate(GL_BACK, b[0], b[1], static_cast<GLuint>(b[2]));
        gl_.StencilOpSeparate(GL_BACK, b[3], b[4], b[5]);
        gl_.StencilMaskSeparate(GL_BACK, static_cast<GLuint>(b[6]));
    }
    SavedShaderState(const SavedShaderState&) = delete;
    SavedShaderState& operator=(const SavedShaderState&) = delete;

  private:
    static constexpr GLenum kStencilQueries[] = {GL_STENCIL_FUNC,
                                                 GL_STENCIL_REF,
                                                 GL_STENCIL_VALUE_MASK,
                                                 GL_STENCIL_FAIL,
                                                 GL_STENCIL_PASS_DEPTH_FAIL,
                                                 GL_STENCIL_PASS_DEPTH_PASS,
                                                 GL_STENCIL_WRITEMASK,
                                                 GL_STENCIL_BACK_FUNC,
                                                 GL_STENCIL_BACK_REF,
                                                 GL_STENCIL_BACK_VALUE_MASK,
                                                 GL_STENCIL_BACK_FAIL,
                                                 GL_STENCIL_BACK_PASS_DEPTH_FAIL,
                                                 GL_STENCIL_BACK_PASS_DEPTH_PASS,
                                                 GL_STENCIL_BACK_WRITEMASK};
    GLint get(GLenum p) const {
        GLint v = 0;
        gl_.GetIntegerv(p, &v);
        return v;
    }
    void keep(GLenum cap, bool on) {
        enables_.emplace_back(cap, gl_.IsEnabled(cap) == GL_TRUE);
        on ? gl_.Enable(cap) : gl_.Disable(cap);
    }

    const gl::Api& gl_;
    std::array<GLboolean, 4> colorMask_{};
    std::array<GLfloat, 4> clearColor_{};
    GLint program_ = 0;
    std::vector<GLint> stencil_;
    std::vector<std::pair<GLenum, bool>> enables_;
};

gl::Program whiteProgram(const gl::Api& gl) {
    const std::string version = gl.es() ? "#version 300 es\n" : "#version 330 core\n";
    gl::ProgramBuild b = gl::buildProgram(
        gl,
        version + "in vec2 position;\nvoid main() { gl_Position = vec4(position, 0.0, 1.0); }\n",
        version + "precision mediump float;\nout vec4 color;\nvoid main() { color = vec4(1.0); }\n",
        {"position"});
    // A failure here is the driver's, but it is the harness's readback that cannot proceed.
    if (!b)
        throw std::runtime_error("the stencil readback's " + b.failedStage +
                                 " did not build: " + b.log);
    return std::move(*b.program);
}

}  // namespace

core::Image8 CaseContext::readStencilThroughColorGlsl() {
    auto t = phase(Phase::Readback);
    SavedShaderState saved(gl);
    const gl::Program program = whiteProgram(gl);
    static constexpr GLfloat kQuad[] = {-1, -1, 1, -1, -1, 1, 1, 1};
    const gl::VertexData quad(gl, kQuad, {{0, 2}});
    program.use();
    return stencilFromBitPasses([&] { quad.draw(GL_TRIANGLE_STRIP); });
}

}  // namespace glassay
