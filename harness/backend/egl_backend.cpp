// EGL: the device platform (EGL_EXT_platform_device) when a device is present, which is how
// hardware drivers are reached headless; else Mesa's surfaceless platform.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <string>
#include <vector>

#include "harness/backend/backend.hpp"

namespace glassay::backend {

namespace {

void* eglLoader(const char* name, void*) {
    return reinterpret_cast<void*>(eglGetProcAddress(name));
}

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n) {
        const bool startOk = p == list || p[-1] == ' ';
        const bool endOk = p[n] == '\0' || p[n] == ' ';
        if (startOk && endOk) return true;
    }
    return false;
}

std::string eglErrorText(const char* what) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s failed (EGL error 0x%04X)", what, eglGetError());
    return buf;
}

struct Display {
    EGLDisplay display = EGL_NO_DISPLAY;
    std::string detail;
};

// Picks the device the user named, else the first that is not a software rasterizer, else the
// first; with no device platform at all, the surfaceless one.
Display openDisplay(std::optional<int> wanted) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay) throw ContextError("EGL has no eglGetPlatformDisplayEXT");

    std::vector<EGLDeviceEXT> devices;
    auto queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto queryDeviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        eglGetProcAddress("eglQueryDeviceStringEXT"));
    if (hasExtension(client, "EGL_EXT_platform_device") && queryDevices) {
        EGLint n = 0;
        if (queryDevices(0, nullptr, &n) && n > 0) {
            devices.resize(n);
            queryDevices(n, devices.data(), &n);
            devices.resize(n);
        }
    }
    auto deviceExtensions = [&](EGLDeviceEXT d) -> std::string {
        const char* s = queryDeviceString ? queryDeviceString(d, EGL_EXTENSIONS) : nullptr;
        return s ? s : "";
    };

    if (wanted && (*wanted < 0 || *wanted >= static_cast<int>(devices.size())))
        throw BackendOptionError("--device " + std::to_string(*wanted) + ": EGL lists " +
                                 std::to_string(devices.size()) + " device(s)");
    int index = -1;
    if (wanted) {
        index = *wanted;
    } else if (!devices.empty()) {
        index = 0;
        for (int i = 0; i < static_cast<int>(devices.size()); ++i) {
            if (!hasExtension(deviceExtensions(devices[i]).c_str(), "EGL_MESA_device_software")) {
                index = i;
                break;
            }
        }
    }

    Display d;
    if (index >= 0) {
        d.display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[index], nullptr);
        d.detail = "device platform, device " + std::to_string(index) + " of " +
                   std::to_string(devices.size()) + " [" + deviceExtensions(devices[index]) + "]";
    } else if (hasExtension(client, "EGL_MESA_platform_surfaceless")) {
        d.display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        d.detail = "surfaceless platform";
    } else {
        throw ContextError(
            "EGL offers neither EGL_EXT_platform_device nor "
            "EGL_MESA_platform_surfaceless");
    }
    if (d.display == EGL_NO_DISPLAY) throw ContextError(eglErrorText("eglGetPlatformDisplayEXT"));
    return d;
}

// What eglBindAPI and eglCreateContext are told for each API.
struct ApiAttributes {
    EGLenum bindApi;
    EGLint renderableBit;
    std::vector<EGLint> contextAttribs;
    const char* name;  // for messages
};

ApiAttributes attributesFor(ClientApi api) {
    switch (api) {
        case ClientApi::Gl:
            return {EGL_OPENGL_API,
                    EGL_OPENGL_BIT,
                    {EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                     EGL_NONE},
                    "desktop OpenGL (compatibility profile)"};
        case ClientApi::Gles1:
            // EGL 1.5 section 3.7.1.1: a major version of 1 asks for an OpenGL ES 1.x context.
            return {EGL_OPENGL_ES_API,
                    EGL_OPENGL_ES_BIT,
                    {EGL_CONTEXT_MAJOR_VERSION, 1, EGL_NONE},
                    "OpenGL ES 1.1"};
        case ClientApi::Gles3:
            // Major version 3 gives ES 3.0 or any later version backward compatible with it
            // (EGL 1.5 section 3.7.1.1): Mesa hands out its highest, 3.1 or 3.2.
            return {EGL_OPENGL_ES_API,
                    EGL_OPENGL_ES3_BIT,
                    {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_NONE},
                    "OpenGL ES 3"};
        case ClientApi::GlCore:
            // 3.3 core at least; an implementation may return a later core version (EGL 1.5
            // section 3.7.1.1), which Mesa does.
            return {
                EGL_OPENGL_API,
                EGL_OPENGL_BIT,
                {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                 EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE},
                "desktop OpenGL 3.3 (core profile)"};
    }
    return {};
}

