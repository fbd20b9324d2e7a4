#include "real_entry_points.hpp"

#include <dlfcn.h>

#include <atomic>

namespace glassay::fault_injector {

namespace {

// Plain atomics are constant-initialized: usable from a dlsym call that comes before any
// constructor of this library has run.
std::atomic<DlsymFn> g_real_dlsym{nullptr};
std::atomic<void*> g_real[kEntryPointCount][kPathCount];
std::atomic<void*> g_resolver[kPathCount];
std::atomic<void*> g_own_base{nullptr};

// Every GetProcAddress function has this shape (glX's takes const GLubyte*, the same in the ABI).
using GetProcAddressFn = void (*(*)(const char* name))();

void* resolve(Path path, void* resolver, const char* name) {
    switch (path) {
        case Path::exported:
            // RTLD_NEXT from this library: the definition the program would bind without it.
            return real_dlsym()(RTLD_NEXT, name);
        case Path::osmesa:
        case Path::egl:
        case Path::glx:
            if (resolver == nullptr) return nullptr;
            return reinterpret_cast<void*>(reinterpret_cast<GetProcAddressFn>(resolver)(name));
        case Path::dlsym:
            return resolver == nullptr ? nullptr : real_dlsym()(resolver, name);
    }
    return nullptr;
}

std::size_t index(EntryPoint entry_point) {
    return static_cast<std::size_t>(entry_point);
}
std::size_t index(Path path) {
    return static_cast<std::size_t>(path);
}

}  // namespace

DlsymFn real_dlsym() {
    DlsymFn fn = g_real_dlsym.load(std::memory_order_acquire);
    if (fn == nullptr) {
        // dlvsym is not overridden, so this cannot recurse into the injector's dlsym.
        void* found = dlvsym(RTLD_NEXT, "dlsym", "GLIBC_2.34");
        if (found == nullptr) found = dlvsym(RTLD_NEXT, "dlsym", "GLIBC_2.2.5");
        fn = reinterpret_cast<DlsymFn>(found);
        g_real_dlsym.store(fn, std::memory_order_release);
    }
    return fn;
}

void remember_real(EntryPoint entry_point, Path path, void* real, void* resolver) {
    // One process uses one backend, so the latest lookup on a path speaks for that path.
    g_real[index(entry_point)][index(path)].store(real, std::memory_order_release);
    if (resolver != nullptr) g_resolver[index(path)].store(resolver, std::memory_order_release);
}

void* real_entry_point(EntryPoint entry_point, Path path) {
    std::atomic<void*>& slot = g_real[index(entry_point)][index(path)];
    void* fn = slot.load(std::memory_order_acquire);
    if (fn != nullptr) return fn;

    const char* name = entry_point_name(entry_point);
    fn = resolve(path, g_resolver[index(path)].load(std::memory_order_acquire), name);
    if (fn != nullptr && is_injector_address(fn)) fn = nullptr;  // would call itself forever
    if (fn == nullptr && path == Path::exported) {
        // No GL library in the global scope (dlopen'ed RTLD_LOCAL): the program reached the
        // exported wrapper through dlsym(RTLD_DEFAULT); use whatever a lookup returned.
        for (std::size_t other = 1; other < kPathCount && fn == nullptr; ++other) {
            fn = real_entry_point(entry_point, static_cast<Path>(other));
        }
        return fn;  // not cached: a GL library may still be loaded globally
    }
    if (fn != nullptr) slot.store(fn, std::memory_order_release);
    return fn;
}

bool is_injector_address(const void* address) {
    void* own_base = g_own_base.load(std::memory_order_acquire);
    if (own_base == nullptr) {
        Dl_info own{};
        if (dladdr(reinterpret_cast<const void*>(&is_injector_address), &own) == 0) return false;
        own_base = own.dli_fbase;
        g_own_base.store(own_base, std::memory_order_release);
    }
    Dl_info info{};
    return dladdr(address, &info) != 0 && info.dli_fbase == own_base;
}

}  // namespace glassay::fault_injector
