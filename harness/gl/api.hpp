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

#include "harness/gl/client_api.hpp"

namespace glassay::gl {

using ProcLoader = void* (*)(const char* name, void* user);

// functions.inc lists them in three forms:
//   GLASSAY_GL_FUNCTION(Name): glName on every API (desktop also tries the ARB and EXT names);
//   GLASSAY_GL_FUNCTION_ES(Name, glNameOES): ES 1.1 has it only under the extension's name (ES 3
//     and desktop under glName);
//   GLASSAY_GLES_FUNCTION(Name, Prototype): ES 1.1 only, with the type of desktop's glPrototype
//     (desktop headers know the fixed-point calls only as OES_fixed_point's glTexEnvxOES...).
// On ES 3 and the core profile the fixed-function fields are loaded too where the implementation
// hands them out; cases on those APIs never call them (es_spec_3.2 and glspec46.core lack them).
// Names are tried exactly as listed: Mesa's GetProcAddress hands out a stub for any gl* name, so
// a guessed suffix would resolve to a function that does nothing.
struct Api {
#define GLASSAY_GL_FUNCTION(name) decltype(&::gl##name) name = nullptr;
#define GLASSAY_GL_FUNCTION_ES(name, esName) GLASSAY_GL_FUNCTION(name)
#define GLASSAY_GLES_FUNCTION(name, prototype) decltype(&::gl##prototype) name = nullptr;
#include "harness/gl/functions.inc"
#undef GLASSAY_GL_FUNCTION
#undef GLASSAY_GL_FUNCTION_ES
#undef GLASSAY_GLES_FUNCTION

    ClientApi client = ClientApi::Gl;  // the API of the context they were resolved in
    bool es() const {
        return isEs(client);
    }
    bool shaderOnly() const {
        return glassay::shaderOnly(client);
    }

    // Resolves every entry point of `client`; those the implementation lacks, and the other
    // API's own, stay null.
    void load(ProcLoader loader, void* user, ClientApi client = ClientApi::Gl);
    // Names (with the gl prefix) of the entry points that stayed null.
    std::vector<std::string> missing() const;
};

}  // namespace glassay::gl
