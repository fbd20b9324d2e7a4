// Faults that degrade the quality of anisotropic filtering without breaking a rule the spec
// fixes: the scheme is implementation-defined (EXT_texture_filter_anisotropic 3.8.5), so the
// aniso quality cases only warn, and such a regression shows as quality metrics that got worse
// than a baseline run's by more than their noise band (`glassay compare`, `run --against`).
#include <array>
#include <cstring>

#include "fault_effects.hpp"
#include "fault_registry.hpp"

namespace glassay::fault_injector {

namespace {

constexpr GLenum kAniso = GL_TEXTURE_MAX_ANISOTROPY_EXT;

// The anisotropic path at the implementation's highest degree takes its taps from a coarser level,
// as a driver regression in the code for the largest tap count would: every other degree, and the
// state queries, stay right, so only the quality of the top degree shows it. Imitated by a level
// of detail bias while the stored degree is the maximum: the texture's TEXTURE_LOD_BIAS on
// desktop GL (compatibility and core), the texture unit's on ES 1.1 (EXT_texture_lod_bias) and
// TEXTURE_MIN_LOD on ES 3, which has no bias. The stored degree is read from the driver before
// and after each call, so every form of the setter, and a rejected value, are handled alike.
enum class ContextApi { Desktop, Es1, Es3 };
template <class E>
ContextApi contextApi(const Next<E>& next) {
    auto getString = next.template real<ep::glGetString>();
    const auto* v = getString ? reinterpret_cast<const char*>(getString(GL_VERSION)) : nullptr;
    if (!v || std::strncmp(v, "OpenGL ES", 9) != 0) return ContextApi::Desktop;
    return std::strncmp(v, "OpenGL ES-CM", 12) == 0 || std::strncmp(v, "OpenGL ES-CL", 12) == 0
               ? ContextApi::Es1
               : ContextApi::Es3;
}

// A parameter of texture target `object`, or of sampler `object` (kSampler), as the driver has it.
template <bool kSampler, class E>
GLfloat getParam(const Next<E>& next, GLuint object, GLenum pname, GLfloat otherwise) {
    GLfloat v = otherwise;
    if constexpr (kSampler) {
        if (auto get = next.template real<ep::glGetSamplerParameterfv>()) get(object, pname, &v);
    } else if (auto get = next.template real<ep::glGetTexParameterfv>()) {
        get(object, pname, &v);
    }
    return v;
}
template <bool kSampler, class E>
void setParam(const Next<E>& next, GLuint object, GLenum pname, GLfloat v) {
    if constexpr (kSampler) {
        if (auto set = next.template real<ep::glSamplerParameterf>()) set(object, pname, v);
    } else if (auto set = next.template real<ep::glTexParameterf>()) {
        set(object, pname, v);
    }
}

template <bool kSampler, class E>
bool atTopDegree(const Next<E>& next, GLuint object) {
    GLfloat max = 0;
    if (auto get = next.template real<ep::glGetFloatv>())
        get(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &max);
    return max > 1.0f && getParam<kSampler>(next, object, kAniso, 1.0f) >= max;
}

// Adds `bias` levels to the level of detail of `object` (removes them when negative).
template <bool kSampler, class E>
void shiftLod(const Next<E>& next, GLuint object, GLfloat bias) {
    switch (contextApi(next)) {
        case ContextApi::Desktop:
            setParam<kSampler>(next, object, GL_TEXTURE_LOD_BIAS,
                               getParam<kSampler>(next, object, GL_TEXTURE_LOD_BIAS, 0) + bias);
            return;
        case ContextApi::Es1: {
            auto getEnv = next.template real<ep::glGetTexEnvfv>();
            auto setEnv = next.template real<ep::glTexEnvf>();
            GLfloat b = 0;
            if (!getEnv || !setEnv) return;
            getEnv(GL_TEXTURE_FILTER_CONTROL_EXT, GL_TEXTURE_LOD_BIAS_EXT, &b);
            setEnv(GL_TEXTURE_FILTER_CONTROL_EXT, GL_TEXTURE_LOD_BIAS_EXT, b + bias);
            return;
        }
        case ContextApi::Es3:
            // No bias: the minimum level of detail, raised from its initial -1000 and put back.
            setParam<kSampler>(next, object, GL_TEXTURE_MIN_LOD, bias > 0 ? bias : -1000.0f);
            return;
    }
}

// kBias256: the bias in 1/256ths of a level (a template argument of integral type). `object` is
// the texture target, or the sampler (kSampler): a sampler's degree is the same filter's.
template <int kBias256, bool kSampler, class E, class Value>
void top_degree_biased(Next<E> next, GLuint object, GLenum pname, Value v) {
    if (pname != kAniso) return next(object, pname, v);
    const bool before = atTopDegree<kSampler>(next, object);
    next(object, pname, v);
    const bool after = atTopDegree<kSampler>(next, object);
    if (before != after) shiftLod<kSampler>(next, object, (after ? 1 : -1) * kBias256 / 256.0f);
}

// A bias of 1.5 levels: at degree 16 the k = 16 plane of aniso.quality.sharpness_vs_ideal takes
// its taps between levels 1 and 2, where its 8-texel grating is 4 and 2 texels a period.
constexpr int kBlurBias256 = 384;
// 1/64 of a level: a trilinear blend weight moved by 1/64, so a pixel by at most 1/64 of the
// difference between the two levels it blends; measured on llvmpipe and softpipe, no quality
// metric of the aniso quality cases moves by more than 0.04 of its noise band.
constexpr int kNudgeBias256 = 4;

// Every setter of a texture's or a sampler's degree, biased by B / 256 levels at the top degree.
template <int B>
std::array<Hook, 10> topDegreeHooks() {
    return {
        hook<ep::glTexParameterf>(&top_degree_biased<B, false, ep::glTexParameterf, GLfloat>),
        hook<ep::glTexParameteri>(&top_degree_biased<B, false, ep::glTexParameteri, GLint>),
        hook<ep::glTexParameterfv>(
            &top_degree_biased<B, false, ep::glTexParameterfv, const GLfloat*>),
        hook<ep::glTexParameteriv>(
            &top_degree_biased<B, false, ep::glTexParameteriv, const GLint*>),
        hook<ep::glTexParameterx>(&top_degree_biased<B, false, ep::glTexParameterx, GLfixed>),
        hook<ep::glTexParameterxv>(
            &top_degree_biased<B, false, ep::glTexParameterxv, const GLfixed*>),
        hook<ep::glSamplerParameterf>(
            &top_degree_biased<B, true, ep::glSamplerParameterf, GLfloat>),
        hook<ep::glSamplerParameteri>(&top_degree_biased<B, true, ep::glSamplerParameteri, GLint>),
        hook<ep::glSamplerParameterfv>(
            &top_degree_biased<B, true, ep::glSamplerParameterfv, const GLfloat*>),
        hook<ep::glSamplerParameteriv>(
            &top_degree_biased<B, true, ep::glSamplerParameteriv, const GLint*>),
    };
}

}  // namespace

std::span<const Fault> aniso_quality_faults() {
    static const auto top_blurs_hooks = topDegreeHooks<kBlurBias256>();
    static const auto top_nudge_hooks = topDegreeHooks<kNudgeBias256>();

    static const Fault faults[] = {
        {"aniso-top-degree-blurs",
         "at the highest degree of anisotropy (TEXTURE_MAX_ANISOTROPY at the maximum) the filter "
         "takes its taps 1.5 levels too coarse, through the texture's degree or a sampler's; every "
         "lower degree and every query stay right (imitated by a LOD bias, TEXTURE_MIN_LOD on ES "
         "3)",
         top_blurs_hooks},
        {"harmless-aniso-top-degree-nudge",
         "at the highest degree of anisotropy the level of detail is 1/64 of a level coarser, "
         "too little for any quality metric of the aniso quality cases to leave "
         "its noise band",
         top_nudge_hooks},
    };
    return faults;
}

}  // namespace glassay::fault_injector
