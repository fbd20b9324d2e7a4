#pragma once
// What a fault is: a name, the driver bug it imitates, and hooks on GL entry points. A hook has
// the entry point's parameters plus a leading Next<E>, which calls the rest of the chain (other
// active faults on the same entry point, then the real driver function).
#include <span>

#include "entry_points.hpp"
#include "real_entry_points.hpp"

namespace glassay::fault_injector {

using ErasedFn = void (*)();

struct Hook {
    EntryPoint entry_point;
    ErasedFn fn;  // a Next<E>::HookFn for the E whose id is entry_point; see hook<E>()
};

struct Fault {
    const char* name;         // the GLASSAY_FAULT value, a contract with the tests that use it
    const char* description;  // the driver bug it imitates, one line
    std::span<const Hook> hooks;
};

template <class E, class Fn = typename E::Fn>
class Next;

template <class E, class R, class... A>
class Next<E, R (*)(A...)> {
  public:
    using Real = R (*)(A...);
    using HookFn = R (*)(Next, A...);

    Next(const Hook* const* hooks, int count, Real real, Path path)
        : hooks_(hooks), count_(count), real_(real), path_(path) {}

    // Calls the next hook, or the real entry point once every hook has run.
    R operator()(A... args) const {
        if (count_ > 0) {
            auto hook = reinterpret_cast<HookFn>(hooks_[0]->fn);
            return hook(Next(hooks_ + 1, count_ - 1, real_, path_), args...);
        }
        if (real_ != nullptr) return real_(args...);
        return R();  // no GL library provides it: behave like a no-op returning zero
    }

    // The real `Other` entry point, reached the way this call was: a hook that must call another
    // GL function (glFinish before glReadPixels) calls the same driver the program is using.
    template <class Other>
    typename Other::Fn real() const {
        return reinterpret_cast<typename Other::Fn>(real_entry_point(Other::id, path_));
    }

  private:
    const Hook* const* hooks_;
    int count_;
    Real real_;
    Path path_;
};

// hook<ep::glGetString>(&fn) checks fn's signature against the entry point and erases it.
template <class E>
Hook hook(typename Next<E>::HookFn fn) {
    return Hook{E::id, reinterpret_cast<ErasedFn>(fn)};
}

}  // namespace glassay::fault_injector
