// stencil.semantics.*: the stencil test and ops underneath every shadow-volume technique, one draw
// per state over a lattice of every starting value (glspec21 4.1.5 stencil test, 4.1.6 depth
// test, 4.2.2 write mask, 2.14.1 and 3.5.1 facing; EXT_stencil_wrap; EXT_stencil_two_side;
// ATI_separate_stencil).
#include <fmt/format.h>

#include "cases/stencil/citations.hpp"
#include "cases/stencil/lattice_case.hpp"
#include "cases/stencil/lattice_draw.hpp"
#include "cases/stencil/requirements.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::stencil {

namespace {

namespace rs = reference::stencil;
using rs::FaceState;
using rs::Func;
using rs::Op;

// Each op once in each slot over eight draws: sfail op k, dpfail op k+3, dppass op k+5 (mod 8), so
// the three slots of a draw always hold different ops and a slot mix-up shows.
FaceState cycled(int k, Func f) {
    FaceState s;
    s.func = f;
    s.ref = 0xC3;  // what REPLACE writes
    s.sfail = rs::kAllOps[k % 8];
    s.dpfail = rs::kAllOps[(k + 3) % 8];
    s.dppass = rs::kAllOps[(k + 5) % 8];
    return s;
}

// A case whose draws start from the state of a fresh context.
LatticeCase freshStateCase(const char* source) {
    LatticeCase c;
    c.reset = resetStencilState;
    c.source = source;
    return c;
}

// NEVER sends every fragment down sfail; ALWAYS sends each down dpfail or dppass by its depth.
LatticeCase opsCase() {
    LatticeCase c = freshStateCase(
        "glspec21 4.1.5 (sfail, dpfail and dppass ops; INCR and DECR saturate), "
        "4.1.6, EXT_stencil_wrap (INCR_WRAP, DECR_WRAP wrap modulo 2^s)");
    for (int k = 0; k < 8; ++k) {
        c.draws.push_back(plainDraw(cycled(k, Func::Never)));
        c.draws.push_back(plainDraw(cycled(k, Func::Always)));
    }
    return c;
}

// Every op on dpfail and on dppass under a write mask: draw k has dpfail op k and dppass op k + 1,
// the masks alternating between 0x5A and 0x81 (given with bits above s, which are ignored); one
// NEVER draw with INVERT on sfail; one INVERT draw with write mask 0, which writes nothing.
LatticeCase writeMaskCase() {
    LatticeCase c = freshStateCase(
        "glspec21 4.2.2 (StencilMask: only the bits set in the mask are written), 4.1.5");
    for (int k = 0; k < 8; ++k)
        c.draws.push_back(plainDraw({.ref = 0xC3,
                                     .dpfail = rs::kAllOps[k],
                                     .dppass = rs::kAllOps[(k + 1) % 8],
                                     .writeMask = k % 2 ? 0xFFFFFF81u : 0x5Au}));
    c.draws.push_back(plainDraw({.func = Func::Never, .sfail = Op::Invert, .writeMask = 0x5A}));
    c.draws.push_back(plainDraw(
        {.sfail = Op::Invert, .dpfail = Op::Invert, .dppass = Op::Invert, .writeMask = 0}));
    return c;
}

LatticeCase funcsCase() {
    LatticeCase c = freshStateCase(
        "glspec21 4.1.5 (the s low bits of mask AND both ref and the stored value; "
        "ref clamped to [0, 2^s - 1]; LESS passes when ref < stored)");
    struct RefMask {
        std::int32_t ref;
        std::uint32_t mask;
    };
    // In range; a value mask with bits above s; references above and below the range.
    // Two masks per function keep the number of distinct states (each a shader variant on some
    // drivers) down; 300 and -5 still compare differently clamped and unclamped under both.
    constexpr RefMask kRefs[] = {{0x5A, ~0u}, {300, ~0u}, {0x5A, 0xFFFFFF3Cu}, {-5, 0xFFFFFF3Cu}};
    for (Func f : rs::kAllFuncs) {
        // INVERT never equals KEEP, so the stored value tells pass from fail on every value.
        for (const RefMask& rm : kRefs)
            c.draws.push_back(
                plainDraw({.func = f, .ref = rm.ref, .valueMask = rm.mask, .sfail = Op::Invert}));
    }
    return c;
}

LatticeCase replaceRefCase() {
    LatticeCase c = freshStateCase(
        "glspec21 4.1.5 (REPLACE writes the reference value, clamped to [0, 2^s - 1]; the "
        "value mask does not apply to it)");
    for (std::int32_t ref : {300, -1, 256, -256, 1000, 255, 0}) {
        FaceState s;
        s.ref = ref;
        s.func = ref == 1000 ? Func::Never : Func::Always;
        s.sfail = s.dpfail = s.dppass = Op::Replace;
        TileDraw d = plainDraw(s);
        d.replaceChoice = rs::clampedRef(ref) != ref;
        c.draws.push_back(d);
    }
    c.draws.push_back(plainDraw({.ref = 0x5A,
                                 .valueMask = 0x0F,
                                 .sfail = Op::Replace,
                                 .dpfail = Op::Replace,
                                 .dppass = Op::Replace}));
    return c;
}

// Front and back states that differ in every field, set front first and back second (a driver
// that lets the back calls overwrite the front shows).
struct FacePair {
    FaceState front, back;
};
std::vector<FacePair> facePairs() {
    return {
        {{Func::Less, 0x40, 0xF0, Op::Invert, Op::Incr, Op::DecrWrap, 0xFF},
         {Func::Gequal, 0x9C, 0x3F, Op::Zero, Op::IncrWrap, Op::Replace, 0x7E}},
        {{Func::Notequal, 0x33, 0xFF, Op::DecrWrap, Op::Replace, Op::IncrWrap, 0xF0},
         {Func::Equal, 0x01, 0x03, Op::Incr, Op::Zero, Op::Invert, 0x0F}},
        {{Func::Always, 0x80, ~0u, Op::Keep, Op::Decr, Op::Zero, ~0u},
         {Func::Never, 0x11, ~0u, Op::Invert, Op::Keep, Op::Keep, 0xFF}},
    };
}

void funcSeparate(const gl::Api& gl, GLenum face, const FaceState& s) {
    gl.StencilFuncSeparate(face, glFunc(s.func), s.ref, s.valueMask);
    gl.StencilOpSeparate(face, glOp(s.sfail), glOp(s.dpfail), glOp(s.dppass));
    gl.StencilMaskSeparate(face, s.writeMask);
}

// Four draws per pair: front-facing and back-facing, each under FrontFace(CCW) and (CW).
void addFacing(LatticeCase& c, const FacePair& p, const std::string& how,
               std::function<void(const gl::Api&)> set) {
    for (bool cw : {false, true}) {
        for (bool backFacing : {false, true}) {
            TileDraw d;
            d.label = fmt::format("{}, {}-facing under FrontFace({}); front {} / back {}", how,
                                  backFacing ? "back" : "front", cw ? "CW" : "CCW",
                                  describe(p.front), describe(p.back));
            d.expected = backFacing ? p.back : p.front;
            // Under FrontFace(CW) a clockwise triangle is the front-facing one.
            d.clockwise = backFacing != cw;
            d.set = [set, cw](const gl::Api& gl) {
                set(gl);
                gl.FrontFace(cw ? GL_CW : GL_CCW);
            };
            c.draws.push_back(d);
        }
    }
}

LatticeCase facesGl20Case() {
    LatticeCase c = freshStateCase(
        "glspec21 4.1.5 (back-facing polygons use the back set), 2.14.1 and 3.5.1 (facing "
        "follows FrontFace), 4.2.2 (StencilMaskSeparate)");
    for (const FacePair& p : facePairs()) {
        addFacing(c, p, "StencilFunc/Op/MaskSeparate(FRONT) then (BACK)", [p](const gl::Api& gl) {
            funcSeparate(gl, GL_FRONT, p.front);
            funcSeparate(gl, GL_BACK, p.back);
        });
    }
    // FRONT_AND_BACK sets both sets; plain StencilFunc/StencilOp/StencilMask set both too.
    const FacePair p = facePairs()[0];
    for (bool backFacing : {false, true}) {
        TileDraw d;
        d.label = fmt::format("separate(BACK) then separate(FRONT_AND_BACK), {}-facing",
                              backFacing ? "back" : "front");
        d.expected = p.front;
        d.clockwise = backFacing;
        d.set = [p](const gl::Api& gl) {
            funcSeparate(gl, GL_BACK, p.back);
            funcSeparate(gl, GL_FRONT_AND_BACK, p.front);
        };
        c.draws.push_back(d);
        d.label = fmt::format("separate(BACK) then StencilFunc/Op/Mask, {}-facing",
                              backFacing ? "back" : "front");
        d.expected = p.back;
        d.set = [p](const gl::Api& gl) {
            funcSeparate(gl, GL_BACK, p.front);
            setBothFaces(gl, p.back);
        };
        c.draws.push_back(d);
    }
    return c;
}

void resetTwoSide(const gl::Api& gl) {
    gl.ActiveStencilFaceEXT(GL_BACK);
    resetStencilState(gl);
    gl.ActiveStencilFaceEXT(GL_FRONT);
    resetStencilState(gl);
    gl.Disable(GL_STENCIL_TEST_TWO_SIDE_EXT);
}

LatticeCase facesExtCase() {
    LatticeCase c;
    c.reset = resetTwoSide;
    c.source =
        "EXT_stencil_two_side 4.1.5 (ActiveStencilFaceEXT picks the set StencilFunc, "
        "StencilOp and StencilMask update; with STENCIL_TEST_TWO_SIDE_EXT disabled the "
        "front set is always used)";
    for (const FacePair& p : facePairs()) {
        auto set = [p](const gl::Api& gl) {
            gl.Enable(GL_STENCIL_TEST_TWO_SIDE_EXT);
            gl.ActiveStencilFaceEXT(GL_FRONT);
            setBothFaces(gl, p.front);
            gl.ActiveStencilFaceEXT(GL_BACK);
            setBothFaces(gl, p.back);
            gl.ActiveStencilFaceEXT(GL_FRONT);
        };
        addFacing(c, p, "two-side enabled, ActiveStencilFaceEXT(FRONT) then (BACK)", set);
        TileDraw d;
        d.label = fmt::format(
            "the same state with STENCIL_TEST_TWO_SIDE_EXT disabled, "
            "back-facing; front {}",
            describe(p.front));
        d.expected = p.front;
        d.clockwise = true;
        d.set = [set](const gl::Api& gl) {
            set(gl);
            gl.Disable(GL_STENCIL_TEST_TWO_SIDE_EXT);
        };
        c.draws.push_back(d);
    }
    return c;
}

LatticeCase facesAtiCase() {
    LatticeCase c = freshStateCase(
        "ATI_separate_stencil 4.1.4 (StencilFuncSeparateATI: one function per face, ref "
        "and mask shared; StencilOpSeparateATI per face; facing as in 2.13.1)");
    for (FacePair p : facePairs()) {
        // ATI shares the reference, the value mask and the write mask between faces.
        p.back.ref = p.front.ref;
        p.back.valueMask = p.front.valueMask;
        p.back.writeMask = p.front.writeMask;
        addFacing(c, p, "StencilFuncSeparateATI, StencilOpSeparateATI(FRONT) then (BACK)",
                  [p](const gl::Api& gl) {
                      gl.StencilFuncSeparateATI(glFunc(p.front.func), glFunc(p.back.func),
                                                p.front.ref, p.front.valueMask);
                      gl.StencilOpSeparateATI(GL_FRONT, glOp(p.front.sfail), glOp(p.front.dpfail),
                                              glOp(p.front.dppass));
                      gl.StencilOpSeparateATI(GL_BACK, glOp(p.back.sfail), glOp(p.back.dpfail),
                                              glOp(p.back.dppass));
                      gl.StencilMask(p.front.writeMask);
                  });
    }
    return c;
}

struct SemanticsCase {
    const char* name;
    const char* text;
    Requirements (*needs)();
    LatticeCase (*draws)();
    // On OpenGL ES 1.1: what the row needs and the sections its draws rest on there; nullptr for
    // the face rows, whose separate and two-sided state ES 1.1 lacks (es_full_spec_1.1 4.1.5).
    EsNeeds esNeeds = nullptr;
    const char* esSource = nullptr;
    // On OpenGL ES 3 and the core profile (tiles drawn through the GLSL program): what the row
    // needs and its sources, sections in braces (citations.hpp); nullptr for the EXT and ATI rows.
    ShaderNeeds shaderNeeds = nullptr;
    const char* shaderSource = nullptr;

