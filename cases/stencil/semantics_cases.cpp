// The stencil test and ops underneath every shadow-volume technique, one draw per state over a
// lattice of every starting value (glspec21 4.1.5 stencil test, 4.1.6 depth test, 4.2.2 write
// mask, 2.14.1 and 3.5.1 facing; EXT_stencil_wrap; EXT_stencil_two_side; ATI_separate_stencil).
#include <fmt/format.h>

#include "cases/stencil/lattice_case.hpp"
#include "cases/stencil/lattice_draw.hpp"
#include "cases/stencil/volume_cases.hpp"

namespace glassay::cases {

namespace {

namespace rs = reference::stencil;
using rs::FaceState;
using rs::Func;
using rs::Op;
using stencil::LatticeCase;
using stencil::TileDraw;

const std::vector<Requirement> kWrap = {{{1, 4}, {}}, {{1, 0}, {"GL_EXT_stencil_wrap"}}};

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
    c.reset = stencil::resetStencilState;
    c.source = source;
    return c;
}

// NEVER sends every fragment down sfail; ALWAYS sends each down dpfail or dppass by its depth.
LatticeCase opsCase() {
    LatticeCase c = freshStateCase(
        "glspec21 4.1.5 (sfail, dpfail and dppass ops; INCR and DECR saturate), "
        "4.1.6, EXT_stencil_wrap (INCR_WRAP, DECR_WRAP wrap modulo 2^s)");
    for (int k = 0; k < 8; ++k) {
        c.draws.push_back(stencil::plainDraw(cycled(k, Func::Never)));
        c.draws.push_back(stencil::plainDraw(cycled(k, Func::Always)));
    }
    return c;
}

// Every op on dpfail and on dppass under a write mask: draw k has dpfail op k and dppass op k + 1,
// the masks alternating between 0x5A and 0x81 (given with bits above s, which are ignored); one
// NEVER draw with INVERT on sfail.
LatticeCase writeMaskCase() {
    LatticeCase c = freshStateCase(
        "glspec21 4.2.2 (StencilMask: only the bits set in the mask are written), 4.1.5");
    for (int k = 0; k < 8; ++k) {
        FaceState s;
        s.ref = 0xC3;
        s.sfail = Op::Keep;
        s.dpfail = rs::kAllOps[k];
        s.dppass = rs::kAllOps[(k + 1) % 8];
        s.writeMask = k % 2 ? 0xFFFFFF81u : 0x5Au;
        c.draws.push_back(stencil::plainDraw(s));
    }
    FaceState never;
    never.func = Func::Never;
    never.sfail = Op::Invert;
    never.writeMask = 0x5A;
    c.draws.push_back(stencil::plainDraw(never));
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
        for (const RefMask& rm : kRefs) {
            FaceState s;
            s.func = f;
            s.ref = rm.ref;
            s.valueMask = rm.mask;
            // INVERT never equals KEEP, so the stored value tells pass from fail on every value.
            s.sfail = Op::Invert;
            c.draws.push_back(stencil::plainDraw(s));
        }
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
        TileDraw d = stencil::plainDraw(s);
        d.replaceChoice = rs::clampedRef(ref) != ref;
        c.draws.push_back(d);
    }
    FaceState masked;
    masked.ref = 0x5A;
    masked.valueMask = 0x0F;
    masked.sfail = masked.dpfail = masked.dppass = Op::Replace;
    c.draws.push_back(stencil::plainDraw(masked));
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
    gl.StencilFuncSeparate(face, stencil::glFunc(s.func), s.ref, s.valueMask);
    gl.StencilOpSeparate(face, stencil::glOp(s.sfail), stencil::glOp(s.dpfail),
                         stencil::glOp(s.dppass));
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
                                  stencil::describe(p.front), stencil::describe(p.back));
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
            stencil::setBothFaces(gl, p.back);
        };
        c.draws.push_back(d);
    }
    return c;
}

void resetTwoSide(const gl::Api& gl) {
    gl.ActiveStencilFaceEXT(GL_BACK);
    stencil::resetStencilState(gl);
    gl.ActiveStencilFaceEXT(GL_FRONT);
    stencil::resetStencilState(gl);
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
            stencil::setBothFaces(gl, p.front);
            gl.ActiveStencilFaceEXT(GL_BACK);
            stencil::setBothFaces(gl, p.back);
            gl.ActiveStencilFaceEXT(GL_FRONT);
        };
        addFacing(c, p, "two-side enabled, ActiveStencilFaceEXT(FRONT) then (BACK)", set);
        TileDraw d;
        d.label = fmt::format(
            "the same state with STENCIL_TEST_TWO_SIDE_EXT disabled, "
            "back-facing; front {}",
            stencil::describe(p.front));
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
                      gl.StencilFuncSeparateATI(stencil::glFunc(p.front.func),
                                                stencil::glFunc(p.back.func), p.front.ref,
                                                p.front.valueMask);
                      gl.StencilOpSeparateATI(GL_FRONT, stencil::glOp(p.front.sfail),
                                              stencil::glOp(p.front.dpfail),
                                              stencil::glOp(p.front.dppass));
                      gl.StencilOpSeparateATI(GL_BACK, stencil::glOp(p.back.sfail),
                                              stencil::glOp(p.back.dpfail),
                                              stencil::glOp(p.back.dppass));
                      gl.StencilMask(p.front.writeMask);
                  });
    }
    return c;
}

void add(Registry& r, const char* id, const char* description, std::vector<Requirement> req,
         LatticeCase c) {
    r.add({id, description, std::move(req)},
          [c = std::move(c)](CaseContext& ctx) { return stencil::runLatticeCase(ctx, c); });
}

}  // namespace

void addStencilSemantics(Registry& r) {
    add(r, "stencil.semantics.ops",
        "Each stencil op on each of sfail, dpfail and dppass, over all 256 start values", kWrap,
        opsCase());
    {
        LatticeCase c = writeMaskCase();
        FaceState none;
        none.sfail = none.dpfail = none.dppass = Op::Invert;
        none.writeMask = 0;  // nothing written
        c.draws.push_back(stencil::plainDraw(none));
        add(r, "stencil.semantics.write_masks",
            "Each op on dpfail and dppass under write masks 0x5A, 0x81 (bits above s set) and 0",
            kWrap, c);
    }
    add(r, "stencil.semantics.funcs",
        "Each compare function with value masks and references in and out of range", {},
        funcsCase());
    add(r, "stencil.semantics.replace_ref",
        "REPLACE writes the reference, clamped, unmasked by the value mask", {}, replaceRefCase());
    add(r, "stencil.semantics.faces_gl20",
        "StencilFunc/Op/MaskSeparate keep front and back state apart; facing follows FrontFace",
        {{{2, 0}, {}}}, facesGl20Case());
    add(r, "stencil.semantics.faces_ext",
        "EXT_stencil_two_side keeps front and back state apart, and uses front when disabled",
        {{{1, 4}, {"GL_EXT_stencil_two_side"}},
         {{1, 0}, {"GL_EXT_stencil_two_side", "GL_EXT_stencil_wrap"}}},
        facesExtCase());
    add(r, "stencil.semantics.faces_ati",
        "ATI_separate_stencil keeps front and back functions and ops apart",
        {{{1, 4}, {"GL_ATI_separate_stencil"}},
         {{1, 0}, {"GL_ATI_separate_stencil", "GL_EXT_stencil_wrap"}}},
        facesAtiCase());
}

}  // namespace glassay::cases
