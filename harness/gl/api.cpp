#include "harness/gl/api.hpp"

#include <string>

namespace glassay::gl {

namespace {
// Drivers that predate a core version expose the same entry point with a vendor suffix
// (glActiveTextureARB, glGenFramebuffersEXT); the core name is tried first.
void* resolve(ProcLoader loader, void* user, const char* name) {
    if (void* p = loader(name, user)) return p;
    for (const char* suffix : {"ARB", "EXT"}) {
        if (void* p = loader((std::string(name) + suffix).c_str(), user)) return p;
    }
    return nullptr;
}
}  // namespace

void Api::load(ProcLoader loader, void* user) {
#define GLASSAY_GL_FUNCTION(name) \
    name = reinterpret_cast<decltype(name)>(resolve(loader, user, "gl" #name));
#include "harness/gl/functions.inc"
#undef GLASSAY_GL_FUNCTION
}

std::vector<std::string> Api::missing() const {
    std::vector<std::string> names;
#define GLASSAY_GL_FUNCTION(name) \
    if (!name) names.push_back("gl" #name);
#include "harness/gl/functions.inc"
#undef GLASSAY_GL_FUNCTION
    return names;
}

}  // namespace glassay::gl