    std::string id() const { return std::string("stencil.semantics.") + name; }
    std::string description() const { return text; }
    Requirements requirements() const { return needs(); }
    std::vector<ClientApi> apis() const {
        return apisOf(esNeeds != nullptr, shaderNeeds != nullptr);
    }
    Requirements requirements(ClientApi api) const {
        return needsOn(api, needs, esNeeds, shaderNeeds);
    }
    LatticeCase latticeOn(ClientApi api) const {
        LatticeCase c = draws();
        if (api == ClientApi::Gles1) c.source = esSource;
        if (shaderOnly(api)) c.source = citedForShaders(api, shaderSource);
        return c;
    }
};

constexpr SemanticsCase kSemanticsCases[] = {
    {"ops", "Each stencil op on each of sfail, dpfail and dppass, over all 256 start values",
     wrapOps, opsCase, esWrapOps,
     "es_full_spec_1.1 4.1.5 (sfail, dpfail and dppass ops; INCR and DECR saturate), 4.1.6, "
     "OES_stencil_wrap (INCR_WRAP, DECR_WRAP wrap modulo 2^s)",
     shaderCore,
     "{stencil} (sfail, dpfail and dppass ops; INCR and DECR saturate; INCR_WRAP, DECR_WRAP wrap "
     "modulo 2^s), {depth}"},
    {"write_masks",
     "Each op on dpfail and dppass under write masks 0x5A, 0x81 (bits above s set) and 0", wrapOps,
     writeMaskCase, esWrapOps,
     "es_full_spec_1.1 4.2.2 (StencilMask: only the bits set in the mask are written), 4.1.5",
     shaderCore, "{masks} (StencilMask: only the bits set in the mask are written), {stencil}"},
    {"funcs", "Each compare function with value masks and references in and out of range", none,
     funcsCase, none,
     "es_full_spec_1.1 4.1.5 (the s low bits of mask AND both ref and the stored value; ref "
     "clamped to [0, 2^s - 1]; LESS passes when ref < stored)",
     shaderCore,
     "{stencil} (the s low bits of mask AND both ref and the stored value; ref clamped to "
     "[0, 2^s - 1]; LESS passes when ref < stored)"},
    {"replace_ref", "REPLACE writes the reference, clamped, unmasked by the value mask", none,
     replaceRefCase, none,
     "es_full_spec_1.1 4.1.5 (REPLACE writes the reference value, clamped to [0, 2^s - 1]; the "
     "value mask does not apply to it)",
     shaderCore,
     "{stencil} (REPLACE writes the reference value, clamped to [0, 2^s - 1]; the value mask "
     "does not apply to it)"},
    {"faces_gl20",
     "StencilFunc/Op/MaskSeparate keep front and back state apart; facing follows FrontFace",
     separateStencil, facesGl20Case, nullptr, nullptr, shaderCore,
     "{stencil} (back-facing polygons use the back set; StencilFuncSeparate, StencilOpSeparate), "
     "{facing} (facing follows FrontFace and the window-space winding of gl_Position), {masks} "
     "(StencilMaskSeparate)"},
    {"faces_ext",
     "EXT_stencil_two_side keeps front and back state apart, and uses front when disabled",
     twoSideExtWithWrap, facesExtCase},
    {"faces_ati", "ATI_separate_stencil keeps front and back functions and ops apart",
     atiSeparateWithWrap, facesAtiCase},
};

}  // namespace

void addSemantics(Registry& r) {
    addRows(r, kSemanticsCases, [](CaseContext& ctx, const SemanticsCase& c) {
        return runLatticeCase(ctx, c.latticeOn(ctx.api()));
    });
}

}  // namespace glassay::cases::stencil
