#include "harness/gl/api.hpp"

#include <string>

namespace glassay::gl {

namespace {
// Desktop drivers that predate a core version expose the same entry point with a vendor suffix
// (glActiveTextureARB, glGenFramebuffersEXT); the core name is tried first.
void* resolveDesktop(ProcLoader loader, void* user, const char* name) {
    if (void* p = loader(name, user)) return p;
    for (const char* suffix : {"ARB", "EXT"}) {
        if (void* p = loader((std::string(name) + suffix).c_str(), user)) return p;
    }
    return nullptr;
}
}  // namespace

void Api::load(ProcLoader loader, void* user, ClientApi api) {
    client = api;
    const bool es = isEs(api);
    const bool es1 = api == ClientApi::Gles1;
#define GLASSAY_GL_FUNCTION(name)                                         \
    name = reinterpret_cast<decltype(name)>(es ? loader("gl" #name, user) \
                                               : resolveDesktop(loader, user, "gl" #name));
#define GLASSAY_GL_FUNCTION_ES(name, esName)                                \
    name = reinterpret_cast<decltype(name)>(es1  ? loader(#esName, user)    \
                                            : es ? loader("gl" #name, user) \
                                                 : resolveDesktop(loader, user, "gl" #name));
#define GLASSAY_GLES_FUNCTION(name, prototype) \
    name = es1 ? reinterpret_cast<decltype(name)>(loader("gl" #name, user)) : nullptr;
#include "harness/gl/functions.inc"
#undef GLASSAY_GL_FUNCTION
#undef GLASSAY_GL_FUNCTION_ES
#undef GLASSAY_GLES_FUNCTION
}

std::vector<std::string> Api::missing() const {
    std::vector<std::string> names;
#define GLASSAY_GL_FUNCTION(name) \
    if (!name) names.push_back("gl" #name);
#define GLASSAY_GL_FUNCTION_ES(name, esName) GLASSAY_GL_FUNCTION(name)
#define GLASSAY_GLES_FUNCTION(name, prototype) \
    if (client == ClientApi::Gles1 && !name) names.push_back("gl" #name);
#include "harness/gl/functions.inc"
#undef GLASSAY_GL_FUNCTION
#undef GLASSAY_GL_FUNCTION_ES
#undef GLASSAY_GLES_FUNCTION
    return names;
}

}  // namespace glassay::gl
