// (1) Exported gl* symbols: LD_PRELOAD puts these first in the global scope, so they interpose
// libOSMesa's and libGL's exports. Also the per-path wrappers that lookups hand out.
#include <utility>

#include "active_faults.hpp"
#include "interpose.hpp"
#include "real_entry_points.hpp"

namespace glassay::fault_injector {

namespace {

// Runs the active hooks on E, then the real function that path P found.
template <class E, Path P, class Fn = typename E::Fn>
struct Wrapper;

template <class E, Path P, class R, class... A>
struct Wrapper<E, P, R (*)(A...)> {
    static R call(A... args) {
        HookChain chain = active_faults().chain(E::id);
        auto real = reinterpret_cast<R (*)(A...)>(real_entry_point(E::id, P));
        return Next<E>(chain.hooks, chain.count, real, P)(args...);
    }
};

template <class E, std::size_t... P>
void* lookup_wrapper(Path path, std::index_sequence<P...>) {
    void* wrappers[] = {reinterpret_cast<void*>(&Wrapper<E, static_cast<Path>(P)>::call)...};
    return wrappers[static_cast<std::size_t>(path)];
}

void* lookup_wrapper(EntryPoint entry_point, Path path) {
    switch (entry_point) {
#define GLASSAY_ENTRY_POINT(name, result, parameters, arguments) \
    case EntryPoint::name:                                       \
        return lookup_wrapper<ep::name>(path, std::make_index_sequence<kPathCount>());
#include "entry_points.inc"
#undef GLASSAY_ENTRY_POINT
    }
    return nullptr;
}

}  // namespace

void* wrap_lookup(const char* name, void* real, Path path, void* resolver) {
    EntryPoint entry_point{};
    if (real == nullptr || !find_entry_point(name, &entry_point)) return real;
    if (!active_faults().wraps(entry_point)) return real;
    if (is_injector_address(real)) return real;  // already one of ours
    remember_real(entry_point, path, real, resolver);
    return lookup_wrapper(entry_point, path);
}

}  // namespace glassay::fault_injector

// Checked against the prototypes of <GL/gl.h>/<GL/glext.h>.
#define GLASSAY_ENTRY_POINT(name, result, parameters, arguments)  \
    GLASSAY_EXPORT result name parameters {                       \
        using namespace glassay::fault_injector;                  \
        return Wrapper<ep::name, Path::exported>::call arguments; \
    }
#include "entry_points.inc"
#undef GLASSAY_ENTRY_POINT
