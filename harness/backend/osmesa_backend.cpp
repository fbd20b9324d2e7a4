// OSMesa: Mesa's embedded off-screen GL. Mesa picks the Gallium driver from GALLIUM_DRIVER.
#include <GL/osmesa.h>

#include <array>
#include <string>
#include <vector>

#include "harness/backend/backend.hpp"

namespace glassay::backend {

namespace {

void* osmesaLoader(const char* name, void*) {
    return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

class OsmesaContext final : public Context {
  public:
    explicit OsmesaContext(bool core) {
        std::vector<int> attribs = {OSMESA_FORMAT,       OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                                    OSMESA_STENCIL_BITS, 0,           OSMESA_ACCUM_BITS, 0};
        if (core) {
            // OSMesa's core profile needs a version of 3.1 or later asked for explicitly.
            attribs.insert(attribs.end(),
                           {OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3});
        } else {
            attribs.insert(attribs.end(), {OSMESA_PROFILE, OSMESA_COMPAT_PROFILE});
        }
        attribs.push_back(0);
        ctx_ = OSMesaCreateContextAttribs(attribs.data(), nullptr);
        if (!ctx_)
            throw ContextError(std::string("OSMesaCreateContextAttribs failed for ") +
                               (core ? "a 3.3 core profile" : "a compatibility profile"));
        // Cases draw into their own FBO; this buffer only satisfies OSMesaMakeCurrent.
        if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kSize, kSize)) {
            OSMesaDestroyContext(ctx_);
            throw ContextError("OSMesaMakeCurrent failed");
        }
    }
    ~OsmesaContext() override {
        OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
        OSMesaDestroyContext(ctx_);
    }
    gl::ProcLoader loader() const override { return &osmesaLoader; }
    void* loaderData() const override { return nullptr; }

  private:
    static constexpr int kSize = 4;
    OSMesaContext ctx_ = nullptr;
    std::array<unsigned char, kSize * kSize * 4> buffer_{};
};

class OsmesaBackend final : public Backend {
  public:
    std::string name() const override { return "osmesa"; }
    std::string detail() const override { return "OSMesa compatibility and core profiles"; }
    std::unique_ptr<Context> createContext(ClientApi api) override {
        if (isEs(api))
            throw ApiUnavailable(
                "not available on this backend (OSMesa makes desktop OpenGL contexts only; "
                "--backend egl makes OpenGL ES ones)");
        return std::make_unique<OsmesaContext>(api == ClientApi::GlCore);
    }
};

}  // namespace

std::unique_ptr<Backend> openOsmesa() {
    return std::make_unique<OsmesaBackend>();
}

}  // namespace glassay::backend
