#pragma once
// Where GL contexts come from. The only code that knows about OSMesa and EGL lives behind this.
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "harness/gl/api.hpp"
#include "harness/gl/client_api.hpp"

namespace glassay::backend {

// No context could be created; what() says why in one line.
struct ContextError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The backend cannot make contexts of this API at all (OSMesa and OpenGL ES): not a driver
// failure, so the API's cases are skipped with what() as the reason.
struct ApiUnavailable : ContextError {
    using ContextError::ContextError;
};

// A bad --backend or --device; what() is the one line for stderr.
struct BackendOptionError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

struct Options {
    std::string name = "osmesa";  // osmesa | egl
    std::optional<int> device;    // egl only: index into eglQueryDevicesEXT
};

// A current context; destroying it releases and destroys the context.
class Context {
  public:
    virtual ~Context() = default;
    virtual gl::ProcLoader loader() const = 0;
    virtual void* loaderData() const = 0;
};

class Backend {
  public:
    virtual ~Backend() = default;
    virtual std::string name() const = 0;
    // Platform details worth a report line, e.g. "device 0 (EGL_MESA_device_software)".
    virtual std::string detail() const = 0;
    // A fresh context of `api` (desktop: compatibility profile), made current. Throws
    // ApiUnavailable where the backend has no way to make one, ContextError when making it failed.
    virtual std::unique_ptr<Context> createContext(ClientApi api) = 0;
};

// Throws BackendOptionError for a name or device that does not exist, ContextError when the
// platform itself cannot be opened.
std::unique_ptr<Backend> open(const Options& options);

std::unique_ptr<Backend> openOsmesa();
std::unique_ptr<Backend> openEgl(std::optional<int> device);

}  // namespace glassay::backend
