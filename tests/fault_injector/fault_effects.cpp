#include "fault_effects.hpp"

#include <pthread.h>
#include <signal.h>
#include <time.h>

#include <cstdint>
#include <cstring>
#include <initializer_list>

namespace glassay::fault_injector {

namespace {
// volatile hides the null from the optimizer, which would turn a visible null store into a trap
// (SIGILL). Page zero is never mapped (vm.mmap_min_addr), so the store faults.
volatile std::uintptr_t g_unmapped_address = 0;
}  // namespace

void crash_with_segfault() {
    *reinterpret_cast<volatile int*>(g_unmapped_address) = 0;
    // Only reached where page zero is mapped: deliver the same signal the default way.
    signal(SIGSEGV, SIG_DFL);
    raise(SIGSEGV);
    __builtin_trap();
}

void hang_forever() {
    for (;;) {
        timespec hour{3600, 0};
        nanosleep(&hour, nullptr);  // returns early on a handled signal; keep hanging
    }
}

namespace {

// Few distinct strings ever pass through (one renderer per backend), so a small table of fixed
// buffers serves them, and a returned pointer is never reused for different content.
struct Decorated {
    const GLubyte* original;
    const char* prefix;
    const char* suffix;
    char original_copy[512];
    char text[1024];
};
constexpr int kDecoratedSlots = 16;
Decorated g_decorated[kDecoratedSlots];
int g_decorated_count = 0;
pthread_mutex_t g_decorated_lock = PTHREAD_MUTEX_INITIALIZER;

void copy_truncated(char* destination, std::size_t size, const char* a, const char* b,
                    const char* c) {
    std::size_t length = 0;
    for (const char* part : {a, b, c}) {
        for (; *part != '\0' && length + 1 < size; ++part) destination[length++] = *part;
    }
    destination[length] = '\0';
}

}  // namespace

const GLubyte* decorated_string(const GLubyte* original, const char* prefix, const char* suffix) {
    if (original == nullptr) return nullptr;
    const char* text = reinterpret_cast<const char*>(original);
    pthread_mutex_lock(&g_decorated_lock);
    Decorated* found = nullptr;
    for (int i = 0; i < g_decorated_count && found == nullptr; ++i) {
        Decorated& slot = g_decorated[i];
        if (slot.original == original && slot.prefix == prefix && slot.suffix == suffix &&
            std::strncmp(slot.original_copy, text, sizeof(slot.original_copy) - 1) == 0) {
            found = &slot;
        }
    }
    if (found == nullptr) {
        // Full table: reuse the last slot rather than fail the fault.
        found = &g_decorated[g_decorated_count < kDecoratedSlots ? g_decorated_count++
                                                                 : kDecoratedSlots - 1];
        found->original = original;
        found->prefix = prefix;
        found->suffix = suffix;
        copy_truncated(found->original_copy, sizeof(found->original_copy), text, "", "");
        copy_truncated(found->text, sizeof(found->text), prefix, text, suffix);
    }
    pthread_mutex_unlock(&g_decorated_lock);
    return reinterpret_cast<const GLubyte*>(found->text);
}

}  // namespace glassay::fault_injector
