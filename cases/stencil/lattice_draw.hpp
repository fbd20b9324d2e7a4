#pragma once
// Drawing the stencil-semantics lattice (reference/stencil/lattice.hpp): the starting stencil
// values and depths written with DrawPixels (on ES 1.1, which lacks it, with bit-plane draws),
// then one full-tile triangle per tile, scissored. On the shader APIs the draws go through the
// painter's GLSL program and the start values and depths are drawn as on ES 1.1.
#include "cases/stencil/painter.hpp"
#include "harness/case.hpp"
#include "reference/stencil/lattice.hpp"

namespace glassay::cases::stencil {

GLenum glFunc(reference::stencil::Func f);
GLenum glOp(reference::stencil::Op o);

// Writes the lattice's start values into the stencil buffer and its depths into the depth buffer
// (DrawPixels, glspec21 4.3.1 and 3.6.4; on ES 1.1 REPLACE through one-bit write masks and
// DepthFunc(ALWAYS) draws), clears colour to 0; leaves depth test LESS on, depth
// writes off, stencil test on, everything else as a fresh context has it.
void prepareLattice(const Painter& p, const reference::stencil::Lattice& l);

// The lattice's start values written into the stencil buffer without DrawPixels, on either API:
// one bit plane at a time, REPLACE through StencilMask(1 << bit) over the stripes where that bit
// is set (glspec21 and es_full_spec_1.1 4.1.5, 4.2.2). Identity matrices, colour writes on and
// the stencil and depth tests off afterwards.
void writeStartValues(const Painter& p, const reference::stencil::Lattice& l);

// Two triangles covering the window-space rectangle `r` of a `width` x `height` viewport exactly,
// at window depth 0.5, under identity matrices.
void drawWindowRect(const Painter& p, int width, int height, const core::Rect& r);

// One triangle covering the whole viewport at window depth 0.5 (z = 0), white, scissored to
// `tile`: counter-clockwise (front-facing under FrontFace(CCW)) unless `clockwise`.
void drawTile(const Painter& p, const core::Rect& tile, bool clockwise);

// StencilFunc, StencilOp and StencilMask with the face state (both faces).
void setBothFaces(const gl::Api& gl, const reference::stencil::FaceState& s);

// Back to the stencil state of a fresh context (both faces, FrontFace(CCW)).
void resetStencilState(const gl::Api& gl);

}  // namespace glassay::cases::stencil
