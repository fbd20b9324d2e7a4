// Faults that imitate stencil driver bugs: each must fail at least one stencil case and no case of
// another feature. Each rewrites what the driver receives the way a driver that mistranslates the
// state into its hardware (or rasterizer) setup would behave; queries are left alone, so the
// shadow-volume cases, not the state queries, are what must catch them.
#include <atomic>

#include "fault_effects.hpp"
#include "fault_registry.hpp"

namespace glassay::fault_injector {

namespace {

// One body for glStencilOp, glStencilOpSeparate and glStencilOpSeparateATI: a rewrite of the op
// triple (sfail, dpfail, dppass) the way a driver packing them into its hardware state might get
// it wrong.
struct OpState {
    GLenum sfail, dpfail, dppass;
};
template <OpState (*Rewrite)(OpState)>
void rewritten_op(Next<ep::glStencilOp> next, GLenum sfail, GLenum dpfail, GLenum dppass) {
    const OpState o = Rewrite({sfail, dpfail, dppass});
    next(o.sfail, o.dpfail, o.dppass);
}
template <OpState (*Rewrite)(OpState), class E>
void rewritten_op_separate(Next<E> next, GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass) {
    const OpState o = Rewrite({sfail, dpfail, dppass});
    next(face, o.sfail, o.dpfail, o.dppass);
}

// Function-local statics: built on first use, which may come before constructors run.
template <OpState (*Rewrite)(OpState)>
std::span<const Hook> op_hooks() {
    static const Hook hooks[] = {
        hook<ep::glStencilOp>(&rewritten_op<Rewrite>),
        hook<ep::glStencilOpSeparate>(&rewritten_op_separate<Rewrite, ep::glStencilOpSeparate>),
        hook<ep::glStencilOpSeparateATI>(
            &rewritten_op_separate<Rewrite, ep::glStencilOpSeparateATI>),
    };
    return hooks;
}

// A bug in the op table: one op programmed as another, in every slot.
template <GLenum From, GLenum To>
OpState programmed_as(OpState o) {
    auto translate = [](GLenum op) { return op == From ? To : op; };
    return {translate(o.sfail), translate(o.dpfail), translate(o.dppass)};
}

// The depth-pass op slot programmed with the depth-fail op (a copy-paste in the state packing).
OpState dppass_from_dpfail(OpState o) {
    return {o.sfail, o.dpfail, o.dpfail};
}
// The depth-fail op never reaches the hardware: depth-failing fragments keep their stencil.
OpState dpfail_dropped(OpState o) {
    return {o.sfail, GL_KEEP, o.dppass};
}
// The stencil-fail op slot programmed with the depth-fail op.
OpState sfail_from_dpfail(OpState o) {
    return {o.dpfail, o.dpfail, o.dppass};
}

GLenum swapped_face(GLenum face) {
    return face == GL_FRONT ? GL_BACK : face == GL_BACK ? GL_FRONT : face;
}

// Front and back state stored in each other's slots for separate stencil.
template <class E>
void faces_swapped(Next<E> next, GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass) {
    next(swapped_face(face), sfail, dpfail, dppass);
}

// ActiveStencilFaceEXT accepted but never switches the face: every command sets the front.
void active_face_ignored(Next<ep::glActiveStencilFaceEXT>, GLenum) {}

// The face two-sided stencil uses comes from the raw window winding, not from FrontFace: under
// FrontFace(CW) the front ops are applied to back-facing polygons and vice versa.
std::atomic<GLenum>& front_face_mode() {
    static std::atomic<GLenum> mode{GL_CCW};
    return mode;
}
void remember_front_face(Next<ep::glFrontFace> next, GLenum mode) {
    front_face_mode().store(mode);
    next(mode);
}
void faces_by_raw_winding(Next<ep::glStencilOpSeparate> next, GLenum face, GLenum sfail,
                          GLenum dpfail, GLenum dppass) {
    next(front_face_mode().load() == GL_CW ? swapped_face(face) : face, sfail, dpfail, dppass);
}

// The stencil write mask is not applied to drawn fragments or clears: every bit is written.
void write_mask_ignored(Next<ep::glStencilMask> next, GLuint) {
    next(0xFFFFFFFFu);
}

// One body for glStencilFunc, glStencilFuncSeparate and glStencilFuncSeparateATI: a rewrite of
// (func, ref, mask) the way a driver packing them into its hardware state might get it wrong.
struct FuncState {
    GLenum func;
    GLint ref;
    GLuint mask;
};
template <FuncState (*Rewrite)(FuncState)>
void rewritten_func(Next<ep::glStencilFunc> next, GLenum func, GLint ref, GLuint mask) {
    const FuncState f = Rewrite({func, ref, mask});
    next(f.func, f.ref, f.mask);
}
template <FuncState (*Rewrite)(FuncState)>
void rewritten_func_separate(Next<ep::glStencilFuncSeparate> next, GLenum face, GLenum func,
                             GLint ref, GLuint mask) {
    const FuncState f = Rewrite({func, ref, mask});
    next(face, f.func, f.ref, f.mask);
}
template <FuncState (*Rewrite)(FuncState)>
void rewritten_func_ati(Next<ep::glStencilFuncSeparateATI> next, GLenum frontfunc, GLenum backfunc,
                        GLint ref, GLuint mask) {
    const FuncState f = Rewrite({frontfunc, ref, mask});
    const FuncState b = Rewrite({backfunc, ref, mask});
    next(f.func, b.func, f.ref, f.mask);
}
template <FuncState (*Rewrite)(FuncState)>
std::span<const Hook> func_hooks() {
    static const Hook hooks[] = {
        hook<ep::glStencilFunc>(&rewritten_func<Rewrite>),
        hook<ep::glStencilFuncSeparate>(&rewritten_func_separate<Rewrite>),
        hook<ep::glStencilFuncSeparateATI>(&rewritten_func_ati<Rewrite>),
    };
    return hooks;
}

// The value mask never reaches the comparator: all bits are compared.
FuncState value_mask_ignored(FuncState f) {
    return {f.func, f.ref, 0xFFFFFFFFu};
}
// The reference goes into an 8-bit register unclamped: 300 becomes 44, -5 becomes 251.
FuncState ref_low_bits(FuncState f) {
    return {f.func, static_cast<GLint>(static_cast<GLuint>(f.ref) & 0xFFu), f.mask};
}
// The reference is stored pre-masked with the value mask: comparisons are unchanged, but REPLACE
// writes ref & mask.
FuncState ref_premasked(FuncState f) {
    return {f.func, static_cast<GLint>(static_cast<GLuint>(f.ref) & f.mask), f.mask};
}
// No validation of the function: an unknown token is programmed as ALWAYS, without an error.
bool valid_func(GLenum f) {
    return f >= GL_NEVER && f <= GL_ALWAYS;
}
FuncState bad_func_accepted(FuncState f) {
    return {valid_func(f.func) ? f.func : static_cast<GLenum>(GL_ALWAYS), f.ref, f.mask};
}
// An off-by-one in the function table: LESS compares as LEQUAL.
FuncState less_as_lequal(FuncState f) {
    return {f.func == GL_LESS ? static_cast<GLenum>(GL_LEQUAL) : f.func, f.ref, f.mask};
}

// INVERT takes a fast path that writes every bit: while any StencilOp slot holds INVERT, the write
// mask programmed is all ones.
struct InvertMaskState {
    std::atomic<GLuint> mask{0xFFFFFFFFu};
    std::atomic<bool> invert{false};
};
InvertMaskState& invert_mask_state() {
    static InvertMaskState s;
    return s;
}
GLuint effective_mask() {
    return invert_mask_state().invert.load() ? 0xFFFFFFFFu : invert_mask_state().mask.load();
}
void invert_op_unmasked(Next<ep::glStencilOp> next, GLenum sfail, GLenum dpfail, GLenum dppass) {
    next(sfail, dpfail, dppass);
    invert_mask_state().invert.store(sfail == GL_INVERT || dpfail == GL_INVERT ||
                                     dppass == GL_INVERT);
    if (auto mask = next.real<ep::glStencilMask>()) mask(effective_mask());
}
void invert_mask_unmasked(Next<ep::glStencilMask> next, GLuint mask) {
    invert_mask_state().mask.store(mask);
    next(effective_mask());
}

// Separate back-face state written to both sets: the front set ends up with the back state.
GLenum back_to_both(GLenum face) {
    return face == GL_BACK ? static_cast<GLenum>(GL_FRONT_AND_BACK) : face;
}
void back_op_to_both(Next<ep::glStencilOpSeparate> next, GLenum face, GLenum sfail, GLenum dpfail,
                     GLenum dppass) {
    next(back_to_both(face), sfail, dpfail, dppass);
}
void back_func_to_both(Next<ep::glStencilFuncSeparate> next, GLenum face, GLenum func, GLint ref,
                       GLuint mask) {
    next(back_to_both(face), func, ref, mask);
}
void back_mask_to_both(Next<ep::glStencilMaskSeparate> next, GLenum face, GLuint mask) {
    next(back_to_both(face), mask);
}

// The shader pipeline inverts the window-space winding (a y-flip of gl_Position for rendering into
// framebuffer objects without the matching flip of the facing rule): while a program is in use,
// the FrontFace the application set is programmed reversed. Fixed-function draws, which bind no
// program, are unaffected, so only the shader APIs' cases can show it.
struct ProgramWinding {
    std::atomic<GLenum> mode{GL_CCW};
    std::atomic<bool> program{false};
};
ProgramWinding& program_winding() {
    static ProgramWinding w;
    return w;
}
GLenum programmed_front_face() {
    const GLenum mode = program_winding().mode.load();
    if (!program_winding().program.load()) return mode;
    return mode == GL_CW ? static_cast<GLenum>(GL_CCW) : static_cast<GLenum>(GL_CW);
}
void program_front_face(Next<ep::glFrontFace> next, GLenum mode) {
    program_winding().mode.store(mode);
    next(programmed_front_face());
}
void program_use(Next<ep::glUseProgram> next, GLuint program) {
    next(program);
    program_winding().program.store(program != 0);
    if (auto frontFace = next.real<ep::glFrontFace>()) frontFace(programmed_front_face());
}

std::span<const Hook> program_winding_hooks() {
    static const Hook hooks[] = {
        hook<ep::glFrontFace>(&program_front_face),
        hook<ep::glUseProgram>(&program_use),
    };
    return hooks;
}

// Disabling two-sided stencil is dropped: back-facing polygons keep using the back set.
void two_side_disable_dropped(Next<ep::glDisable> next, GLenum cap) {
    if (cap != GL_STENCIL_TEST_TWO_SIDE_EXT) next(cap);
}

// A stencil clear under a write mask other than all ones writes 0, not the clear value, into the
// bits the mask enables (zink on lavapipe does this, Mesa 25.0.7): full-mask clears, and masks
// that only clear bits, come out right.
void masked_clear_zeroes(Next<ep::glClear> next, GLbitfield mask) {
    const auto getInteger = next.real<ep::glGetIntegerv>();
    const auto clearStencil = next.real<ep::glClearStencil>();
    GLint writeMask = 0xFF, value = 0;
    if ((mask & GL_STENCIL_BUFFER_BIT) && getInteger && clearStencil)
        getInteger(GL_STENCIL_WRITEMASK, &writeMask);
    if ((writeMask & 0xFF) == 0xFF) return next(mask);
    getInteger(GL_STENCIL_CLEAR_VALUE, &value);
    clearStencil(0);
    next(mask);
    clearStencil(value);
}

}  // namespace

std::span<const Fault> stencil_faults() {
    static const Hook swap_hooks[] = {
        hook<ep::glStencilOpSeparate>(&faces_swapped<ep::glStencilOpSeparate>),
        hook<ep::glStencilOpSeparateATI>(&faces_swapped<ep::glStencilOpSeparateATI>),
    };
    static const Hook active_hooks[] = {hook<ep::glActiveStencilFaceEXT>(&active_face_ignored)};
    static const Hook winding_hooks[] = {
        hook<ep::glFrontFace>(&remember_front_face),
        hook<ep::glStencilOpSeparate>(&faces_by_raw_winding),
    };
    static const Hook mask_hooks[] = {hook<ep::glStencilMask>(&write_mask_ignored)};

    static const Hook invert_mask_hooks[] = {
        hook<ep::glStencilOp>(&invert_op_unmasked),
        hook<ep::glStencilMask>(&invert_mask_unmasked),
    };
    static const Hook back_to_both_hooks[] = {
        hook<ep::glStencilOpSeparate>(&back_op_to_both),
        hook<ep::glStencilFuncSeparate>(&back_func_to_both),
        hook<ep::glStencilMaskSeparate>(&back_mask_to_both),
    };
    static const Hook two_side_hooks[] = {hook<ep::glDisable>(&two_side_disable_dropped)};
    static const Hook masked_clear_hooks[] = {hook<ep::glClear>(&masked_clear_zeroes)};

    static const Fault faults[] = {
        {"stencil-invert-as-incr",
         "stencil op INVERT is programmed as INCR (glStencilOp, glStencilOpSeparate[ATI])",
         op_hooks<&programmed_as<GL_INVERT, GL_INCR>>()},
        {"stencil-incr-wrap-saturates",
         "INCR_WRAP is programmed as INCR: counts stick at 255 instead of wrapping",
         op_hooks<&programmed_as<GL_INCR_WRAP, GL_INCR>>()},
        {"stencil-decr-wrap-saturates",
         "DECR_WRAP is programmed as DECR: counts stick at 0 instead of wrapping",
         op_hooks<&programmed_as<GL_DECR_WRAP, GL_DECR>>()},
        {"stencil-incr-wraps", "INCR is programmed as INCR_WRAP: 255 + 1 becomes 0",
         op_hooks<&programmed_as<GL_INCR, GL_INCR_WRAP>>()},
        {"stencil-dppass-uses-dpfail",
         "the depth-pass op slot receives the depth-fail op (glStencilOp*)",
         op_hooks<&dppass_from_dpfail>()},
        {"stencil-dpfail-dropped",
         "the depth-fail op is ignored: fragments failing the depth test keep their stencil",
         op_hooks<&dpfail_dropped>()},
        {"stencil-separate-faces-swapped",
         "glStencilOpSeparate[ATI] stores front-face ops for back faces and back for front",
         swap_hooks},
        {"stencil-active-face-ignored",
         "glActiveStencilFaceEXT is a no-op: EXT_stencil_two_side state always goes to the front",
         active_hooks},
        {"stencil-two-side-ignores-front-face",
         "separate stencil picks the face from counter-clockwise winding, ignoring FrontFace(CW)",
         winding_hooks},
        {"stencil-write-mask-ignored", "glStencilMask is ignored: every stencil bit is written",
         mask_hooks},
        {"stencil-decr-wraps", "DECR is programmed as DECR_WRAP: 0 - 1 becomes 255",
         op_hooks<&programmed_as<GL_DECR, GL_DECR_WRAP>>()},
        {"stencil-zero-keeps", "stencil op ZERO is programmed as KEEP",
         op_hooks<&programmed_as<GL_ZERO, GL_KEEP>>()},
        {"stencil-sfail-uses-dpfail",
         "the stencil-fail op slot receives the depth-fail op (glStencilOp*)",
         op_hooks<&sfail_from_dpfail>()},
        {"stencil-value-mask-ignored",
         "the StencilFunc value mask is dropped: all stencil bits are compared",
         func_hooks<&value_mask_ignored>()},
        {"stencil-ref-not-clamped",
         "the stencil reference keeps its low 8 bits instead of being clamped to [0, 255]",
         func_hooks<&ref_low_bits>()},
        {"stencil-replace-uses-masked-ref",
         "the reference is stored ANDed with the value mask: REPLACE writes ref & mask",
         func_hooks<&ref_premasked>()},
        {"stencil-less-as-lequal", "stencil function LESS compares as LEQUAL",
         func_hooks<&less_as_lequal>()},
        {"stencil-bad-func-accepted",
         "glStencilFunc* take an unknown function as ALWAYS instead of giving INVALID_ENUM",
         func_hooks<&bad_func_accepted>()},
        {"stencil-invert-ignores-write-mask",
         "while an op is INVERT the stencil write mask is programmed as all ones",
         invert_mask_hooks},
        {"stencil-back-state-to-both-faces",
         "glStencil{Op,Func,Mask}Separate(BACK) also overwrite the front state",
         back_to_both_hooks},
        {"stencil-two-side-disable-ignored",
         "glDisable(STENCIL_TEST_TWO_SIDE_EXT) is dropped: back faces keep the back state",
         two_side_hooks},
        {"stencil-masked-clear-zeroes",
         "a stencil clear under a partial write mask writes 0 into the bits the mask enables",
         masked_clear_hooks},
        {"stencil-program-winding-reversed",
         "while a GLSL program is in use, FrontFace is programmed reversed (facing from a "
         "y-flipped gl_Position)",
         program_winding_hooks()},
    };
    return faults;
}

}  // namespace glassay::fault_injector
