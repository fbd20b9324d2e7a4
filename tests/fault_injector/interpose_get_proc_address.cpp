// (2)-(4) OSMesaGetProcAddress, eglGetProcAddress, glXGetProcAddress(ARB): each exported here
// (interposing the real export) and as a variant handed out by dlsym(handle, name).
#include <dlfcn.h>

#include <atomic>
#include <cstring>

#include <EGL/egl.h>
#include <GL/osmesa.h>

#include "active_faults.hpp"
#include "interpose.hpp"
#include "real_entry_points.hpp"

namespace glassay::fault_injector {

namespace {

using ProcFn = void (*)();

enum Resolver : int { kOSMesa, kEgl, kGlx, kGlxArb, kResolverCount };

struct ResolverInfo {
    const char* name;
    Path path;
};
constexpr ResolverInfo kResolvers[kResolverCount] = {
    {"OSMesaGetProcAddress", Path::osmesa},
    {"eglGetProcAddress", Path::egl},
    {"glXGetProcAddress", Path::glx},
    {"glXGetProcAddressARB", Path::glx},
};

std::atomic<void*> g_exported_real[kResolverCount];   // what RTLD_NEXT finds after the injector
std::atomic<void*> g_looked_up_real[kResolverCount];  // what dlsym(handle, name) returned

void* exported_real(Resolver resolver) {
    void* real = g_exported_real[resolver].load(std::memory_order_acquire);
    if (real == nullptr) {
        real = real_dlsym()(RTLD_NEXT, kResolvers[resolver].name);
        if (real != nullptr) g_exported_real[resolver].store(real, std::memory_order_release);
    }
    return real;
}

// Calls the real GetProcAddress, then hands back the wrapper where an active fault needs one.
template <class Name>
ProcFn get_proc_address(Resolver resolver, void* real_fn, Name name) {
    if (real_fn == nullptr) return nullptr;
    ProcFn result = reinterpret_cast<ProcFn (*)(Name)>(real_fn)(name);
    if (!active_faults().any()) return result;
    return reinterpret_cast<ProcFn>(wrap_lookup(reinterpret_cast<const char*>(name),
                                                reinterpret_cast<void*>(result),
                                                kResolvers[resolver].path, real_fn));
}

template <Resolver R, class Name>
ProcFn looked_up_get_proc_address(Name name) {
    return get_proc_address(R, g_looked_up_real[R].load(std::memory_order_acquire), name);
}

void* looked_up_variant(Resolver resolver) {
    switch (resolver) {
        case kOSMesa:
            return reinterpret_cast<void*>(&looked_up_get_proc_address<kOSMesa, const char*>);
        case kEgl:
            return reinterpret_cast<void*>(&looked_up_get_proc_address<kEgl, const char*>);
        case kGlx:
            return reinterpret_cast<void*>(&looked_up_get_proc_address<kGlx, const GLubyte*>);
        case kGlxArb:
            return reinterpret_cast<void*>(&looked_up_get_proc_address<kGlxArb, const GLubyte*>);
        case kResolverCount:
            break;
    }
    return nullptr;
}

}  // namespace

bool is_get_proc_address_name(const char* name) {
    for (const ResolverInfo& resolver : kResolvers) {
        if (std::strcmp(resolver.name, name) == 0) return true;
    }
    return false;
}

void* wrap_get_proc_address(const char* name, void* real) {
    for (int i = 0; i < kResolverCount; ++i) {
        if (std::strcmp(kResolvers[i].name, name) != 0) continue;
        if (is_injector_address(real)) return real;
        // A loader dlsym()s one library for these; the latest one is the one it will call.
        g_looked_up_real[i].store(real, std::memory_order_release);
        return looked_up_variant(static_cast<Resolver>(i));
    }
    return nullptr;
}

}  // namespace glassay::fault_injector

// OSMesa and EGL prototypes come from their headers; glX's header needs Xlib, so those two are
// declared here with the types of <GL/glx.h>.
GLASSAY_EXPORT OSMESAproc OSMesaGetProcAddress(const char* name) {
    using namespace glassay::fault_injector;
    return get_proc_address(kOSMesa, exported_real(kOSMesa), name);
}

GLASSAY_EXPORT __eglMustCastToProperFunctionPointerType eglGetProcAddress(const char* name) {
    using namespace glassay::fault_injector;
    return get_proc_address(kEgl, exported_real(kEgl), name);
}

GLASSAY_EXPORT void (*glXGetProcAddress(const GLubyte* name))() {
    using namespace glassay::fault_injector;
    return get_proc_address(kGlx, exported_real(kGlx), name);
}

GLASSAY_EXPORT void (*glXGetProcAddressARB(const GLubyte* name))() {
    using namespace glassay::fault_injector;
    return get_proc_address(kGlxArb, exported_real(kGlxArb), name);
}
