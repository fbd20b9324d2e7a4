#pragma once
// Drawing the reference's clip-space triangles: identity matrices (a GLM identity uniform on the
// shader APIs), so the GL receives exactly the floats the reference evaluates.
#include "cases/stencil/painter.hpp"
#include "harness/case.hpp"
#include "reference/stencil/shadow_scene.hpp"

namespace glassay::cases::stencil {

// Draws `t` as GL_TRIANGLES, `layers` times over; with its colours if asked.
void drawTriangles(const Painter& p, const reference::stencil::ClipTriangles& t, bool withColor,
                   int layers = 1);

// The scene pass: flat colour and depth, back faces culled, stencil untouched.
void drawScene(const Painter& p, const reference::stencil::ClipTriangles& scene);

// State for drawing volumes into the stencil buffer only: colour and depth writes off, depth test
// LESS on, stencil test on with ALWAYS, culling off; the caller sets ops and culling.
void beginVolumes(const gl::Api& gl);

// Back to the state a fresh context has for what the volume passes changed.
void endVolumes(const gl::Api& gl);

}  // namespace glassay::cases::stencil
