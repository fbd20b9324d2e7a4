#pragma once
// Reading and replacing the client arrays a program draws from, for faults that imitate a
// per-vertex bug on OpenGL ES 1.1, which has no glTexCoord3f or glNormal3f to hook.
#include <cstring>
#include <vector>

#include "fault.hpp"

#ifndef GL_TEXTURE_GEN_STR_OES
#define GL_TEXTURE_GEN_STR_OES 0x8D60  // OES_texture_cube_map: S, T and R together
#endif

namespace glassay::fault_injector {

// The OpenGL ES 1.1 path. ES has no Begin/End, glTexCoord3f nor glNormal3f: the cases give it
// their vertices in client arrays drawn with glDrawArrays. The faults that imitate a per-vertex
// bug on desktop imitate the same bug there by drawing from a rewritten copy of the arrays the
// program set, then setting the program's pointers back. Only tightly packed or strided
// GL_FLOAT arrays are rewritten; anything else is drawn untouched.
template <class E>
bool es_context(const Next<E>& next) {
    auto get = next.template real<ep::glGetString>();
    const auto* v = get ? reinterpret_cast<const char*>(get(GL_VERSION)) : nullptr;
    return v && std::strncmp(v, "OpenGL ES", 9) == 0;
}

// One float client array as the program set it: `size` components, 3 for normals.
struct FloatArray {
    const unsigned char* base = nullptr;
    GLint size = 0, stride = 0;

    explicit operator bool() const { return base != nullptr; }
    const float* at(GLint k) const {
        return reinterpret_cast<const float*>(base + std::size_t(k) * std::size_t(stride));
    }
};

template <class E>
FloatArray float_array(const Next<E>& next, GLenum cap, GLenum sizeName, GLenum typeName,
                       GLenum strideName, GLenum pointerName) {
    auto enabled = next.template real<ep::glIsEnabled>();
    auto geti = next.template real<ep::glGetIntegerv>();
    auto getp = next.template real<ep::glGetPointerv>();
    if (!enabled || !geti || !getp || !enabled(cap)) return {};
    GLint size = 3, type = 0, stride = 0;
    if (sizeName) geti(sizeName, &size);
    geti(typeName, &type);
    geti(strideName, &stride);
    void* pointer = nullptr;
    getp(pointerName, &pointer);
    if (type != GL_FLOAT || !pointer) return {};
    FloatArray a;
    a.base = static_cast<const unsigned char*>(pointer);
    a.size = size;
    a.stride = stride ? stride : GLint(sizeof(float)) * size;
    return a;
}

template <class E>
FloatArray tex_coord_array(const Next<E>& next) {
    return float_array(next, GL_TEXTURE_COORD_ARRAY, GL_TEXTURE_COORD_ARRAY_SIZE,
                       GL_TEXTURE_COORD_ARRAY_TYPE, GL_TEXTURE_COORD_ARRAY_STRIDE,
                       GL_TEXTURE_COORD_ARRAY_POINTER);
}
template <class E>
FloatArray vertex_array(const Next<E>& next) {
    return float_array(next, GL_VERTEX_ARRAY, GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_TYPE,
                       GL_VERTEX_ARRAY_STRIDE, GL_VERTEX_ARRAY_POINTER);
}
template <class E>
FloatArray normal_array(const Next<E>& next) {
    return float_array(next, GL_NORMAL_ARRAY, 0, GL_NORMAL_ARRAY_TYPE, GL_NORMAL_ARRAY_STRIDE,
                       GL_NORMAL_ARRAY_POINTER);
}

// Draws with the texture coordinates (`size` per vertex, vertices first .. first + count - 1)
// replaced by `coords`, then restores the program's array.
inline void draw_with_tex_coords(Next<ep::glDrawArrays> next, const FloatArray& program, GLint size,
                                 const std::vector<float>& coords, GLenum mode, GLint first,
                                 GLsizei count) {
    auto pointer = next.real<ep::glTexCoordPointer>();
    if (!pointer) return next(mode, first, count);
    pointer(size, GL_FLOAT, 0, coords.data());
    next(mode, first, count);
    pointer(program.size, GL_FLOAT, program.stride, program.base);
}

inline void draw_with_normals(Next<ep::glDrawArrays> next, const FloatArray& program,
                              const std::vector<float>& normals, GLenum mode, GLint first,
                              GLsizei count) {
    auto pointer = next.real<ep::glNormalPointer>();
    if (!pointer) return next(mode, first, count);
    pointer(GL_FLOAT, 0, normals.data());
    next(mode, first, count);
    pointer(GL_FLOAT, program.stride, program.base);
}

// The texgen mode of TEXTURE_GEN_STR_OES while it is enabled, else 0 (only asked on ES, where
// the enum exists).
inline GLint es_texgen_mode(const Next<ep::glDrawArrays>& next) {
    auto enabled = next.real<ep::glIsEnabled>();
    auto get = next.real<ep::glGetTexGenivOES>();
    if (!enabled || !get || !enabled(GL_TEXTURE_GEN_STR_OES)) return 0;
    GLint mode = 0;
    get(GL_TEXTURE_GEN_STR_OES, GL_TEXTURE_GEN_MODE, &mode);
    return mode;
}

inline bool cube_map_enabled(const Next<ep::glDrawArrays>& next) {
    auto enabled = next.real<ep::glIsEnabled>();
    return enabled && enabled(GL_TEXTURE_CUBE_MAP);
}

}  // namespace glassay::fault_injector
