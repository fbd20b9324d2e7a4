#pragma once
// The wrappable GL entry points (entry_points.inc) as ids and compile-time descriptors, and the
// lookup paths a program can get them through.
#include <cstddef>

#include "gl_headers.hpp"

namespace glassay::fault_injector {

enum class EntryPoint : int {
#define GLASSAY_ENTRY_POINT(name, result, parameters, arguments) name,
#include "entry_points.inc"
#undef GLASSAY_ENTRY_POINT
};

inline constexpr std::size_t kEntryPointCount = 0
#define GLASSAY_ENTRY_POINT(name, result, parameters, arguments) +1
#include "entry_points.inc"
#undef GLASSAY_ENTRY_POINT
    ;

// ep::glGetString names the entry point in templates: its id, its name and its pointer type.
namespace ep {
#define GLASSAY_ENTRY_POINT(name_, result, parameters, arguments) \
    struct name_ {                                                \
        static constexpr EntryPoint id = EntryPoint::name_;       \
        static constexpr const char* name = #name_;               \
        using Fn = result(*) parameters;                          \
    };
#include "entry_points.inc"
#undef GLASSAY_ENTRY_POINT
}  // namespace ep

// How the program reached an entry point. Each path keeps its own real pointer, so a wrapper
// always calls what the program itself would have called.
enum class Path : int {
    exported,  // the program called (or dlsym(RTLD_DEFAULT)ed) the exported gl* symbol
    osmesa,    // OSMesaGetProcAddress
    egl,       // eglGetProcAddress
    glx,       // glXGetProcAddress / glXGetProcAddressARB
    dlsym,     // dlsym(handle of a GL library, "gl...")
};
inline constexpr std::size_t kPathCount = 5;

const char* entry_point_name(EntryPoint entry_point);
// False when the injector has no wrapper for `name`.
bool find_entry_point(const char* name, EntryPoint* entry_point);

}  // namespace glassay::fault_injector
