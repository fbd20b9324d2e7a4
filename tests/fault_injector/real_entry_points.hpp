#pragma once
// The real (driver) functions behind each entry point, one per lookup path, and the real dlsym.
#include "entry_points.hpp"

namespace glassay::fault_injector {

using DlsymFn = void* (*)(void* handle, const char* name);

// glibc's dlsym, never the injector's override. Safe before any constructor has run.
DlsymFn real_dlsym();

// Records what a lookup returned for `entry_point` on `path`, and the lookup that returned it:
// the real GetProcAddress function, or the dlsym handle for Path::dlsym (unused for exported).
void remember_real(EntryPoint entry_point, Path path, void* real, void* resolver);

// The real function for `entry_point` on `path`, looked up through that path's lookup function
// on first use; null when nothing provides it.
void* real_entry_point(EntryPoint entry_point, Path path);

// True when `address` lies in the injector itself: such a pointer is a wrapper, never a real one.
bool is_injector_address(const void* address);

}  // namespace glassay::fault_injector
