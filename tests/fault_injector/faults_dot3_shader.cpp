// DOT3 faults that only the shader path (OpenGL ES 3, core profile) can show: each must fail at
// least one dot3.shader case and leave the texture-environment cases, which never compile a
// shader, passing.
#include <string>

#include "fault_effects.hpp"
#include "fault_registry.hpp"

namespace glassay::fault_injector {

namespace {

// A compiler that evaluates mediump float arithmetic below GLSL ES 3.20 4.7.1's minimum of 10
// bits of relative precision (while GetShaderPrecisionFormat still reports the driver's value):
// every dot() of a shader whose default float precision is mediump returns its result truncated
// to 6 significant bits. Imitated by a source rewrite behind the precision statement: a
// truncating function and a function-like macro `dot` calling it (a macro is not expanded again
// inside its own replacement, GLSL ES 3.20 3.4 / C++ 16.3.4, so the inner dot is the built-in).
// On the core profile the statement has no effect (GLSL 4.60 4.7), so a desktop driver that
// honours it this way is as wrong.
constexpr const char kMediumPrecision[] = "precision mediump float;";
constexpr const char kTruncatedDot[] =
    "\nmediump float glassay_fault_q6(mediump float x) {\n"
    "    if (x == 0.0) return 0.0;\n"
    "    float e = exp2(floor(log2(abs(x))) - 5.0);\n"
    "    return trunc(x / e) * e;\n"
    "}\n"
    "#define dot(a, b) glassay_fault_q6(dot(a, b))\n";

void mediumDotTruncated(Next<ep::glShaderSource> next, GLuint shader, GLsizei count,
                        const GLchar* const* strings, const GLint* lengths) {
    if (!strings || count <= 0) return next(shader, count, strings, lengths);
    std::string source;
    for (GLsizei i = 0; i < count; ++i) {
        if (!strings[i]) continue;
        if (lengths && lengths[i] >= 0)
            source.append(strings[i], static_cast<std::size_t>(lengths[i]));
        else
            source.append(strings[i]);
    }
    const std::size_t at = source.find(kMediumPrecision);
    if (at == std::string::npos) return next(shader, count, strings, lengths);
    source.insert(at + sizeof(kMediumPrecision) - 1, kTruncatedDot);
    const GLchar* rewritten = source.c_str();
    next(shader, 1, &rewritten, nullptr);
}

// A driver whose GetShaderPrecisionFormat reports 8 bits for MEDIUM_FLOAT, below GLSL ES 3.20
// 4.7.1's minimum of 10 (es_spec_3.2 7.12 returns what the shader actually supplies, so the
// report itself breaks the rule).
void mediumReportedEightBits(Next<ep::glGetShaderPrecisionFormat> next, GLenum shaderType,
                             GLenum precisionType, GLint* range, GLint* precision) {
    next(shaderType, precisionType, range, precision);
    if (precisionType == GL_MEDIUM_FLOAT && precision && *precision > 8) *precision = 8;
}

std::span<const Hook> mediumReportedEightBitsHooks() {
    static const Hook hooks[] = {hook<ep::glGetShaderPrecisionFormat>(&mediumReportedEightBits)};
    return hooks;
}

std::span<const Hook> mediumDotTruncatedHooks() {
    static const Hook hooks[] = {hook<ep::glShaderSource>(&mediumDotTruncated)};
    return hooks;
}

// A driver that uploads a vec3 uniform set through glUniform3f as a vec2: z arrives as 0 (as a
// wrong component count in the uniform's copy into the constant buffer would). The DOT3 light
// vector is such a uniform; the case sees N . L without L's z term.
void uniform3LastDropped(Next<ep::glUniform3f> next, GLint location, GLfloat x, GLfloat y,
                         GLfloat) {
    next(location, x, y, 0.0f);
}

std::span<const Hook> uniform3LastDroppedHooks() {
    static const Hook hooks[] = {hook<ep::glUniform3f>(&uniform3LastDropped)};
    return hooks;
}

}  // namespace

std::span<const Fault> dot3_shader_faults() {
    static const Fault faults[] = {
        {"mediump-dot-6-bits",
         "in a shader whose default float precision is mediump, dot() returns its result "
         "truncated to 6 significant bits (GLSL ES 3.20 4.7.1 requires 10), while "
         "GetShaderPrecisionFormat reports the driver's own precision",
         mediumDotTruncatedHooks()},
        {"mediump-reported-8-bits",
         "GetShaderPrecisionFormat reports 8 bits of relative precision for MEDIUM_FLOAT "
         "(GLSL ES 3.20 4.7.1 requires at least 10)",
         mediumReportedEightBitsHooks()},
        {"uniform3f-z-dropped",
         "glUniform3f stores (x, y, 0): the third component of a vec3 uniform never reaches the "
         "shader",
         uniform3LastDroppedHooks()},
    };
    return faults;
}

}  // namespace glassay::fault_injector
