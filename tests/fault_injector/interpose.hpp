#pragma once
// Shared by the interposing files (exported gl*, GetProcAddress, dlsym): the decision every
// lookup path makes about the pointer it hands back.
#include "entry_points.hpp"

// The library builds with hidden visibility; the interposing symbols say so explicitly rather
// than rely on each header's API macro (EGLAPI, for one, sets no visibility).
#define GLASSAY_EXPORT extern "C" __attribute__((visibility("default")))

namespace glassay::fault_injector {

// What a lookup on `path` returns to the program for `name`: the wrapper when an active fault
// hooks that entry point, otherwise `real` unchanged, so a run with no fault on an entry point
// calls the driver exactly as without the injector. `resolver` is the real GetProcAddress (or
// the dlsym handle) that produced `real`; faults use it to reach other real entry points.
void* wrap_lookup(const char* name, void* real, Path path, void* resolver);

}  // namespace glassay::fault_injector

namespace glassay::fault_injector {

// dlsym(handle, "eglGetProcAddress") and the other GetProcAddress names: the injector's variant
// that calls `real` and wraps what it returns. Null when `name` is no GetProcAddress function.
void* wrap_get_proc_address(const char* name, void* real);

// True for the GetProcAddress names the injector exports.
bool is_get_proc_address_name(const char* name);

}  // namespace glassay::fault_injector
