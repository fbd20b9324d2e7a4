#pragma once
// The GL entry points glassay calls, resolved per context through the backend's GetProcAddress.
// Nothing in glassay calls an exported gl* symbol: libOSMesa exports its own, which would bypass
// an EGL context. decltype(&::glX) only names the prototype's type; it links nothing.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

#include <string>
#include <vector>

namespace glassay::gl {

using ProcLoader = void* (*)(const char* name, void* user);

struct Api {
#define GLASSAY_GL_FUNCTION(name) decltype(&::gl##name) name = nullptr;
#include "harness/gl/functions.inc"
#undef GLASSAY_GL_FUNCTION

    // Resolves every entry point; those the implementation lacks stay null.
    void load(ProcLoader loader, void* user);
    // Names (with the gl prefix) of the entry points that stayed null.
    std::vector<std::string> missing() const;
};

}  // namespace glassay::gl
