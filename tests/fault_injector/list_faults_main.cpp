// glassay-faults: prints the injector's fault table, one "name<TAB>description" line per fault
// (--names: names only; --entry-points: a third column with the entry points each one wraps).
// It links the fault table, not the interposing code, so it runs without LD_PRELOAD.
#include <cstdio>
#include <cstring>

#include "fault_registry.hpp"

int main(int argc, char** argv) {
    using namespace glassay::fault_injector;
    bool names_only = false;
    bool entry_points = false;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--names") == 0) {
            names_only = true;
        } else if (std::strcmp(argv[i], "--entry-points") == 0) {
            entry_points = true;
        } else {
            std::fprintf(stderr, "usage: %s [--names | --entry-points]\n", argv[0]);
            return 2;
        }
    }
    for (std::size_t i = 0; i < known_fault_count(); ++i) {
        const Fault& fault = known_fault(i);
        std::fputs(fault.name, stdout);
        if (!names_only) std::printf("\t%s", fault.description);
        if (entry_points && !names_only) {
            const char* separator = "\t";
            for (const Hook& hook : fault.hooks) {
                std::printf("%s%s", separator, entry_point_name(hook.entry_point));
                separator = " ";
            }
        }
        std::fputc('\n', stdout);
    }
    return 0;
}
