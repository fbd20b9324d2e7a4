#pragma once
// How a shadow-volume case draws its volumes into the stencil buffer, as data: the ops of each
// pass and how the passes tell front faces from back faces (culling, or one of the APIs for
// two-sided stencil). A table row names its passes; drawPasses issues them.
#include <variant>

#include "cases/stencil/painter.hpp"
#include "harness/case.hpp"
#include "reference/stencil/shadow_scene.hpp"

namespace glassay::cases::stencil {

// The arguments of StencilOp: (sfail, dpfail, dppass).
struct StencilOps {
    GLenum sfail, dpfail, dppass;
};

constexpr StencilOps kInvertOnDepthPass{GL_KEEP, GL_KEEP, GL_INVERT};
constexpr StencilOps kIncrOnDepthPass{GL_KEEP, GL_KEEP, GL_INCR};
constexpr StencilOps kDecrOnDepthPass{GL_KEEP, GL_KEEP, GL_DECR};
constexpr StencilOps kIncrWrapOnDepthPass{GL_KEEP, GL_KEEP, GL_INCR_WRAP};
constexpr StencilOps kDecrWrapOnDepthPass{GL_KEEP, GL_KEEP, GL_DECR_WRAP};
constexpr StencilOps kIncrOnDepthFail{GL_KEEP, GL_INCR, GL_KEEP};
constexpr StencilOps kDecrOnDepthFail{GL_KEEP, GL_DECR, GL_KEEP};
constexpr StencilOps kIncrWrapOnDepthFail{GL_KEEP, GL_INCR_WRAP, GL_KEEP};
constexpr StencilOps kDecrWrapOnDepthFail{GL_KEEP, GL_DECR_WRAP, GL_KEEP};

// Two passes selected by culling: the first over back faces (CullFace(FRONT)) when
// `backFacesFirst`, else over front faces; the second over the other faces.
struct CulledPasses {
    StencilOps first;
    bool backFacesFirst;
    StencilOps second;
};

// One pass over all faces, culling off.
struct OnePass {
    StencilOps ops;
};

enum class TwoSidedApi {
    Gl20,  // StencilOpSeparate
    Ext,   // EXT_stencil_two_side: ActiveStencilFaceEXT then StencilOp
    Ati    // StencilOpSeparateATI
};
struct FaceOps {
    GLenum face;
    StencilOps ops;
};
// One pass with culling off, the ops picked by facing through one of the APIs for two-sided
// stencil. The faces are set in the order given: a driver whose call for one face also writes the
// other shows only in the order the case chose.
struct TwoSidedPass {
    TwoSidedApi api;
    FaceOps first, second;
};

using VolumePasses = std::variant<CulledPasses, OnePass, TwoSidedPass>;

// Issues `passes` over `volumes`, `layers` copies each, in the state beginVolumes set.
void drawPasses(const Painter& p, const VolumePasses& passes,
                const reference::stencil::ClipTriangles& volumes, int layers);

}  // namespace glassay::cases::stencil
