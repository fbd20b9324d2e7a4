// Faults that imitate stencil driver bugs: each must fail at least one stencil case and no case of
// another feature. Each rewrites what the driver receives the way a driver that mistranslates the
// state into its hardware (or rasterizer) setup would behave; queries are left alone, so the
// shadow-volume cases, not the state queries, are what must catch them.
#include <atomic>

#include "fault_effects.hpp"
#include "fault_registry.hpp"

namespace glassay::fault_injector {

namespace {

// One body for glStencilOp, glStencilOpSeparate and glStencilOpSeparateATI: an op translation
// applied to all three ops.
template <GLenum (*Translate)(GLenum)>
void translated_op(Next<ep::glStencilOp> next, GLenum sfail, GLenum dpfail, GLenum dppass) {
    next(Translate(sfail), Translate(dpfail), Translate(dppass));
}
template <GLenum (*Translate)(GLenum), class E>
void translated_op_separate(Next<E> next, GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass) {
    next(face, Translate(sfail), Translate(dpfail), Translate(dppass));
}

// A bug in the op table: one op programmed as another.
GLenum invert_as_incr(GLenum op) {
    return op == GL_INVERT ? GL_INCR : op;
}
GLenum incr_wrap_saturates(GLenum op) {
    return op == GL_INCR_WRAP ? GL_INCR : op;
}
GLenum decr_wrap_saturates(GLenum op) {
    return op == GL_DECR_WRAP ? GL_DECR : op;
}
GLenum incr_wraps(GLenum op) {
    return op == GL_INCR ? GL_INCR_WRAP : op;
}

// Function-local statics: built on first use, which may come before constructors run.
template <GLenum (*Translate)(GLenum)>
std::span<const Hook> op_hooks() {
    static const Hook hooks[] = {
        hook<ep::glStencilOp>(&translated_op<Translate>),
        hook<ep::glStencilOpSeparate>(&translated_op_separate<Translate, ep::glStencilOpSeparate>),
        hook<ep::glStencilOpSeparateATI>(
            &translated_op_separate<Translate, ep::glStencilOpSeparateATI>),
    };
    return hooks;
}

// The depth-pass op slot programmed with the depth-fail op (a copy-paste in the state packing).
void dppass_from_dpfail(Next<ep::glStencilOp> next, GLenum sfail, GLenum dpfail, GLenum) {
    next(sfail, dpfail, dpfail);
}
template <class E>
void dppass_from_dpfail_separate(Next<E> next, GLenum face, GLenum sfail, GLenum dpfail, GLenum) {
    next(face, sfail, dpfail, dpfail);
}

// The depth-fail op never reaches the hardware: depth-failing fragments keep their stencil.
void dpfail_dropped(Next<ep::glStencilOp> next, GLenum sfail, GLenum, GLenum dppass) {
    next(sfail, GL_KEEP, dppass);
}
template <class E>
void dpfail_dropped_separate(Next<E> next, GLenum face, GLenum sfail, GLenum, GLenum dppass) {
    next(face, sfail, GL_KEEP, dppass);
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

}  // namespace

std::span<const Fault> stencil_faults() {
    static const Hook dppass_hooks[] = {
        hook<ep::glStencilOp>(&dppass_from_dpfail),
        hook<ep::glStencilOpSeparate>(&dppass_from_dpfail_separate<ep::glStencilOpSeparate>),
        hook<ep::glStencilOpSeparateATI>(&dppass_from_dpfail_separate<ep::glStencilOpSeparateATI>),
    };
    static const Hook dpfail_hooks[] = {
        hook<ep::glStencilOp>(&dpfail_dropped),
        hook<ep::glStencilOpSeparate>(&dpfail_dropped_separate<ep::glStencilOpSeparate>),
        hook<ep::glStencilOpSeparateATI>(&dpfail_dropped_separate<ep::glStencilOpSeparateATI>),
    };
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

    static const Fault faults[] = {
        {"stencil-invert-as-incr",
         "stencil op INVERT is programmed as INCR (glStencilOp, glStencilOpSeparate[ATI])",
         op_hooks<&invert_as_incr>()},
        {"stencil-incr-wrap-saturates",
         "INCR_WRAP is programmed as INCR: counts stick at 255 instead of wrapping",
         op_hooks<&incr_wrap_saturates>()},
        {"stencil-decr-wrap-saturates",
         "DECR_WRAP is programmed as DECR: counts stick at 0 instead of wrapping",
         op_hooks<&decr_wrap_saturates>()},
        {"stencil-incr-wraps", "INCR is programmed as INCR_WRAP: 255 + 1 becomes 0",
         op_hooks<&incr_wraps>()},
        {"stencil-dppass-uses-dpfail",
         "the depth-pass op slot receives the depth-fail op (glStencilOp*)", dppass_hooks},
        {"stencil-dpfail-dropped",
         "the depth-fail op is ignored: fragments failing the depth test keep their stencil",
         dpfail_hooks},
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
    };
    return faults;
}

}  // namespace glassay::fault_injector
