// Shadow volumes into the stencil buffer, per technique (glspec21 4.1.5, 2.14.1 facing, 3.5.1;
// EXT_stencil_wrap; EXT_stencil_two_side; ATI_separate_stencil; ARB_depth_clamp).
#include "cases/stencil/volume_cases.hpp"

#include "cases/stencil/shadow_case.hpp"
#include "cases/stencil/volume_draw.hpp"

namespace glassay::cases {

namespace {

using reference::stencil::ClipTriangles;
using reference::stencil::Extrusion;
using reference::stencil::Technique;
using stencil::ShadowCase;

const std::vector<Requirement> kWrap = {{{1, 4}, {}}, {{1, 0}, {"GL_EXT_stencil_wrap"}}};
const std::vector<Requirement> kGl20 = {{{2, 0}, {}}};
const std::vector<Requirement> kDepthClamp = {{{3, 2}, {}}, {{1, 0}, {"GL_ARB_depth_clamp"}}};
const std::vector<Requirement> kDepthClampWrap = {{{3, 2}, {}}, {{1, 4}, {"GL_ARB_depth_clamp"}}};

// Two passes selected by culling: back faces (CullFace(FRONT)) with `backOps`, then front faces
// with `frontOps`; each ops triple is (sfail, dpfail, dppass).
struct Ops {
    GLenum sfail, dpfail, dppass;
};
void twoPasses(const gl::Api& gl, const ClipTriangles& t, int layers, Ops first, bool firstBack,
               Ops second) {
    gl.Enable(GL_CULL_FACE);
    gl.CullFace(firstBack ? GL_FRONT : GL_BACK);
    gl.StencilOp(first.sfail, first.dpfail, first.dppass);
    stencil::drawTriangles(gl, t, false, layers);
    gl.CullFace(firstBack ? GL_BACK : GL_FRONT);
    gl.StencilOp(second.sfail, second.dpfail, second.dppass);
    stencil::drawTriangles(gl, t, false, layers);
}

// The wrapping counts of the one-pass two-sided cases, on depth pass and on depth fail.
constexpr Ops kZPassIncr{GL_KEEP, GL_KEEP, GL_INCR_WRAP};
constexpr Ops kZPassDecr{GL_KEEP, GL_KEEP, GL_DECR_WRAP};
constexpr Ops kZFailIncr{GL_KEEP, GL_INCR_WRAP, GL_KEEP};
constexpr Ops kZFailDecr{GL_KEEP, GL_DECR_WRAP, GL_KEEP};

// One pass with culling off, the ops picked by facing through one of the APIs for two-sided
// stencil. The faces are set in the order given: a driver whose call for one face also writes the
// other shows only in the order the case chose.
enum class TwoSidedApi {
    Gl20,  // StencilOpSeparate
    Ext,   // EXT_stencil_two_side: ActiveStencilFaceEXT then StencilOp
    Ati    // StencilOpSeparateATI
};
struct FaceOps {
    GLenum face;
    Ops ops;
};
void twoSidedPass(const gl::Api& gl, const ClipTriangles& t, int layers, TwoSidedApi api,
                  FaceOps first, FaceOps second) {
    if (api == TwoSidedApi::Ext) gl.Enable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    if (api == TwoSidedApi::Ati) gl.StencilFuncSeparateATI(GL_ALWAYS, GL_ALWAYS, 0, 0xFF);
    for (const FaceOps& f : {first, second}) {
        switch (api) {
            case TwoSidedApi::Gl20:
                gl.StencilOpSeparate(f.face, f.ops.sfail, f.ops.dpfail, f.ops.dppass);
                break;
            case TwoSidedApi::Ext:
                gl.ActiveStencilFaceEXT(f.face);
                // Under EXT_stencil_two_side the back face has its own func and mask too.
                if (f.face == GL_BACK) {
                    gl.StencilFunc(GL_ALWAYS, 0, 0xFF);
                    gl.StencilMask(0xFF);
                }
                gl.StencilOp(f.ops.sfail, f.ops.dpfail, f.ops.dppass);
                break;
            case TwoSidedApi::Ati:
                gl.StencilOpSeparateATI(f.face, f.ops.sfail, f.ops.dpfail, f.ops.dppass);
                break;
        }
    }
    stencil::drawTriangles(gl, t, false, layers);
    if (api == TwoSidedApi::Ext) gl.Disable(GL_STENCIL_TEST_TWO_SIDE_EXT);
}

ShadowCase base(Technique t, const char* source) {
    ShadowCase c{};
    c.scenes = reference::stencil::groundSphereBoxScenes();
    c.technique = t;
    c.source = source;
    return c;
}

void add(Registry& r, const char* id, const char* description, std::vector<Requirement> req,
         ShadowCase c) {
    r.add({id, description, std::move(req)},
          [c = std::move(c)](CaseContext& ctx) { return stencil::runShadowCase(ctx, c); });
}

}  // namespace

void addStencilVolumes(Registry& r) {
    constexpr Ops invert{GL_KEEP, GL_KEEP, GL_INVERT};
    constexpr const char* kInvertSource = "glspec21 4.1.5 (INVERT), 2.14.1 (facing), 3.5.1";

    // The seed's technique: INVERT on depth pass, back faces then front faces.
    {
        ShadowCase c = base(Technique::InvertDepthPass, kInvertSource);
        c.draw = [=](const gl::Api& gl, const ClipTriangles& t, int layers) {
            twoPasses(gl, t, layers, invert, true, invert);
        };
        add(r, "stencil.volume.invert_back_then_front",
            "INVERT on depth pass over the volumes' back faces, then their front faces", {}, c);
    }
    {
        ShadowCase c = base(Technique::InvertDepthPass, kInvertSource);
        c.draw = [](const gl::Api& gl, const ClipTriangles& t, int layers) {
            gl.StencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
            stencil::drawTriangles(gl, t, false, layers);
        };
        add(r, "stencil.volume.invert_one_pass",
            "INVERT on depth pass over all volume faces in one pass, culling off", {}, c);
    }
    {
        ShadowCase c =
            base(Technique::InvertDepthPass,
                 "glspec21 4.1.5 (INVERT), 4.2.2 (StencilMask selects the bits written)");
        c.writeMask = 0x01;
        c.draw = [](const gl::Api& gl, const ClipTriangles& t, int layers) {
            gl.StencilMask(0x01);
            gl.StencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
            stencil::drawTriangles(gl, t, false, layers);
        };
        add(r, "stencil.volume.invert_write_mask",
            "INVERT on depth pass with StencilMask(0x01) toggles only bit 0", {}, c);
    }
    // z-pass counting.
    {
        ShadowCase c = base(Technique::ZPassSaturating, "glspec21 4.1.5 (INCR, DECR saturate)");
        c.draw = [](const gl::Api& gl, const ClipTriangles& t, int layers) {
            twoPasses(gl, t, layers, {GL_KEEP, GL_KEEP, GL_INCR}, false,
                      {GL_KEEP, GL_KEEP, GL_DECR});
        };
        add(r, "stencil.volume.zpass_incr_decr",
            "z-pass: INCR on depth pass for front faces, then DECR for back faces", {}, c);
    }
    {
        ShadowCase c = base(Technique::ZPassWrapping, "EXT_stencil_wrap; glspec21 4.1.5");
        c.draw = [](const gl::Api& gl, const ClipTriangles& t, int layers) {
            // Back faces first: the count goes below zero and must wrap back.
            twoPasses(gl, t, layers, {GL_KEEP, GL_KEEP, GL_DECR_WRAP}, true,
                      {GL_KEEP, GL_KEEP, GL_INCR_WRAP});
        };
        add(r, "stencil.volume.zpass_wrap_back_first",
            "z-pass: DECR_WRAP on back faces first, then INCR_WRAP on front faces", kWrap, c);
    }
    // Two-sided stencil in one pass, each API.
    constexpr const char* kTwoSideSource =
        "glspec21 4.1.5 (StencilOpSeparate: front ops for front-facing polygons, 2.14.1), "
        "EXT_stencil_wrap";
    {
        ShadowCase c = base(Technique::ZPassWrapping, kTwoSideSource);
        c.order = ShadowCase::Order::BackFacingFirst;
        c.draw = [](const gl::Api& gl, const ClipTriangles& t, int layers) {
            twoSidedPass(gl, t, layers, TwoSidedApi::Gl20, {GL_FRONT, kZPassIncr},
                         {GL_BACK, kZPassDecr});
        };
        add(r, "stencil.volume.two_sided_gl20",
            "z-pass in one pass: StencilOpSeparate INCR_WRAP front, DECR_WRAP back", kGl20, c);
    }
    {
        ShadowCase c = base(Technique::ZPassWrapping,
                            "EXT_stencil_two_side 4.1.5 (ActiveStencilFaceEXT), EXT_stencil_wrap");
        c.order = ShadowCase::Order::BackFacingFirst;
        c.draw = [](const gl::Api& gl, const ClipTriangles& t, int layers) {
            twoSidedPass(gl, t, layers, TwoSidedApi::Ext, {GL_BACK, kZPassDecr},
                         {GL_FRONT, kZPassIncr});
        };
        add(r, "stencil.volume.two_sided_ext",
            "z-pass in one pass: EXT_stencil_two_side, INCR_WRAP front, DECR_WRAP back",
            {{{1, 0}, {"GL_EXT_stencil_two_side", "GL_EXT_stencil_wrap"}},
             {{1, 4}, {"GL_EXT_stencil_two_side"}}},
            c);
    }
    {
        ShadowCase c = base(Technique::ZPassWrapping,
                            "ATI_separate_stencil (StencilOpSeparateATI), EXT_stencil_wrap");
        c.order = ShadowCase::Order::BackFacingFirst;
        c.draw = [](const gl::Api& gl, const ClipTriangles& t, int layers) {
            twoSidedPass(gl, t, layers, TwoSidedApi::Ati, {GL_FRONT, kZPassIncr},
                         {GL_BACK, kZPassDecr});
        };
        add(r, "stencil.volume.two_sided_ati",
            "z-pass in one pass: ATI_separate_stencil, INCR_WRAP front, DECR_WRAP back",
            {{{1, 0}, {"GL_ATI_separate_stencil", "GL_EXT_stencil_wrap"}},
             {{1, 4}, {"GL_ATI_separate_stencil"}}},
            c);
    }
    {
        ShadowCase c = base(Technique::ZPassWrapping,
                            "glspec21 2.14.1 (FrontFace(CW) decides which polygons are front "
                            "facing) and 4.1.5 (StencilOpSeparate)");
        c.volumesClockwise = true;
        c.order = ShadowCase::Order::BackFacingFirst;
        c.draw = [](const gl::Api& gl, const ClipTriangles& t, int layers) {
            twoSidedPass(gl, t, layers, TwoSidedApi::Gl20, {GL_FRONT, kZPassIncr},
                         {GL_BACK, kZPassDecr});
        };
        add(r, "stencil.volume.two_sided_front_face_cw",
            "Two-sided z-pass with volumes wound clockwise under FrontFace(CW)", kGl20, c);
    }
    // z-fail (Carmack's reverse): capped volumes, nothing clipped at the far plane.
    constexpr const char* kZFailSource =
        "glspec21 4.1.5 (dpfail op), ARB_depth_clamp (no near/far clipping, depth clamped)";
    auto zfailTwoPass = [](const gl::Api& gl, const ClipTriangles& t, int layers) {
        twoPasses(gl, t, layers, {GL_KEEP, GL_INCR, GL_KEEP}, true, {GL_KEEP, GL_DECR, GL_KEEP});
    };
    {
        ShadowCase c = base(Technique::ZFailSaturating, kZFailSource);
        c.volumes.caps = true;
        c.depthClamp = true;
        c.draw = zfailTwoPass;
        add(r, "stencil.volume.zfail_depth_clamp",
            "z-fail: INCR on depth fail for back faces, then DECR for front faces; capped "
            "volumes under DEPTH_CLAMP",
            kDepthClamp, c);
    }
    {
        ShadowCase c = base(Technique::ZFailSaturating,
                            "glspec21 4.1.5 (dpfail op), 2.11 (a projection with the far plane "
                            "at infinity keeps points at infinity inside the clip volume)");
        c.scenes = reference::stencil::groundSphereBoxScenes(true);
        c.volumes = {true, Extrusion::Infinite};
        c.draw = zfailTwoPass;
        add(r, "stencil.volume.zfail_infinite_far",
            "z-fail with volumes extruded to infinity (w = 0) under a far plane at infinity", {},
            c);
    }
    // One-pass z-fail, INCR_WRAP back and DECR_WRAP front on depth fail under DEPTH_CLAMP, through
    // each API that exposes two-sided stencil.
    struct OnePassZFail {
        TwoSidedApi api;
        const char* id;
        const char* description;
        const char* source;
        std::vector<Requirement> req;
    };
    const OnePassZFail onePassZFail[] = {
        {TwoSidedApi::Gl20,
         "stencil.volume.zfail_two_sided",
         "z-fail in one pass: StencilOpSeparate INCR_WRAP back, DECR_WRAP front on depth fail, "
         "DEPTH_CLAMP",
         kZFailSource,
         {{{3, 2}, {}}, {{2, 0}, {"GL_ARB_depth_clamp"}}}},
        {TwoSidedApi::Ext,
         "stencil.volume.zfail_two_sided_ext",
         "z-fail in one pass: EXT_stencil_two_side INCR_WRAP back, DECR_WRAP front on depth "
         "fail, DEPTH_CLAMP",
         "EXT_stencil_two_side 4.1.5 (ActiveStencilFaceEXT), glspec21 4.1.5 (dpfail op), "
         "ARB_depth_clamp",
         {{{3, 2}, {"GL_EXT_stencil_two_side"}},
          {{1, 4}, {"GL_EXT_stencil_two_side", "GL_ARB_depth_clamp"}}}},
        {TwoSidedApi::Ati,
         "stencil.volume.zfail_two_sided_ati",
         "z-fail in one pass: ATI_separate_stencil INCR_WRAP back, DECR_WRAP front on depth "
         "fail, DEPTH_CLAMP",
         "ATI_separate_stencil (StencilOpSeparateATI), glspec21 4.1.5 (dpfail op), "
         "ARB_depth_clamp",
         {{{3, 2}, {"GL_ATI_separate_stencil"}},
          {{1, 4}, {"GL_ATI_separate_stencil", "GL_ARB_depth_clamp"}}}},
    };
    for (const OnePassZFail& z : onePassZFail) {
        ShadowCase c = base(Technique::ZFailWrapping, z.source);
        c.volumes.caps = true;
        c.depthClamp = true;
        c.order = ShadowCase::Order::EyeFacingFirst;
        c.draw = [api = z.api](const gl::Api& gl, const ClipTriangles& t, int layers) {
            twoSidedPass(gl, t, layers, api, {GL_BACK, kZFailIncr}, {GL_FRONT, kZFailDecr});
        };
        add(r, z.id, z.description, z.req, c);
    }
    // The eye inside a volume: z-fail stays right; z-pass is off by one, as predicted.
    {
        ShadowCase c = base(Technique::ZFailSaturating, kZFailSource);
        c.scenes = reference::stencil::eyeInsideScenes();
        c.volumes.caps = true;
        c.depthClamp = true;
        c.draw = zfailTwoPass;
        add(r, "stencil.volume.zfail_eye_inside",
            "z-fail with the eye inside a box's shadow volume, DEPTH_CLAMP", kDepthClamp, c);
    }
    {
        ShadowCase c = base(Technique::ZFailSaturating,
                            "glspec21 4.1.5, 2.11 (far plane at infinity), 2.12 (near clipping)");
        c.scenes = reference::stencil::eyeInsideScenes(true);
        c.volumes = {true, Extrusion::Infinite};
        c.draw = zfailTwoPass;
        add(r, "stencil.volume.zfail_eye_inside_infinite_far",
            "z-fail with the eye inside a volume, volumes to infinity, far plane at infinity", {},
            c);
    }
    {
        ShadowCase c = base(Technique::ZPassWrapping,
                            "EXT_stencil_wrap; glspec21 2.12 (near "
                            "clipping removes the faces behind the eye)");
        c.scenes = reference::stencil::eyeInsideScenes();
        c.draw = [](const gl::Api& gl, const ClipTriangles& t, int layers) {
            twoPasses(gl, t, layers, {GL_KEEP, GL_KEEP, GL_DECR_WRAP}, true,
                      {GL_KEEP, GL_KEEP, GL_INCR_WRAP});
        };
        add(r, "stencil.volume.zpass_eye_inside",
            "z-pass with the eye inside a volume leaves the off-by-one counts the reference "
            "predicts",
            kWrap, c);
    }
    // Enough identical layers that counts pass 255: saturating and wrapping ops part ways.
    {
        ShadowCase c = base(Technique::ZPassSaturating,
                            "glspec21 4.1.5 (INCR clamps at 2^s - 1, "
                            "DECR at 0)");
        c.layers = 300;
        c.draw = [](const gl::Api& gl, const ClipTriangles& t, int layers) {
            twoPasses(gl, t, layers, {GL_KEEP, GL_KEEP, GL_INCR}, false,
                      {GL_KEEP, GL_KEEP, GL_DECR});
        };
        add(r, "stencil.layers.saturate_300",
            "300 copies of the volumes, INCR then DECR: counts saturate at 255 and 0", {}, c);
    }
    {
        ShadowCase c = base(Technique::ZPassWrapping, "EXT_stencil_wrap (modulo 2^s)");
        c.layers = 300;
        c.draw = [](const gl::Api& gl, const ClipTriangles& t, int layers) {
            twoPasses(gl, t, layers, {GL_KEEP, GL_KEEP, GL_INCR_WRAP}, false,
                      {GL_KEEP, GL_KEEP, GL_DECR_WRAP});
        };
        add(r, "stencil.layers.wrap_300",
            "300 copies of the volumes, INCR_WRAP then DECR_WRAP: counts wrap modulo 256", kWrap,
            c);
    }
}

}  // namespace glassay::cases
