#pragma once
// What the cube sampling cases share: a cube texture whose texels encode themselves, drawing
// triangles with per-vertex (s t r) in pixel coordinates, and the verdict from the decoded image.
#include <map>
#include <span>
#include <string>

#include <glm/vec3.hpp>

#include "analysis/cubemap/cube_samples.hpp"
#include "harness/case.hpp"
#include "reference/cubemap/pixel_expectations.hpp"

namespace glassay::cases::cubemap {

// The internal format of the RGBA images: RGBA8 on desktop; GL_RGBA on ES 1.1, where
// internalformat must equal format and sized formats do not exist (es_full_spec_1.1 3.7.1).
GLint rgbaFormat(const gl::Api& gl);

// Uploads `levels` levels (level L is max(1, size >> L) square) of all six faces of the bound
// TEXTURE_CUBE_MAP, every texel encoding its face, level and (i, j)
// (reference/cubemap/texel_code.hpp). Sets NEAREST (NEAREST_MIPMAP_NEAREST with levels > 1) and
// CLAMP_TO_EDGE. On ES 1.1 there is no TEXTURE_MAX_LEVEL nor TEXTURE_WRAP_R (es_full_spec_1.1
// table 3.13): `levels` must then be 1 or the whole chain.
void uploadCodedCube(const gl::Api& gl, int size, int levels);

// A 2D texture (bound to TEXTURE_2D) of the same code, every texel labelled with face `label`:
// the sphere map, checked as if it were that face (reference/cubemap/texgen_sphere.hpp).
void uploadCoded2D(const gl::Api& gl, int size, int label);

// GL state in which a fragment's color is its NEAREST cube texel unchanged: REPLACE, no dither,
// primary color (0,0,0,0) so an untextured fragment reads as background; window = eye
// coordinates through an orthographic projection with pixel units, so w = 1 and (s t r)
// interpolate linearly in window space. On the shader APIs only the dither and the viewport:
// glsl_cube.hpp's program does the rest.
void setUpCodedDrawing(const gl::Api& gl, int width, int height);

// Draws with glTexCoord3f / glVertex2f at window positions; triangles of one level in one
// Begin/End after setting BASE_LEVEL = MAX_LEVEL to that level. ES 1.1 has no such levels
// (es_full_spec_1.1 table 3.13): there every triangle is of level 0.
void drawExplicitTriangles(const gl::Api& gl, std::span<const reference::cubemap::CubeTriangle> t);

// The triangles as they are, levels untouched: one Begin/End of glTexCoord3f / glVertex2f on
// desktop, client arrays of (s t r) and window positions on ES 1.1.
void drawCubeTriangles(const gl::Api& gl, std::span<const reference::cubemap::CubeTriangle> t);

// 2^-SUBPIXEL_BITS and the spec's 1 part in 10^5.
reference::cubemap::SamplePrecision queryPrecision(const gl::Api& gl);

// The sections and wording the cube analysis cites on `api`: GL 2.1's (the analysis's defaults)
// on the fixed-function APIs, es_spec_3.2's and glspec46.core's on the shader APIs.
analysis::cubemap::CubeRuleText cubeRuleText(ClientApi api);

// Reads, decodes and judges the drawing; saves actual, decoded_faces, expected_faces, error.
// tieGroups: group -> the exact direction of that tie tile, for the observed tie rule.
Verdict judgeCubeDrawing(CaseContext& ctx, const reference::cubemap::PixelExpectations& expected,
                         const std::map<int, glm::dvec3>& tieGroups, const std::string& levelRule,
                         const std::string& what);

// Whether a face size is a power of two: the ids and requirements of NPOT rows depend on it.
inline bool powerOfTwo(int n) {
    return n > 0 && (n & (n - 1)) == 0;
}

}  // namespace glassay::cases::cubemap
