#pragma once
// One stencil-semantics case: a list of draws, each with its own stencil state, each over one
// tile of the lattice (reference/stencil/lattice.hpp); the stencil buffer is read back and
// compared exactly, and the colour buffer shows which fragments got through.
#include <functional>
#include <string>
#include <vector>

#include "harness/case.hpp"
#include "reference/stencil/stencil_ops.hpp"

namespace glassay::cases::stencil {

struct TileDraw {
    std::string label;                        // the GL calls that set the state, for messages
    reference::stencil::FaceState expected;   // the state the spec says its fragments use
    std::function<void(const gl::Api&)> set;  // those calls
    bool clockwise = false;                   // wind the triangle clockwise in window space
    // REPLACE meets a reference outside [0, 255]: either allowed answer passes (ReplaceRef).
    bool replaceChoice = false;
};

// A draw whose state is set with StencilFunc, StencilOp and StencilMask (both faces alike).
TileDraw plainDraw(const reference::stencil::FaceState& s);
std::string describe(const reference::stencil::FaceState& s);

struct LatticeCase {
    std::vector<TileDraw> draws;
    std::string source;  // the spec sections the draws rest on
    // Puts the stencil state back as a fresh context has it before each draw's `set`.
    std::function<void(const gl::Api&)> reset;
};

Verdict runLatticeCase(CaseContext& ctx, const LatticeCase& c);

}  // namespace glassay::cases::stencil