class EglContext final : public Context {
  public:
    EglContext(EGLDisplay display, EGLConfig config, bool surfaceless, const ApiAttributes& api)
        : display_(display), bindApi_(api.bindApi) {
        // The current context is per client API and thread (EGL 1.5 section 3.7.3).
        if (!eglBindAPI(bindApi_)) throw ContextError(eglErrorText("eglBindAPI"));
        ctx_ = eglCreateContext(display, config, EGL_NO_CONTEXT, api.contextAttribs.data());
        if (ctx_ == EGL_NO_CONTEXT)
            throw ContextError(eglErrorText("eglCreateContext") + " for " + api.name);
        if (!surfaceless) {
            const EGLint pb[] = {EGL_WIDTH, 4, EGL_HEIGHT, 4, EGL_NONE};
            surface_ = eglCreatePbufferSurface(display, config, pb);
            if (surface_ == EGL_NO_SURFACE) {
                const std::string err = eglErrorText("eglCreatePbufferSurface");
                eglDestroyContext(display, ctx_);
                throw ContextError(err);
            }
        }
        if (!eglMakeCurrent(display, surface_, surface_, ctx_)) {
            const std::string err = eglErrorText("eglMakeCurrent");
            release();
            throw ContextError(err);
        }
    }
    ~EglContext() override {
        eglBindAPI(bindApi_);
        eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        release();
    }
    gl::ProcLoader loader() const override { return &eglLoader; }
    void* loaderData() const override { return nullptr; }

  private:
    void release() {
        if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
        eglDestroyContext(display_, ctx_);
    }
    EGLDisplay display_;
    EGLenum bindApi_;
    EGLContext ctx_ = EGL_NO_CONTEXT;
    EGLSurface surface_ = EGL_NO_SURFACE;
};

class EglBackend final : public Backend {
  public:
    explicit EglBackend(std::optional<int> device) {
        Display d = openDisplay(device);
        display_ = d.display;
        detail_ = d.detail;
        EGLint major = 0, minor = 0;
        if (!eglInitialize(display_, &major, &minor))
            throw ContextError(eglErrorText("eglInitialize"));
        const char* ext = eglQueryString(display_, EGL_EXTENSIONS);
        surfaceless_ = hasExtension(ext, "EGL_KHR_surfaceless_context");
        configless_ = hasExtension(ext, "EGL_KHR_no_config_context") ||
                      hasExtension(ext, "EGL_MESA_configless_context");
        const char* vendor = eglQueryString(display_, EGL_VENDOR);
        detail_ += ", EGL " + std::to_string(major) + "." + std::to_string(minor) + " " +
                   (vendor ? vendor : "");
    }
    ~EglBackend() override { eglTerminate(display_); }

    std::string name() const override { return "egl"; }
    std::string detail() const override { return detail_; }
    std::unique_ptr<Context> createContext(ClientApi api) override {
        const ApiAttributes attributes = attributesFor(api);
        return std::make_unique<EglContext>(display_, configFor(attributes), surfaceless_,
                                            attributes);
    }

  private:
    // EGL_NO_CONFIG_KHR where configless contexts and surfaceless making current are offered;
    // else the first pbuffer config that renders the API.
    EGLConfig configFor(const ApiAttributes& api) const {
        if (configless_ && surfaceless_) return EGL_NO_CONFIG_KHR;
        const EGLint want[] = {EGL_RENDERABLE_TYPE, api.renderableBit, EGL_SURFACE_TYPE,
                               EGL_PBUFFER_BIT, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint n = 0;
        if (!eglChooseConfig(display_, want, &config, 1, &n) || n < 1)
            throw ApiUnavailable(std::string("EGL has no pbuffer config for ") + api.name);
        return config;
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    bool configless_ = false;
    bool surfaceless_ = false;
    std::string detail_;
};

}  // namespace

std::unique_ptr<Backend> openEgl(std::optional<int> device) {
    return std::make_unique<EglBackend>(device);
}

}  // namespace glassay::backend
