#pragma once
// Setting the reference's combiner stages, textures and meshes on the GL: the one place the dot3
// cases translate reference/dot3 terms into GL tokens.
#include <string>
#include <vector>

#include "harness/case.hpp"
#include "harness/gl/objects.hpp"
#include "reference/dot3/combiner.hpp"
#include "reference/dot3/raster.hpp"
#include "reference/dot3/texel_lookup.hpp"

namespace glassay::cases::dot3 {

namespace ref = reference::dot3;

GLenum glFunction(ref::Function f, ref::TokenSet tokens);
GLenum glOperand(ref::Operand o);
GLenum glSource(const ref::Argument& a);
// Combiner token names without the GL_ prefix ("ONE_MINUS_SRC_COLOR", "TEXTURE1").
std::string tokenName(GLenum e);
// "DOT3_RGB(TEXTURE SRC_COLOR, PREVIOUS ONE_MINUS_SRC_COLOR) x2 / alpha MODULATE(...) x4".
std::string describeStage(const ref::Stage& s);

// The integer texture-environment parameter `pname` of the active unit (-1 if the GL writes none).
GLint texEnvInt(const gl::Api& gl, GLenum pname);

// TEXTURE_ENV_MODE COMBINE and every parameter of `s` on texture unit `unit`.
void applyStage(const gl::Api& gl, int unit, const ref::Stage& s);

// The internal format of the RGBA8 textures: RGBA8 on desktop; on ES 1.1 internalformat must
// match format (es_full_spec_1.1 3.7.1), so RGBA, which the harness's RGBA8 framebuffer-class
// formats store at eight bits per channel too.
GLint rgbaInternalFormat(const gl::Api& gl);

// An RGBA8 texture with NEAREST filtering and CLAMP_TO_EDGE on `unit`, TEXTURE_2D enabled there.
gl::Texture bindTexture(const gl::Api& gl, int unit, const core::Image8& rgba);
// NEAREST minification and magnification, CLAMP_TO_EDGE in s and t on the texture bound to
// `target`: every pixel then reads whole texels the reference can name (texelAt), never a blend.
void setNearestClampToEdge(const gl::Api& gl, GLenum target);

// Orthographic projection onto the whole w x h framebuffer, window coordinates = object x, y.
void windowProjection(const gl::Api& gl, int w, int h);

// The window rectangle a texture spans, as the reference names it.
using Span = ref::WindowSpan;

// Draws `mesh` as GL_TRIANGLES from client arrays: its Color4ub colors, and on each of the first
// `units` texture units the coordinate ((x - x0) / w, (y - y0) / h).
void drawMesh(const gl::Api& gl, const ref::Mesh& mesh, int units, Span span);

// Where one texture unit's coordinates come from: the mesh's own (s, t, r), or the position over
// a span as above.
struct UnitCoords {
    bool fromMesh = false;
    Span span{};
};
// The same with coordinates per unit (unit i gets units[i]) and, when `eye` is not empty, the
// vertex positions given as eye coordinates (x, y, z, w) instead of the mesh's window positions.
void drawMesh(const gl::Api& gl, const ref::Mesh& mesh, const std::vector<UnitCoords>& units,
              const std::vector<std::array<float, 4>>& eye = {});

// What the textures drawn by setNearestClampToEdge give each pixel.
using ref::texelAt;

}  // namespace glassay::cases::dot3
