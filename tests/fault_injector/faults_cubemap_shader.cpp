// Cube-map faults that only the shader path (OpenGL ES 3, core profile) can show: each must fail
// at least one cubemap case on gles3 or glcore and leave the fixed-function cases passing.
#include <cstring>
#include <string>

#include "fault_effects.hpp"
#include "fault_registry.hpp"

namespace glassay::fault_injector {

namespace {

// ARB_seamless_cubemap_per_texture's TEXTURE_CUBE_MAP_SEAMLESS texture parameter is accepted and
// dropped: the texture keeps filtering each face as its own 2D image.
void cube_per_texture_seamless_ignored(Next<ep::glTexParameteri> next, GLenum target, GLenum pname,
                                       GLint param) {
    if (target == GL_TEXTURE_CUBE_MAP && pname == GL_TEXTURE_CUBE_MAP_SEAMLESS) return;
    next(target, pname, param);
}

// textureGrad on a cube map with the level of detail computed from the gradients without the
// 1/2 of s = (sc/|ma| + 1)/2: the footprint is twice too large, one level too coarse. Only
// explicit gradients are affected (implicit derivatives are right), which only the GLSL path
// can show. Imitated in the shader source: a fragment shader that calls textureGrad and samples
// only cube maps gets its gradients doubled.
std::string join_sources(GLsizei count, const GLchar* const* string, const GLint* length) {
    std::string all;
    for (GLsizei k = 0; k < count; ++k)
        all.append(string[k],
                   length && length[k] >= 0 ? std::size_t(length[k]) : std::strlen(string[k]));
    return all;
}

void cube_grad_unhalved(Next<ep::glShaderSource> next, GLuint shader, GLsizei count,
                        const GLchar* const* string, const GLint* length) {
    std::string src = join_sources(count, string, length);
    if (src.find("textureGrad(") == std::string::npos ||
        src.find("samplerCube") == std::string::npos || src.find("sampler2D") != std::string::npos)
        return next(shader, count, string, length);
    for (std::size_t at; (at = src.find("textureGrad(")) != std::string::npos;)
        src.replace(at, 12, "glassayFaultGrad(");
    // After the default precision statement (ES) or the version line (core).
    std::size_t line = src.find("precision ");
    if (line == std::string::npos) line = src.find("#version");
    const std::size_t end = src.find('\n', line) + 1;
    src.insert(end,
               "vec4 glassayFaultGrad(highp samplerCube s, vec3 p, vec3 dx, vec3 dy) {\n"
               "    return textureGrad(s, p, 2.0 * dx, 2.0 * dy);\n}\n");
    const GLchar* one = src.c_str();
    next(shader, 1, &one, nullptr);
}

}  // namespace

std::span<const Fault> cubemap_shader_faults() {
    // Function-local statics: built on first use, which may come before constructors run.
    static const Hook per_texture_hooks[] = {
        hook<ep::glTexParameteri>(&cube_per_texture_seamless_ignored)};
    static const Hook grad_hooks[] = {hook<ep::glShaderSource>(&cube_grad_unhalved)};
    static const Fault faults[] = {
        {"cube-per-texture-seamless-ignored",
         "TexParameteri(TEXTURE_CUBE_MAP, TEXTURE_CUBE_MAP_SEAMLESS, TRUE) "
         "(ARB_seamless_cubemap_per_texture) is accepted and ignored: faces filtered with their "
         "wrap modes",
         per_texture_hooks},
        {"cube-grad-lod-unhalved",
         "textureGrad on a cube map takes its level of detail from the gradients without the 1/2 "
         "of s = (sc/|ma| + 1)/2: one level too coarse (GLSL path only)",
         grad_hooks},
    };
    return faults;
}

}  // namespace glassay::fault_injector
