#include "cases/aniso/shader_draw.hpp"

#include <string>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "cases/common/glsl.hpp"

namespace glassay::cases::aniso {

namespace {

// Window coordinates through a GLM orthographic matrix.
const char* kWindowVertex = R"(
uniform mat4 uProjection;
in vec2 aPosition;
void main() { gl_Position = uProjection * vec4(aPosition, 0.0, 1.0); }
)";

// The coordinate is formed relative to the band's centre, where gl_FragCoord - uCentre is exact,
// so the float error stays a few ulps of the small offset (layoutBands puts st near 0 there).
const char* kGradientFragment = R"(
uniform sampler2D uTexture;
uniform vec2 uCentre, uStCentre, uDx, uDy;
out vec4 fragColor;
void main() {
    vec2 d = gl_FragCoord.xy - uCentre;
    vec2 st = uStCentre + d.x * uDx + d.y * uDy;
    fragColor = textureGrad(uTexture, st, uDx, uDy);
}
)";

const char* kPlaneVertex = R"(
uniform mat4 uMvp, uTextureMatrix;
in vec2 aPlane;
out vec2 vSt;
void main() {
    gl_Position = uMvp * vec4(aPlane, 0.0, 1.0);
    vSt = (uTextureMatrix * vec4(aPlane, 0.0, 1.0)).xy;
}
)";

const char* kPlaneFragment = R"(
uniform sampler2D uTexture;
in vec2 vSt;
out vec4 fragColor;
void main() { fragColor = texture(uTexture, vSt); }
)";

void setMatrix(const gl::Api& gl, GLint location, const glm::dmat4& m) {
    const glm::mat4 f(m);
    gl.UniformMatrix4fv(location, 1, GL_FALSE, glm::value_ptr(f));
}

glm::dmat4 windowProjection(int width, int height) {
    return glm::ortho(0.0, static_cast<double>(width), 0.0, static_cast<double>(height), -1.0, 1.0);
}

}  // namespace

GradientBands::GradientBands(CaseContext& ctx, const std::vector<Band>& bands)
    : ctx_(ctx), bands_(bands) {
    const std::string h = glslHeader(ctx, "highp");
    build_ = gl::buildProgram(ctx.gl, h + kWindowVertex, h + kGradientFragment, {"aPosition"});
    if (!build_) return;
    std::vector<GLfloat> xy;
    const auto w = static_cast<GLfloat>(ctx.width());
    for (const Band& b : bands_) {
        const auto y0 = static_cast<GLfloat>(b.y0), y1 = static_cast<GLfloat>(b.y1);
        xy.insert(xy.end(), {0, y0, w, y0, w, y1, 0, y0, w, y1, 0, y1});
    }
    quads_.emplace(ctx.gl, xy, std::initializer_list<gl::Attribute>{{0, 2}});
}

void GradientBands::draw(int baseWidth, int baseHeight) const {
    const auto& gl = ctx_.gl;
    const gl::Program& p = *build_.program;
    p.use();
    setMatrix(gl, p.uniform("uProjection"), windowProjection(ctx_.width(), ctx_.height()));
    gl.Uniform1i(p.uniform("uTexture"), 0);
    const glm::dvec2 size(baseWidth, baseHeight);
    for (std::size_t i = 0; i < bands_.size(); ++i) {
        const Band& b = bands_[i];
        const glm::dvec2 centre(ctx_.width() / 2.0, (b.y0 + b.y1) / 2.0);
        const glm::vec2 st(b.map.at(centre.x, centre.y) / size), dx(b.map.dx / size),
            dy(b.map.dy / size);
        gl.Uniform2f(p.uniform("uCentre"), static_cast<GLfloat>(centre.x),
                     static_cast<GLfloat>(centre.y));
        gl.Uniform2f(p.uniform("uStCentre"), st.x, st.y);
        gl.Uniform2f(p.uniform("uDx"), dx.x, dx.y);
        gl.Uniform2f(p.uniform("uDy"), dy.x, dy.y);
        gl.DrawArrays(GL_TRIANGLES, static_cast<GLint>(6 * i), 6);
    }
    gl.UseProgram(0);
}

namespace {

// The inverse of RecedingPlane's homography as a projective map of plane points (u, v, 0, 1):
// window x = centreX + depth (u - u0) / (v - v0), y = horizonY - scale depth / (v - v0), so
// with clip w = v - v0 both are linear in (u, v); then the window-to-clip orthographic matrix.
glm::dmat4 planeToClip(const ref::RecedingPlane& p, int width, int height) {
    glm::dmat4 toWindow(0.0);  // column-major: toWindow[column][row]
    toWindow[0][0] = p.depth;
    toWindow[1][0] = p.centreX;
    toWindow[3][0] = -(p.depth * p.u0 + p.centreX * p.v0);
    toWindow[1][1] = p.horizonY;
    toWindow[3][1] = -(p.horizonY * p.v0 + p.scale * p.depth);
    toWindow[1][3] = 1.0;
    toWindow[3][3] = -p.v0;
    return windowProjection(width, height) * toWindow;
}

}  // namespace

PerspectivePlane::PerspectivePlane(CaseContext& ctx, const ref::RecedingPlane& plane,
                                   int textureSize)
    : ctx_(ctx), textureSize_(textureSize) {
    const std::string h = glslHeader(ctx, "highp");
    build_ = gl::buildProgram(ctx.gl, h + kPlaneVertex, h + kPlaneFragment, {"aPlane"});
    if (!build_) return;
    const double w = ctx.width(), hgt = ctx.height();
    std::vector<GLfloat> corners;
    const std::pair<double, double> windowCorners[] = {{0.0, 0.0}, {w, 0.0}, {w, hgt},
                                                       {0.0, 0.0}, {w, hgt}, {0.0, hgt}};
    for (const auto& [x, y] : windowCorners) {
        const glm::dvec2 uv = plane.at(x, y);
        corners.insert(corners.end(), {static_cast<GLfloat>(uv.x), static_cast<GLfloat>(uv.y)});
    }
    quad_.emplace(ctx.gl, corners, std::initializer_list<gl::Attribute>{{0, 2}});
    const gl::Program& p = *build_.program;
    p.use();
    setMatrix(ctx.gl, p.uniform("uMvp"), planeToClip(plane, ctx.width(), ctx.height()));
    ctx.gl.Uniform1i(p.uniform("uTexture"), 0);
    ctx.gl.UseProgram(0);
}

void PerspectivePlane::draw(double slide) const {
    const auto& gl = ctx_.gl;
    const gl::Program& p = *build_.program;
    p.use();
    // Texel coordinates slid along v, then to [0, 1) texture coordinates.
    const glm::dmat4 tm = glm::translate(
        glm::scale(glm::dmat4(1.0), glm::dvec3(1.0 / textureSize_)), glm::dvec3(0.0, slide, 0.0));
    setMatrix(gl, p.uniform("uTextureMatrix"), tm);
    quad_->draw(GL_TRIANGLES);
    gl.UseProgram(0);
}

}  // namespace glassay::cases::aniso
