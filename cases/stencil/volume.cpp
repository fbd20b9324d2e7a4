// stencil.volume.*: shadow volumes drawn into the stencil buffer, one case per technique and API,
// the counts compared exactly per pixel (glspec21 4.1.5, 2.14.1 facing, 3.5.1; EXT_stencil_wrap;
// EXT_stencil_two_side; ATI_separate_stencil; ARB_depth_clamp).
#include "cases/stencil/requirements.hpp"
#include "cases/stencil/shadow_case.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::stencil {

namespace {

using reference::stencil::Extrusion;
using reference::stencil::Technique;
using Order = ShadowCase::Order;

struct VolumeCase {
    const char* name;
    const char* text;
    Requirements (*needs)();
    ShadowCase shadow;
    // On OpenGL ES 1.1: what the row needs and the sections it rests on there; nullptr for the
    // two-sided and DEPTH_CLAMP rows, which ES 1.1 cannot express (es_full_spec_1.1 4.1.5, 2.11).
    EsNeeds esNeeds = nullptr;
    const char* esSource = nullptr;
    // On OpenGL ES 3 and the core profile, drawn through the GLSL program (painter.hpp): what the
    // row needs there and its sources with the sections in braces (citations.hpp); nullptr for
    // the EXT_stencil_two_side and ATI_separate_stencil rows, which neither API has.
    ShaderNeeds shaderNeeds = nullptr;
    const char* shaderSource = nullptr;

