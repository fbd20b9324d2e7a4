#include "harness/backend/backend.hpp"

namespace glassay::backend {

std::unique_ptr<Backend> open(const Options& options) {
    if (options.name == "osmesa") {
        if (options.device) throw BackendOptionError("--device applies to --backend egl only");
        return openOsmesa();
    }
    if (options.name == "egl") return openEgl(options.device);
    throw BackendOptionError("unknown backend '" + options.name + "' (known: osmesa, egl)");
}

}  // namespace glassay::backend
