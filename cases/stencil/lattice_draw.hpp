#pragma once
// Drawing the stencil-semantics lattice (reference/stencil/lattice.hpp): the starting stencil
// values and depths written with DrawPixels, then one full-tile triangle per tile, scissored.
#include "harness/case.hpp"
#include "reference/stencil/lattice.hpp"

namespace glassay::cases::stencil {

GLenum glFunc(reference::stencil::Func f);
GLenum glOp(reference::stencil::Op o);

// Writes the lattice's start values into the stencil buffer and its depths into the depth buffer
// (DrawPixels, glspec21 4.3.1 and 3.6.4), clears colour to 0; leaves depth test LESS on, depth
// writes off, stencil test on, everything else as a fresh context has it.
void prepareLattice(const gl::Api& gl, const reference::stencil::Lattice& l);

// One triangle covering the whole viewport at window depth 0.5 (z = 0), white, scissored to
// `tile`: counter-clockwise (front-facing under FrontFace(CCW)) unless `clockwise`.
void drawTile(const gl::Api& gl, const core::Rect& tile, bool clockwise);

// StencilFunc, StencilOp and StencilMask with the face state (both faces).
void setBothFaces(const gl::Api& gl, const reference::stencil::FaceState& s);

// Back to the stencil state of a fresh context (both faces, FrontFace(CCW)).
void resetStencilState(const gl::Api& gl);

}  // namespace glassay::cases::stencil