    std::string id() const { return std::string("stencil.volume.") + name; }
    std::string description() const { return text; }
    Requirements requirements() const { return needs(); }
    std::vector<ClientApi> apis() const {
        return apisOf(esNeeds != nullptr, shaderNeeds != nullptr);
    }
    Requirements requirements(ClientApi api) const {
        return needsOn(api, needs, esNeeds, shaderNeeds);
    }
    ShadowCase shadowOn(ClientApi api) const {
        ShadowCase s = shadow;
        if (api == ClientApi::Gles1) s.source = esSource;
        if (shaderOnly(api)) s.source = shaderSource;
        return s;
    }
};

constexpr const char* kInvertSource = "glspec21 4.1.5 (INVERT), 2.14.1 (facing), 3.5.1";
constexpr const char* kTwoSideSource =
    "glspec21 4.1.5 (StencilOpSeparate: front ops for front-facing polygons, 2.14.1), "
    "EXT_stencil_wrap";
constexpr const char* kEsInvertSource = "es_full_spec_1.1 4.1.5 (INVERT), 3.5.1 (facing)";
constexpr const char* kEsWrapSource =
    "OES_stencil_wrap (ES 1.1 extension pack, chapter 6); es_full_spec_1.1 4.1.5";
constexpr const char* kZFailSource =
    "glspec21 4.1.5 (dpfail op), ARB_depth_clamp (no near/far clipping, depth clamped)";

// z-pass counting with the wrapping ops, back faces first: the count goes below zero and must
// wrap back.
constexpr CulledPasses kZPassWrapBackFirst{kDecrWrapOnDepthPass, true, kIncrWrapOnDepthPass};
// z-fail (Carmack's reverse) with saturating ops: back faces count up where the depth test fails.
constexpr CulledPasses kZFailBackFirst{kIncrOnDepthFail, true, kDecrOnDepthFail};
// One pass of two-sided z-pass, front faces counting up.
constexpr TwoSidedPass twoSidedZPass(TwoSidedApi api, bool backFirst) {
    const FaceOps front{GL_FRONT, kIncrWrapOnDepthPass}, back{GL_BACK, kDecrWrapOnDepthPass};
    return backFirst ? TwoSidedPass{api, back, front} : TwoSidedPass{api, front, back};
}
// One pass of two-sided z-fail, back faces first, counting up where the depth test fails.
constexpr TwoSidedPass twoSidedZFail(TwoSidedApi api) {
    return {api, {GL_BACK, kIncrWrapOnDepthFail}, {GL_FRONT, kDecrWrapOnDepthFail}};
}
// Capped volumes under DEPTH_CLAMP: nothing is clipped at the far plane.
constexpr reference::stencil::VolumeOptions kCapped{true, Extrusion::Finite};
// Capped volumes extruded to infinity (w = 0).
constexpr reference::stencil::VolumeOptions kToInfinity{true, Extrusion::Infinite};

// In report order.
constexpr VolumeCase kVolumeCases[] = {
    {"invert_back_then_front",
     "INVERT on depth pass over the volumes' back faces, then their front faces",
     none,
     {Technique::InvertDepthPass, kInvertSource,
      CulledPasses{kInvertOnDepthPass, true, kInvertOnDepthPass}},
     none,
     kEsInvertSource,
     shaderCore,
     "{stencil} (INVERT), {facing} (facing)"},
    {"invert_one_pass",
     "INVERT on depth pass over all volume faces in one pass, culling off",
     none,
     {Technique::InvertDepthPass, kInvertSource, OnePass{kInvertOnDepthPass}},
     none,
     kEsInvertSource,
     shaderCore,
     "{stencil} (INVERT), {facing} (facing)"},
    {"invert_write_mask",
     "INVERT on depth pass with StencilMask(0x01) toggles only bit 0",
     none,
     {.technique = Technique::InvertDepthPass,
      .source = "glspec21 4.1.5 (INVERT), 4.2.2 (StencilMask selects the bits written)",
      .passes = OnePass{kInvertOnDepthPass},
      .writeMask = 0x01},
     none,
     "es_full_spec_1.1 4.1.5 (INVERT), 4.2.2 (StencilMask selects the bits written)",
     shaderCore,
     "{stencil} (INVERT), {masks} (StencilMask selects the bits written)"},
    {"zpass_incr_decr",
     "z-pass: INCR on depth pass for front faces, then DECR for back faces",
     none,
     {Technique::ZPassSaturating, "glspec21 4.1.5 (INCR, DECR saturate)",
      CulledPasses{kIncrOnDepthPass, false, kDecrOnDepthPass}},
     none,
     "es_full_spec_1.1 4.1.5 (INCR, DECR saturate)",
     shaderCore,
     "{stencil} (INCR, DECR saturate)"},
    {"zpass_wrap_back_first",
     "z-pass: DECR_WRAP on back faces first, then INCR_WRAP on front faces",
     wrapOps,
     {Technique::ZPassWrapping, "EXT_stencil_wrap; glspec21 4.1.5", kZPassWrapBackFirst},
     esWrapOps,
     kEsWrapSource,
     shaderCore,
     "{stencil} (INCR_WRAP, DECR_WRAP wrap modulo 2^s)"},
    {"two_sided_gl20",
     "z-pass in one pass: StencilOpSeparate INCR_WRAP front, DECR_WRAP back",
     separateStencil,
     {.technique = Technique::ZPassWrapping,
      .source = kTwoSideSource,
      .passes = twoSidedZPass(TwoSidedApi::Gl20, false),
      .order = Order::BackFacingFirst},
     nullptr,
     nullptr,
     shaderCore,
     "{stencil} (StencilOpSeparate: front ops for front-facing polygons), {facing} (facing)"},
    {"two_sided_ext",
     "z-pass in one pass: EXT_stencil_two_side, INCR_WRAP front, DECR_WRAP back",
     zPassTwoSidedExt,
     {.technique = Technique::ZPassWrapping,
      .source = "EXT_stencil_two_side 4.1.5 (ActiveStencilFaceEXT), EXT_stencil_wrap",
      .passes = twoSidedZPass(TwoSidedApi::Ext, true),
      .order = Order::BackFacingFirst}},
    {"two_sided_ati",
     "z-pass in one pass: ATI_separate_stencil, INCR_WRAP front, DECR_WRAP back",
     zPassTwoSidedAti,
     {.technique = Technique::ZPassWrapping,
      .source = "ATI_separate_stencil (StencilOpSeparateATI), EXT_stencil_wrap",
      .passes = twoSidedZPass(TwoSidedApi::Ati, false),
      .order = Order::BackFacingFirst}},
    {"two_sided_front_face_cw",
     "Two-sided z-pass with volumes wound clockwise under FrontFace(CW)",
     separateStencil,
     {.technique = Technique::ZPassWrapping,
      .source = "glspec21 2.14.1 (FrontFace(CW) decides which polygons are front facing) and "
                "4.1.5 (StencilOpSeparate)",
      .passes = twoSidedZPass(TwoSidedApi::Gl20, false),
      .volumesClockwise = true,
      .order = Order::BackFacingFirst},
     nullptr,
     nullptr,
     shaderCore,
     "{facing} (FrontFace(CW) decides which polygons are front facing, from the window-space "
     "winding of gl_Position) and {stencil} (StencilOpSeparate)"},
    {"zfail_depth_clamp",
     "z-fail: INCR on depth fail for back faces, then DECR for front faces; capped volumes under "
     "DEPTH_CLAMP",
     depthClamp,
     {.technique = Technique::ZFailSaturating,
      .source = kZFailSource,
      .passes = kZFailBackFirst,
      .volumes = kCapped,
      .depthClamp = true},
     nullptr,
     nullptr,
     shaderDepthClamp,
     "{stencil} (dpfail op), {clamp} (no near/far clipping, depth clamped)"},
    {"zfail_infinite_far",
     "z-fail with volumes extruded to infinity (w = 0) under a far plane at infinity",
     none,
     {.technique = Technique::ZFailSaturating,
      .source = "glspec21 4.1.5 (dpfail op), 2.11 (a projection with the far plane at infinity "
                "keeps points at infinity inside the clip volume)",
      .passes = kZFailBackFirst,
      .farAtInfinity = true,
      .volumes = kToInfinity},
     none,
     "es_full_spec_1.1 4.1.5 (dpfail op), 2.10 (a projection with the far plane at infinity keeps "
     "points at infinity inside the clip volume)",
     shaderCore,
     "{stencil} (dpfail op), {clip} (a projection with the far plane at infinity keeps points at "
     "infinity inside the clip volume)"},
    {"zfail_two_sided",
     "z-fail in one pass: StencilOpSeparate INCR_WRAP back, DECR_WRAP front on depth fail, "
     "DEPTH_CLAMP",
     zFailTwoSidedGl20,
     {.technique = Technique::ZFailWrapping,
      .source = kZFailSource,
      .passes = twoSidedZFail(TwoSidedApi::Gl20),
      .volumes = kCapped,
      .depthClamp = true,
      .order = Order::EyeFacingFirst},
     nullptr,
     nullptr,
     shaderDepthClamp,
     "{stencil} (StencilOpSeparate; dpfail op), {clamp} (no near/far clipping, depth clamped)"},
    {"zfail_two_sided_ext",
     "z-fail in one pass: EXT_stencil_two_side INCR_WRAP back, DECR_WRAP front on depth fail, "
     "DEPTH_CLAMP",
     zFailTwoSidedExt,
     {.technique = Technique::ZFailWrapping,
      .source = "EXT_stencil_two_side 4.1.5 (ActiveStencilFaceEXT), glspec21 4.1.5 (dpfail op), "
                "ARB_depth_clamp",
      .passes = twoSidedZFail(TwoSidedApi::Ext),
      .volumes = kCapped,
      .depthClamp = true,
      .order = Order::EyeFacingFirst}},
    {"zfail_two_sided_ati",
     "z-fail in one pass: ATI_separate_stencil INCR_WRAP back, DECR_WRAP front on depth fail, "
     "DEPTH_CLAMP",
     zFailTwoSidedAti,
     {.technique = Technique::ZFailWrapping,
      .source = "ATI_separate_stencil (StencilOpSeparateATI), glspec21 4.1.5 (dpfail op), "
                "ARB_depth_clamp",
      .passes = twoSidedZFail(TwoSidedApi::Ati),
      .volumes = kCapped,
      .depthClamp = true,
      .order = Order::EyeFacingFirst}},
    // The eye inside a volume: z-fail stays right; z-pass is off by one, as predicted.
    {"zfail_eye_inside",
     "z-fail with the eye inside a box's shadow volume, DEPTH_CLAMP",
     depthClamp,
     {.technique = Technique::ZFailSaturating,
      .source = kZFailSource,
      .passes = kZFailBackFirst,
      .scenes = Scenes::EyeInside,
      .volumes = kCapped,
      .depthClamp = true},
     nullptr,
     nullptr,
     shaderDepthClamp,
     "{stencil} (dpfail op), {clamp} (no near/far clipping, depth clamped)"},
    {"zfail_eye_inside_infinite_far",
     "z-fail with the eye inside a volume, volumes to infinity, far plane at infinity",
     none,
     {.technique = Technique::ZFailSaturating,
      .source = "glspec21 4.1.5, 2.11 (far plane at infinity), 2.12 (near clipping)",
      .passes = kZFailBackFirst,
      .scenes = Scenes::EyeInside,
      .farAtInfinity = true,
      .volumes = kToInfinity},
     none,
     "es_full_spec_1.1 4.1.5, 2.10 (far plane at infinity), 2.11 (near clipping)",
     shaderCore,
     "{stencil}, {clip} (far plane at infinity; near clipping)"},
    {"zpass_eye_inside",
     "z-pass with the eye inside a volume leaves the off-by-one counts the reference predicts",
     wrapOps,
     {.technique = Technique::ZPassWrapping,
      .source = "EXT_stencil_wrap; glspec21 2.12 (near clipping removes the faces behind the eye)",
      .passes = kZPassWrapBackFirst,
      .scenes = Scenes::EyeInside},
     esWrapOps,
     "OES_stencil_wrap; es_full_spec_1.1 2.11 (near clipping removes the faces behind the eye)",
     shaderCore,
     "{stencil} (INCR_WRAP, DECR_WRAP); {clip} (near clipping removes the faces behind the eye)"},
};

}  // namespace

void addVolume(Registry& r) {
    addRows(r, kVolumeCases, [](CaseContext& ctx, const VolumeCase& c) {
        return runShadowCase(ctx, c.shadowOn(ctx.api()));
    });
}

}  // namespace glassay::cases::stencil
