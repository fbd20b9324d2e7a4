// Faults that imitate aniso driver bugs: each must fail at least one aniso case and no case of
// another feature. Each is written the way the bug would sit in a driver: in the state a
// TexParameter/SamplerParameter call stores, in the reported limit, or in the level and filter
// state the sampler derives once anisotropy is on.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <type_traits>

#include "fault_effects.hpp"
#include "fault_registry.hpp"

namespace glassay::fault_injector {

namespace {

constexpr GLenum kAniso = GL_TEXTURE_MAX_ANISOTROPY_EXT;

// The bound texture's anisotropy, read from the driver itself (as its sampler code would).
template <class E>
bool anisotropic(const Next<E>& next, GLenum target) {
    GLfloat v = 1;
    if (auto get = next.template real<ep::glGetTexParameterfv>()) get(target, kAniso, &v);
    return v > 1.0f;
}

// ---- the reported maximum ------------------------------------------------------------------

void max_reported_as_one(Next<ep::glGetFloatv> next, GLenum pname, GLfloat* data) {
    next(pname, data);
    if (pname == GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT && data) *data = 1.0f;
}

// ---- the stored degree -----------------------------------------------------------------------

// The degree kept in an integer field: 1.75 is stored as 1.
template <class E, class Object>
void truncate_scalar(Next<E> next, Object object, GLenum pname, GLfloat v) {
    next(object, pname, pname == kAniso && v >= 1.0f ? std::floor(v) : v);
}
template <class E, class Object>
void truncate_vector(Next<E> next, Object object, GLenum pname, const GLfloat* v) {
    if (pname != kAniso || !v || *v < 1.0f) return next(object, pname, v);
    const GLfloat t = std::floor(*v);
    next(object, pname, &t);
}

// Sampler objects accept TEXTURE_MAX_ANISOTROPY without error and drop it.
template <class E, class Value>
void sampler_drops(Next<E> next, GLuint sampler, GLenum pname, Value v) {
    if (pname != kAniso) next(sampler, pname, v);
}

// Sampler objects store TEXTURE_MAX_ANISOTROPY and read it back, but their draws filter at the
// texture's own degree: the state query is right, only an image shows the bug (the driver's
// translation of sampler state to hardware forgets the field). Imitated by keeping the value in
// the injector, where the queries find it, and not passing it on. Each new sampler starts over.
std::map<GLuint, GLfloat>& storedDegrees() {
    static std::map<GLuint, GLfloat> degrees;
    return degrees;
}
template <class E, class Value>
void sampler_keeps_scalar(Next<E> next, GLuint sampler, GLenum pname, Value v) {
    if (pname != kAniso || v < Value(1)) return next(sampler, pname, v);
    storedDegrees()[sampler] = static_cast<GLfloat>(v);
}
template <class E, class Value>
void sampler_keeps_vector(Next<E> next, GLuint sampler, GLenum pname, const Value* v) {
    if (pname != kAniso || !v || *v < Value(1)) return next(sampler, pname, v);
    storedDegrees()[sampler] = static_cast<GLfloat>(*v);
}
void sampler_gen_fresh(Next<ep::glGenSamplers> next, GLsizei count, GLuint* samplers) {
    next(count, samplers);
    for (GLsizei i = 0; samplers && i < count; ++i) storedDegrees().erase(samplers[i]);
}
template <class E, class Value>
void sampler_reads_kept(Next<E> next, GLuint sampler, GLenum pname, Value* v) {
    next(sampler, pname, v);
    const auto kept = storedDegrees().find(sampler);
    if (pname != kAniso || !v || kept == storedDegrees().end()) return;
    *v = std::is_integral_v<Value> ? static_cast<Value>(std::lround(kept->second))
                                   : static_cast<Value>(kept->second);
}

// Values below 1.0 silently clamped to 1.0 instead of INVALID_VALUE.
template <class E, class Object, class T>
void accept_below_one_scalar(Next<E> next, Object object, GLenum pname, T v) {
    next(object, pname, pname == kAniso && v < T(1) ? T(1) : v);
}
template <class E, class Object, class T>
void accept_below_one_vector(Next<E> next, Object object, GLenum pname, const T* v) {
    if (pname != kAniso || !v || !(*v < T(1))) return next(object, pname, v);
    const T one = T(1);
    next(object, pname, &one);
}

// Any explicit setting of the parameter turns the anisotropic path on, even at 1.0: the driver
// tests "was set" where it should test "is above 1".
template <class E, class Object>
void one_enables_scalar(Next<E> next, Object object, GLenum pname, GLfloat v) {
    next(object, pname, pname == kAniso && v == 1.0f ? 16.0f : v);
}
template <class E, class Object>
void one_enables_vector(Next<E> next, Object object, GLenum pname, const GLfloat* v) {
    if (pname != kAniso || !v || *v != 1.0f) return next(object, pname, v);
    const GLfloat sixteen = 16.0f;
    next(object, pname, &sixteen);
}

// ---- levels and filters once anisotropy is on ------------------------------------------------

// The anisotropic sampler starts one level below TEXTURE_BASE_LEVEL.
void base_level_minus_one(Next<ep::glTexParameteri> next, GLenum target, GLenum pname, GLint v) {
    if (pname == GL_TEXTURE_BASE_LEVEL && v > 0 && anisotropic(next, target)) --v;
    next(target, pname, v);
}

// The anisotropic sampler's level clamp is one past TEXTURE_MAX_LEVEL.
void max_level_plus_one(Next<ep::glTexParameteri> next, GLenum target, GLenum pname, GLint v) {
    if (pname == GL_TEXTURE_MAX_LEVEL && v < 1000 && anisotropic(next, target)) ++v;
    next(target, pname, v);
}

// The anisotropic path always walks the mip chain, even under LINEAR or NEAREST.
void mipmaps_without_mipmap_filter(Next<ep::glTexParameteri> next, GLenum target, GLenum pname,
                                   GLint v) {
    if (pname == GL_TEXTURE_MIN_FILTER && (v == GL_LINEAR || v == GL_NEAREST) &&
        anisotropic(next, target))
        v = GL_LINEAR_MIPMAP_LINEAR;
    next(target, pname, v);
}

// The anisotropic path forgets the level of detail: once the degree is above 1 the texture
// goes to a path that takes one bilinear tap from the base level, however far the footprint is
// minified (the bug that makes a tilted plane sparkle). Imitated by storing degree 1 and
// switching the minification filter to LINEAR when the degree goes above 1. (Clamping MAX_LOD
// to 0 would not show on Mesa: its anisotropic path integrates the whole footprint on the base
// level when told to stay there.)
template <class E>
void aniso_samples_base_only(Next<E> next, GLenum target, GLenum pname, const GLfloat* v) {
    if (pname != kAniso || !v || !(*v > 1.0f)) return next(target, pname, v);
    const GLfloat one = 1.0f;
    next(target, pname, &one);
    if (auto seti = next.template real<ep::glTexParameteri>())
        seti(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
}
void aniso_samples_base_only_f(Next<ep::glTexParameterf> next, GLenum target, GLenum pname,
                               GLfloat v) {
    if (pname != kAniso || !(v > 1.0f)) return next(target, pname, v);
    next(target, pname, 1.0f);
    if (auto seti = next.real<ep::glTexParameteri>())
        seti(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
}

// The sampler's degree field holds 2 at most: every level above 2 filters as 2, while the
// reported maximum stays what it was.
template <class E, class Object>
void clamp_to_two_scalar(Next<E> next, Object object, GLenum pname, GLfloat v) {
    next(object, pname, pname == kAniso ? std::min(v, 2.0f) : v);
}
template <class E, class Object>
void clamp_to_two_vector(Next<E> next, Object object, GLenum pname, const GLfloat* v) {
    if (pname != kAniso || !v) return next(object, pname, v);
    const GLfloat t = std::min(*v, 2.0f);
    next(object, pname, &t);
}

// ---- the fixed-point forms of OpenGL ES 1.1 ----------------------------------------------------

// TexParameterx{,v} carry the degree as 16.16 (es_full_spec_1.1 2.3, table C.1): the faults above
// that change the stored degree change it the same way there, in 16.16, so that the same driver
// bug shows whichever form an application calls.
constexpr GLfixed kFixedOne = 0x10000;

// What each fault makes of a 16.16 degree `v` (pname TEXTURE_MAX_ANISOTROPY).
enum class FixedFault { Truncate, AcceptBelowOne, OneEnables, ClampToTwo };
GLfixed faultyFixed(FixedFault f, GLfixed v) {
    switch (f) {
        case FixedFault::Truncate:
            return v >= kFixedOne ? v & ~(kFixedOne - 1) : v;
        case FixedFault::AcceptBelowOne:
            return v < kFixedOne ? kFixedOne : v;
        case FixedFault::OneEnables:
            return v == kFixedOne ? 16 * kFixedOne : v;
        case FixedFault::ClampToTwo:
            return std::min(v, 2 * kFixedOne);
    }
    return v;
}
template <FixedFault F>
void fixed_scalar(Next<ep::glTexParameterx> next, GLenum target, GLenum pname, GLfixed v) {
    next(target, pname, pname == kAniso ? faultyFixed(F, v) : v);
}
template <FixedFault F>
void fixed_vector(Next<ep::glTexParameterxv> next, GLenum target, GLenum pname, const GLfixed* v) {
    if (pname != kAniso || !v) return next(target, pname, v);
    const GLfixed t = faultyFixed(F, *v);
    next(target, pname, &t);
}

// aniso-samples-base-level-only through TexParameterx{,v}.
void aniso_samples_base_only_x(Next<ep::glTexParameterx> next, GLenum target, GLenum pname,
                               GLfixed v) {
    if (pname != kAniso || v <= kFixedOne) return next(target, pname, v);
    next(target, pname, kFixedOne);
    if (auto seti = next.real<ep::glTexParameteri>())
        seti(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
}
void aniso_samples_base_only_xv(Next<ep::glTexParameterxv> next, GLenum target, GLenum pname,
                                const GLfixed* v) {
    if (pname != kAniso || !v || *v <= kFixedOne) return next(target, pname, v);
    next(target, pname, &kFixedOne);
    if (auto seti = next.real<ep::glTexParameteri>())
        seti(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
}

// aniso-max-reported-as-one through GetFixedv.
void max_reported_as_one_x(Next<ep::glGetFixedv> next, GLenum pname, GLfixed* data) {
    next(pname, data);
    if (pname == GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT && data) *data = kFixedOne;
}

// ---- the isotropic baselines -------------------------------------------------------------------

// LINEAR_MIPMAP_LINEAR on 2D textures samples only the nearer level (no blend between levels).
void trilinear_as_nearest_level(Next<ep::glTexParameteri> next, GLenum target, GLenum pname,
                                GLint v) {
    if (target == GL_TEXTURE_2D && pname == GL_TEXTURE_MIN_FILTER && v == GL_LINEAR_MIPMAP_LINEAR)
        v = GL_LINEAR_MIPMAP_NEAREST;
    next(target, pname, v);
}

// Whether the context the call went to is OpenGL ES ("OpenGL ES-CM 1.1 ...", es_full_spec_1.1
// 6.1.5).
template <class E>
bool onEs(const Next<E>& next) {
    auto getString = next.template real<ep::glGetString>();
    const auto* version =
        getString ? reinterpret_cast<const char*>(getString(GL_VERSION)) : nullptr;
    return version && std::strncmp(version, "OpenGL ES", 9) == 0;
}

// The level of detail of mipmapped 2D textures comes out one level too coarse (as a driver
// that takes the size of level 1 for the base level's): imitated by a LOD bias of 1. ES 1.1 has
// no per-texture bias; there it is the texture unit's (EXT_texture_lod_bias, TexEnv of
// TEXTURE_FILTER_CONTROL), set and cleared by the same MIN_FILTER calls.
void lod_one_level_coarse(Next<ep::glTexParameteri> next, GLenum target, GLenum pname, GLint v) {
    next(target, pname, v);
    if (target != GL_TEXTURE_2D || pname != GL_TEXTURE_MIN_FILTER) return;
    const bool mip = v == GL_LINEAR_MIPMAP_LINEAR || v == GL_LINEAR_MIPMAP_NEAREST ||
                     v == GL_NEAREST_MIPMAP_LINEAR || v == GL_NEAREST_MIPMAP_NEAREST;
    if (onEs(next)) {
        if (auto setEnv = next.real<ep::glTexEnvf>())
            setEnv(GL_TEXTURE_FILTER_CONTROL_EXT, GL_TEXTURE_LOD_BIAS_EXT, mip ? 1.0f : 0.0f);
    } else if (auto setf = next.real<ep::glTexParameterf>()) {
        setf(target, GL_TEXTURE_LOD_BIAS, mip ? 1.0f : 0.0f);
    }
}

}  // namespace

std::span<const Fault> aniso_faults() {
    using enum FixedFault;
    static const Hook max_hooks[] = {hook<ep::glGetFloatv>(&max_reported_as_one),
                                     hook<ep::glGetFixedv>(&max_reported_as_one_x)};
    static const Hook truncate_hooks[] = {
        hook<ep::glTexParameterf>(&truncate_scalar<ep::glTexParameterf, GLenum>),
        hook<ep::glTexParameterfv>(&truncate_vector<ep::glTexParameterfv, GLenum>),
        hook<ep::glSamplerParameterf>(&truncate_scalar<ep::glSamplerParameterf, GLuint>),
        hook<ep::glSamplerParameterfv>(&truncate_vector<ep::glSamplerParameterfv, GLuint>),
        hook<ep::glTexParameterx>(&fixed_scalar<Truncate>),
        hook<ep::glTexParameterxv>(&fixed_vector<Truncate>),
    };
    static const Hook sampler_hooks[] = {
        hook<ep::glSamplerParameterf>(&sampler_drops<ep::glSamplerParameterf, GLfloat>),
        hook<ep::glSamplerParameteri>(&sampler_drops<ep::glSamplerParameteri, GLint>),
        hook<ep::glSamplerParameterfv>(&sampler_drops<ep::glSamplerParameterfv, const GLfloat*>),
        hook<ep::glSamplerParameteriv>(&sampler_drops<ep::glSamplerParameteriv, const GLint*>),
    };
    static const Hook not_applied_hooks[] = {
        hook<ep::glSamplerParameterf>(&sampler_keeps_scalar<ep::glSamplerParameterf, GLfloat>),
        hook<ep::glSamplerParameteri>(&sampler_keeps_scalar<ep::glSamplerParameteri, GLint>),
        hook<ep::glSamplerParameterfv>(&sampler_keeps_vector<ep::glSamplerParameterfv, GLfloat>),
        hook<ep::glSamplerParameteriv>(&sampler_keeps_vector<ep::glSamplerParameteriv, GLint>),
        hook<ep::glGenSamplers>(&sampler_gen_fresh),
        hook<ep::glGetSamplerParameterfv>(
            &sampler_reads_kept<ep::glGetSamplerParameterfv, GLfloat>),
        hook<ep::glGetSamplerParameteriv>(&sampler_reads_kept<ep::glGetSamplerParameteriv, GLint>),
    };
    static const Hook below_one_hooks[] = {
        hook<ep::glTexParameterf>(&accept_below_one_scalar<ep::glTexParameterf, GLenum, GLfloat>),
        hook<ep::glTexParameteri>(&accept_below_one_scalar<ep::glTexParameteri, GLenum, GLint>),
        hook<ep::glTexParameterfv>(&accept_below_one_vector<ep::glTexParameterfv, GLenum, GLfloat>),
        hook<ep::glTexParameteriv>(&accept_below_one_vector<ep::glTexParameteriv, GLenum, GLint>),
        hook<ep::glSamplerParameterf>(
            &accept_below_one_scalar<ep::glSamplerParameterf, GLuint, GLfloat>),
        hook<ep::glSamplerParameteri>(
            &accept_below_one_scalar<ep::glSamplerParameteri, GLuint, GLint>),
        hook<ep::glSamplerParameterfv>(
            &accept_below_one_vector<ep::glSamplerParameterfv, GLuint, GLfloat>),
        hook<ep::glSamplerParameteriv>(
            &accept_below_one_vector<ep::glSamplerParameteriv, GLuint, GLint>),
        hook<ep::glTexParameterx>(&fixed_scalar<AcceptBelowOne>),
        hook<ep::glTexParameterxv>(&fixed_vector<AcceptBelowOne>),
    };
    static const Hook one_hooks[] = {
        hook<ep::glTexParameterf>(&one_enables_scalar<ep::glTexParameterf, GLenum>),
        hook<ep::glTexParameterfv>(&one_enables_vector<ep::glTexParameterfv, GLenum>),
        hook<ep::glSamplerParameterf>(&one_enables_scalar<ep::glSamplerParameterf, GLuint>),
        hook<ep::glSamplerParameterfv>(&one_enables_vector<ep::glSamplerParameterfv, GLuint>),
        hook<ep::glTexParameterx>(&fixed_scalar<OneEnables>),
        hook<ep::glTexParameterxv>(&fixed_vector<OneEnables>),
    };
    static const Hook base_hooks[] = {hook<ep::glTexParameteri>(&base_level_minus_one)};
    static const Hook max_level_hooks[] = {hook<ep::glTexParameteri>(&max_level_plus_one)};
    static const Hook mip_hooks[] = {hook<ep::glTexParameteri>(&mipmaps_without_mipmap_filter)};
    static const Hook trilinear_hooks[] = {hook<ep::glTexParameteri>(&trilinear_as_nearest_level)};
    static const Hook lod_hooks[] = {hook<ep::glTexParameteri>(&lod_one_level_coarse)};
    static const Hook base_only_hooks[] = {
        hook<ep::glTexParameterf>(&aniso_samples_base_only_f),
        hook<ep::glTexParameterfv>(&aniso_samples_base_only<ep::glTexParameterfv>),
        hook<ep::glTexParameterx>(&aniso_samples_base_only_x),
        hook<ep::glTexParameterxv>(&aniso_samples_base_only_xv),
    };
    static const Hook clamp_two_hooks[] = {
        hook<ep::glTexParameterf>(&clamp_to_two_scalar<ep::glTexParameterf, GLenum>),
        hook<ep::glTexParameterfv>(&clamp_to_two_vector<ep::glTexParameterfv, GLenum>),
        hook<ep::glSamplerParameterf>(&clamp_to_two_scalar<ep::glSamplerParameterf, GLuint>),
        hook<ep::glSamplerParameterfv>(&clamp_to_two_vector<ep::glSamplerParameterfv, GLuint>),
        hook<ep::glTexParameterx>(&fixed_scalar<ClampToTwo>),
        hook<ep::glTexParameterxv>(&fixed_vector<ClampToTwo>),
    };

    static const Fault faults[] = {
        {"aniso-max-reported-as-one",
         "glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY) returns 1.0 though the extension is exposed",
         max_hooks},
        {"aniso-degree-truncated",
         "TEXTURE_MAX_ANISOTROPY set through the float forms is stored truncated to an integer "
         "(1.75 reads back as 1)",
         truncate_hooks},
        {"aniso-sampler-ignores-degree",
         "glSamplerParameter*(TEXTURE_MAX_ANISOTROPY) is accepted without error and dropped",
         sampler_hooks},
        {"aniso-sampler-degree-not-applied",
         "glSamplerParameter*(TEXTURE_MAX_ANISOTROPY) is stored and read back by "
         "glGetSamplerParameter*, but draws with the sampler bound filter at the texture's own "
         "degree (only an image shows it)",
         not_applied_hooks},
        {"aniso-below-one-accepted",
         "TEXTURE_MAX_ANISOTROPY below 1.0 is clamped to 1.0 silently instead of INVALID_VALUE",
         below_one_hooks},
        {"aniso-one-enables-anisotropic",
         "setting TEXTURE_MAX_ANISOTROPY to 1.0 explicitly turns the anisotropic path on (at 16)",
         one_hooks},
        {"aniso-base-level-minus-one",
         "with anisotropy above 1, the sampler starts one level below TEXTURE_BASE_LEVEL",
         base_hooks},
        {"aniso-max-level-plus-one",
         "with anisotropy above 1, the sampler clamps one level past TEXTURE_MAX_LEVEL",
         max_level_hooks},
        {"aniso-mipmaps-without-mipmap-filter",
         "with anisotropy above 1, LINEAR and NEAREST minification walk the mip chain "
         "(LINEAR_MIPMAP_LINEAR)",
         mip_hooks},
        {"aniso-trilinear-as-nearest-level",
         "LINEAR_MIPMAP_LINEAR on 2D textures samples one level (LINEAR_MIPMAP_NEAREST), no blend",
         trilinear_hooks},
        {"aniso-lod-one-level-coarse",
         "the level of detail of mipmapped 2D textures is one level too coarse (LOD bias 1)",
         lod_hooks},
        {"aniso-samples-base-level-only",
         "with anisotropy above 1 the filter ignores the level of detail and takes its taps "
         "from the base level: one bilinear tap (imitated by degree 1 and MIN_FILTER LINEAR)",
         base_only_hooks},
        {"aniso-degree-clamped-to-two",
         "the degree of anisotropy is clamped to 2 where it is stored, while "
         "MAX_TEXTURE_MAX_ANISOTROPY still reports the real maximum",
         clamp_two_hooks},
    };
    return faults;
}

}  // namespace glassay::fault_injector
