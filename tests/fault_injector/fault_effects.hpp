#pragma once
// What a broken driver does to the program, for hooks of every family.
#include "gl_headers.hpp"

namespace glassay::fault_injector {

// A real segmentation fault inside the current GL call, as a driver writing through null.
[[noreturn]] void crash_with_segfault();

// The GL call never returns, as a driver spinning on a lost fence. Only a signal ends it.
[[noreturn]] void hang_forever();

// prefix + original + suffix, in storage that lives as long as the process (glGetString's
// contract). The same inputs give the same pointer. Null stays null.
const GLubyte* decorated_string(const GLubyte* original, const char* prefix, const char* suffix);

}  // namespace glassay::fault_injector
