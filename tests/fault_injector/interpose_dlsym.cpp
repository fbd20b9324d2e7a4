// (5) dlsym itself: loaders (waffle, glvnd, piglit's dispatch) dlopen a GL library and dlsym it
// for gl* names and for the GetProcAddress functions, which bypasses exported symbols.
//
// glibc's dlsym reads its caller's return address: RTLD_NEXT means "after the caller's object"
// and RTLD_DEFAULT searches the caller's scope. A C++ override would make the injector the
// caller and silently change both, so the entry point is a few instructions of assembly that
// jump (not call) to glibc for those two pseudo-handles. A real handle's lookup does not depend
// on the caller, so it goes to C++, which may wrap the result. RTLD_DEFAULT lookups of gl*
// names still meet the injector, whose exports come first in the global scope.
#include <dlfcn.h>

#include "active_faults.hpp"
#include "interpose.hpp"
#include "real_entry_points.hpp"

namespace glassay::fault_injector {
namespace {

// A lookup of `handle` that returns what the injector hands out for `name`.
void* dlsym_with_handle(void* handle, const char* name) {
    void* real = real_dlsym()(handle, name);
    if (real == nullptr || name == nullptr || !active_faults().any()) return real;
    if (void* variant = wrap_get_proc_address(name, real)) return variant;
    return wrap_lookup(name, real, Path::dlsym, handle);
}

// dlsym(RTLD_DEFAULT, name) would find the injector's own export of `name` even in a process
// with no GL library (no libGL: no glXGetProcAddress). Then the answer must be "not found", as
// without the injector, so that a program probing for an API still sees it missing. The failed
// RTLD_NEXT lookup also leaves the usual "undefined symbol" message for dlerror().
bool default_lookup_must_fail(const char* name) {
    EntryPoint entry_point{};
    if (name == nullptr) return false;
    if (!find_entry_point(name, &entry_point) && !is_get_proc_address_name(name)) return false;
    return real_dlsym()(RTLD_NEXT, name) == nullptr;
}

}  // namespace
}  // namespace glassay::fault_injector

// Called only from the assembly below; hidden, so the jumps bind inside this library.
extern "C" __attribute__((visibility("hidden"), used)) void* glassay_dlsym_with_handle(
    void* handle, const char* name) {
    return glassay::fault_injector::dlsym_with_handle(handle, name);
}

// Takes dlsym's own arguments (the handle unused), so that the assembly calls every helper alike.
extern "C" __attribute__((visibility("hidden"), used)) int glassay_dlsym_default_must_fail(
    void* /*handle*/, const char* name) {
    return glassay::fault_injector::default_lookup_must_fail(name) ? 1 : 0;
}

extern "C" __attribute__((visibility("hidden"), used)) void* glassay_real_dlsym() {
    return reinterpret_cast<void*>(glassay::fault_injector::real_dlsym());
}

// x86_64 System V: handle in %rdi, name in %rsi; <dlfcn.h> defines RTLD_DEFAULT as 0 and
// RTLD_NEXT as -1. Each helper is called with dlsym's arguments and saves both around the call
// (with 8 more bytes to keep the stack 16-byte aligned), so the final jump hands glibc the
// untouched arguments and the original return address.
asm(R"(
    .macro glassay_call_keeping_args helper
    pushq %rdi
    .cfi_adjust_cfa_offset 8
    pushq %rsi
    .cfi_adjust_cfa_offset 8
    subq $8, %rsp
    .cfi_adjust_cfa_offset 8
    call \helper
    addq $8, %rsp
    .cfi_adjust_cfa_offset -8
    popq %rsi
    .cfi_adjust_cfa_offset -8
    popq %rdi
    .cfi_adjust_cfa_offset -8
    .endm

    .text
    .globl dlsym
    .type dlsym, @function
    .p2align 4
dlsym:
    .cfi_startproc
    endbr64
    cmpq $-1, %rdi
    je 2f
    testq %rdi, %rdi
    jne glassay_dlsym_with_handle

    glassay_call_keeping_args glassay_dlsym_default_must_fail
    testl %eax, %eax
    je 2f
    xorl %eax, %eax
    ret

2:
    glassay_call_keeping_args glassay_real_dlsym
    jmp *%rax
    .cfi_endproc
    .size dlsym, .-dlsym
)");
