#pragma once
// The faults named by GLASSAY_FAULT, and for each entry point the hooks they put on it.
#include <cstddef>

#include "fault.hpp"

namespace glassay::fault_injector {

inline constexpr std::size_t kMaxActiveFaults = 32;

struct HookChain {
    const Hook* const* hooks;  // in GLASSAY_FAULT order: the first named fault runs first
    int count;
};

class ActiveFaults {
  public:
    bool any() const { return fault_count_ > 0; }
    bool wraps(EntryPoint entry_point) const { return chain(entry_point).count > 0; }
    HookChain chain(EntryPoint entry_point) const;
    std::size_t fault_count() const { return fault_count_; }
    const Fault& fault(std::size_t index) const { return *faults_[index]; }

  private:
    friend const ActiveFaults& active_faults();
    void add(const Fault& fault);

    const Fault* faults_[kMaxActiveFaults] = {};
    std::size_t fault_count_ = 0;
    const Hook* hooks_[kEntryPointCount][kMaxActiveFaults] = {};
    int hook_counts_[kEntryPointCount] = {};
};

// Parses GLASSAY_FAULT on first use, from whichever hook or constructor needs it first. An
// unknown name prints one line on stderr and ends the process with status 2.
const ActiveFaults& active_faults();

// "glassay fault injector: active: a, b" on stderr; nothing when no fault is active.
void log_active_faults();

}  // namespace glassay::fault_injector
