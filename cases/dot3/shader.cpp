// The group dot3.shader (OpenGL ES 3, core profile): the two-stage DOT3 bump mapping written as a
// fragment shader. The normal map texel is fetched and decoded (n = 2 t - 1), the light vector
// comes from a uniform, from an interpolated vertex output, or from a normalization cube map
// looked up with that output, and the fragment is clamp(dot(n, l), 0, 1) (in RGB, or in all four
// channels: the DOT3_RGBA analogue). Every pixel is judged against interval bounds built from
// the precision rules of GLSL ES 3.20 4.7.1 (highp, and mediump at the precision
// GetShaderPrecisionFormat reports) and of GLSL 4.60 4.7.1 on the core profile
// (reference/dot3/shader_precision.hpp). One program per case; the uniform case varies its
// light per quadrant with a uniform, not with programs.
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cases/common/glsl.hpp"
#include "cases/dot3/judge.hpp"
#include "cases/dot3/shader_scene.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::dot3 {

namespace ref = reference::dot3;

namespace {

struct ShaderCase {
    const char* name;
    ShaderLight light;
    bool mediump;
    bool rgba;

    std::string id() const { return std::string("dot3.shader.") + name; }
    std::string description() const {
        static constexpr const char* kLights[] = {
            "a uniform light vector (one per quadrant)",
            "the interpolated per-vertex light vectors",
            "light vectors looked up in a normalization cube map with the interpolated vectors"};
        return fmt::format(
            "Fragment-shader DOT3, clamp(dot(2 texel - 1, L), 0, 1) into {}, {} float, with {}, "
            "per pixel against the GLSL precision bounds",
            rgba ? "RGBA" : "RGB", mediump ? "mediump" : "highp", kLights[static_cast<int>(light)]);
    }
    Requirements requirements() const { return {}; }
    // texelFetch, cube maps, vertex arrays: core in ES 3.0 and in GL 3.3 core.
    Requirements requirements(ClientApi) const { return {}; }
    std::vector<ClientApi> apis() const { return shaderApis(); }
};

constexpr ShaderCase kShaderCases[] = {
    {"uniform_light_highp", ShaderLight::Uniform, false, false},
    {"uniform_light_mediump", ShaderLight::Uniform, true, false},
    {"uniform_light_rgba_highp", ShaderLight::Uniform, false, true},
    {"uniform_light_rgba_mediump", ShaderLight::Uniform, true, true},
    {"vertex_light_highp", ShaderLight::Interpolated, false, false},
    {"vertex_light_mediump", ShaderLight::Interpolated, true, false},
    {"cube_map_highp", ShaderLight::CubeMap, false, false},
    {"cube_map_mediump", ShaderLight::CubeMap, true, false},
};

// What the precision rules give this case, or the failing verdict of a context whose reported
// precision is below GLSL ES 3.20 4.7.1's minimum.
struct Precision {
    ref::ShaderPrecision used;
    std::string said;  // for the info and the rule
    std::optional<Verdict> refusal;
};

Precision precisionOf(const CaseContext& ctx, bool mediump) {
    const char* key = mediump ? "fragment.mediump_float" : "fragment.highp_float";
    const auto it = ctx.glInfo.precisions.find(key);
    const int reported = it == ctx.glInfo.precisions.end() ? -1 : it->second.precision;
    Precision p;
    if (!ctx.es()) {
        // Desktop GLSL: precision qualifiers have no effect (4.60 4.7); single precision (4.7.1).
        p.used = ref::ShaderPrecision::single();
        p.said = fmt::format(
            "{} bits (single precision, GLSL 4.60 4.7.1; {} is {}: qualifiers have no effect, "
            "4.60 4.7)",
            p.used.bits, key,
            reported < 0 ? std::string("not queried") : fmt::format("{} bits", reported));
        return p;
    }
    const int minimum = mediump ? 10 : 23;
    if (reported < minimum) {
        p.refusal = Verdict::fail(fmt::format(
            "GetShaderPrecisionFormat(FRAGMENT_SHADER, {}) reports {} bits of relative "
            "precision where GLSL ES 3.20 4.7.1 requires at least {} for {} float; es_spec_3.2 "
            "7.12",
            mediump ? "MEDIUM_FLOAT" : "HIGH_FLOAT", reported, minimum,
            mediump ? "mediump" : "highp"));
        return p;
    }
    p.used = mediump ? ref::ShaderPrecision::medium(reported) : ref::ShaderPrecision::single();
    p.said = fmt::format(
        "{} bits ({} as GetShaderPrecisionFormat reports it; GLSL ES 3.20 4.7.1 "
        "requires at least {})",
        p.used.bits, key, minimum);
    return p;
}

Judgement shaderJudgement(const CaseContext& ctx, const ShaderCase& c, const Precision& p) {
    static constexpr const char* kLights[] = {"a uniform light vector",
                                              "the interpolated light vector",
                                              "the normalization cube map's light vector"};
    Judgement j;
    j.rule = fmt::format(
        "clamp(dot(2 * normal texel - 1, L), 0, 1) with {} in {} {} float, {} bits of relative "
        "precision per operation, written to {} as UNORM8",
        kLights[static_cast<int>(c.light)], glslName(ctx), c.mediump ? "mediump" : "highp",
        p.used.bits, c.rgba ? "RGBA" : "RGB (alpha 1)");
    const std::string conversion = ctx.es() ? "es_spec_3.2 2.3.5" : "glspec46.core 2.3.5";
    const std::string cube = c.light == ShaderLight::CubeMap
                                 ? (ctx.es() ? "; es_spec_3.2 8.13 (cube map face selection)"
                                             : "; glspec46.core 8.13 (cube map face selection)")
                                 : "";
    j.section = fmt::format("{} 4.7.1 (Range and Precision); {} (UNORM conversions){}",
                            ctx.es() ? "GLSL ES 3.20" : "GLSL 4.60", conversion, cube);
    return j;
}

Verdict runShader(CaseContext& ctx, const ShaderCase& c) {
    const Precision p = precisionOf(ctx, c.mediump);
    if (p.refusal) return *p.refusal;
    const ShaderScene scene(ctx.width(), ctx.height(), c.light);
    const char* precision = c.mediump ? "mediump" : "highp";
    const gl::ProgramBuild build =
        gl::buildProgram(ctx.gl, scene.vertexSource(ctx),
                         scene.fragmentSource(ctx, precision, c.rgba), {"position", "vector"});
    if (!build) return cases::buildFailure(ctx, build, "the DOT3 shader");
    const core::Image8 actual = scene.render(ctx, *build.program);
    core::ByteBounds bounds;
    {
        auto t = ctx.phase(Phase::Reference);
        bounds = scene.bounds(p.used, c.rgba);
    }
    Verdict v = judge(ctx, actual, bounds, shaderJudgement(ctx, c, p));
    v.info["precision.used"] = p.said;
    v.info["precision.qualifier"] = precision;
    v.metrics["precision_bits"] = p.used.bits;
    return v;
}

}  // namespace

void addShader(Registry& r) {
    addRows(r, kShaderCases, runShader);
}

}  // namespace glassay::cases::dot3
