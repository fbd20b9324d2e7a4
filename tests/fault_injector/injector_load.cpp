// Load time: read GLASSAY_FAULT (an unknown name ends the process with status 2) and say which
// faults are active. Nothing here touches GL: the program creates its context later, if ever.
#include "active_faults.hpp"

namespace {

__attribute__((constructor)) void glassay_fault_injector_load() {
    glassay::fault_injector::log_active_faults();
}

}  // namespace
