// fault_injector_probe: a small GL program for the injector's own tests. It reaches GL through
// every path a program can use, so a test can tell which paths the injector covers.
//
//   renderers [osmesa|egl]   print "<path><TAB><GL_RENDERER>" for each lookup path
//   cube-face-upload         upload a 2D texture, then a cube-map face (+X)
//   aniso [texture|sampler]  set GL_TEXTURE_MAX_ANISOTROPY_EXT to 4
//   read-pixels              clear to a colour, print the pixels glReadPixels returns
//   dlsym-next               whether dlsym(RTLD_NEXT) still searches after the caller
//   default-lookups          which interposed names dlsym(RTLD_DEFAULT) finds
//
// The last three use an OSMesa context and entry points from OSMesaGetProcAddress, as glassay
// does. Each prints a line before the call a fault targets and one after it returns.
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

using GetStringFn = const GLubyte* (*)(GLenum);
using GetProcAddressFn = void (*(*)(const char*))();
using GlxGetProcAddressFn = void (*(*)(const GLubyte*))();

[[noreturn]] void fail(const std::string& message) {
    std::fprintf(stderr, "fault_injector_probe: %s\n", message.c_str());
    std::exit(1);
}

void say(const char* line) {
    std::printf("%s\n", line);
    std::fflush(stdout);  // the next call may crash or hang: the line must be out already
}

void* open_loaded(const char* soname) {
    void* handle = dlopen(soname, RTLD_NOW | RTLD_GLOBAL);
    if (handle == nullptr) fail(std::string("dlopen ") + soname + ": " + dlerror());
    return handle;
}

void* symbol(void* handle, const char* name) {
    void* found = dlsym(handle, name);
    if (found == nullptr) fail(std::string("dlsym ") + name + " found nothing");
    return found;
}

struct Renderer {
    std::string path;
    GetStringFn get_string;
};

void print_renderers(const std::vector<Renderer>& renderers) {
    for (const Renderer& renderer : renderers) {
        const GLubyte* text = renderer.get_string ? renderer.get_string(GL_RENDERER) : nullptr;
        std::printf("%s\t%s\n", renderer.path.c_str(),
                    text ? reinterpret_cast<const char*>(text) : "(null)");
    }
}

// ---- OSMesa -------------------------------------------------------------------------------

std::vector<unsigned char> g_osmesa_pixels(16 * 16 * 4);

void make_osmesa_current() {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              8,
                              OSMESA_PROFILE,
                              OSMESA_COMPAT_PROFILE,
                              0};
    OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context == nullptr) fail("OSMesaCreateContextAttribs failed");
    if (!OSMesaMakeCurrent(context, g_osmesa_pixels.data(), GL_UNSIGNED_BYTE, 16, 16)) {
        fail("OSMesaMakeCurrent failed");
    }
}

template <class Fn>
Fn osmesa_proc(const char* name) {
    auto fn = reinterpret_cast<Fn>(OSMesaGetProcAddress(name));
    if (fn == nullptr) fail(std::string("OSMesaGetProcAddress found no ") + name);
    return fn;
}

std::vector<Renderer> osmesa_renderers() {
    void* osmesa = open_loaded("libOSMesa.so.8");
    auto via_dlsym_get_proc =
        reinterpret_cast<GetProcAddressFn>(symbol(osmesa, "OSMesaGetProcAddress"));
    auto via_default_get_proc =
        reinterpret_cast<GetProcAddressFn>(symbol(RTLD_DEFAULT, "OSMesaGetProcAddress"));
    return {
        {"exported glGetString", &glGetString},
        {"OSMesaGetProcAddress",
         reinterpret_cast<GetStringFn>(OSMesaGetProcAddress("glGetString"))},
        {"dlsym(libOSMesa.so.8)", reinterpret_cast<GetStringFn>(symbol(osmesa, "glGetString"))},
        {"dlsym(RTLD_DEFAULT)", reinterpret_cast<GetStringFn>(symbol(RTLD_DEFAULT, "glGetString"))},
        {"dlsym(libOSMesa.so.8, OSMesaGetProcAddress)",
         reinterpret_cast<GetStringFn>(via_dlsym_get_proc("glGetString"))},
        {"dlsym(RTLD_DEFAULT, OSMesaGetProcAddress)",
         reinterpret_cast<GetStringFn>(via_default_get_proc("glGetString"))},
    };
}

// ---- EGL ----------------------------------------------------------------------------------

void make_egl_current() {
    auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display == nullptr) fail("no eglGetPlatformDisplayEXT");
    EGLDisplay display =
        get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr)) {
        fail("no surfaceless EGL display");
    }
    if (!eglBindAPI(EGL_OPENGL_API)) fail("eglBindAPI(EGL_OPENGL_API) failed");
    EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, nullptr);
    if (context == EGL_NO_CONTEXT) fail("eglCreateContext failed");
    if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
        fail("eglMakeCurrent failed");
    }
}

std::vector<Renderer> egl_renderers() {
    void* egl = open_loaded("libEGL.so.1");
    // glvnd's libGL shares libGLdispatch with libEGL, so its glX lookups reach the EGL context.
    void* gl = open_loaded("libGL.so.1");
    auto via_dlsym_get_proc = reinterpret_cast<GetProcAddressFn>(symbol(egl, "eglGetProcAddress"));
    auto via_default_get_proc =
        reinterpret_cast<GetProcAddressFn>(symbol(RTLD_DEFAULT, "eglGetProcAddress"));
    auto glx_arb = reinterpret_cast<GlxGetProcAddressFn>(symbol(gl, "glXGetProcAddressARB"));
    auto glx = reinterpret_cast<GlxGetProcAddressFn>(symbol(RTLD_DEFAULT, "glXGetProcAddress"));
    const auto* name = reinterpret_cast<const GLubyte*>("glGetString");
    return {
        {"eglGetProcAddress", reinterpret_cast<GetStringFn>(eglGetProcAddress("glGetString"))},
        // libOSMesa's export reaches the EGL context too: both use Mesa's shared glapi.
        {"exported glGetString", &glGetString},
        {"dlsym(RTLD_DEFAULT)", reinterpret_cast<GetStringFn>(symbol(RTLD_DEFAULT, "glGetString"))},
        {"dlsym(libEGL.so.1, eglGetProcAddress)",
         reinterpret_cast<GetStringFn>(via_dlsym_get_proc("glGetString"))},
        {"dlsym(RTLD_DEFAULT, eglGetProcAddress)",
         reinterpret_cast<GetStringFn>(via_default_get_proc("glGetString"))},
        {"dlsym(libGL.so.1, glXGetProcAddressARB)", reinterpret_cast<GetStringFn>(glx_arb(name))},
        {"dlsym(RTLD_DEFAULT, glXGetProcAddress)", reinterpret_cast<GetStringFn>(glx(name))},
        {"dlsym(libGL.so.1)", reinterpret_cast<GetStringFn>(symbol(gl, "glGetString"))},
    };
}

// ---- Fault targets ------------------------------------------------------------------------

int upload_cube_face() {
    make_osmesa_current();
    auto tex_image_2d = osmesa_proc<decltype(&glTexImage2D)>("glTexImage2D");
    const unsigned char texel[4] = {255, 0, 0, 255};
    GLuint textures[2];
    glGenTextures(2, textures);
    glBindTexture(GL_TEXTURE_2D, textures[0]);
    tex_image_2d(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
    say("uploaded GL_TEXTURE_2D");
    glBindTexture(GL_TEXTURE_CUBE_MAP, textures[1]);
    say("uploading GL_TEXTURE_CUBE_MAP_POSITIVE_X");
    tex_image_2d(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 texel);
    say("uploaded GL_TEXTURE_CUBE_MAP_POSITIVE_X");
    return glGetError() == GL_NO_ERROR ? 0 : 1;
}

int set_anisotropy(bool sampler) {
    make_osmesa_current();
    say("setting GL_TEXTURE_MAX_ANISOTROPY_EXT");
    if (sampler) {
        auto gen_samplers = osmesa_proc<PFNGLGENSAMPLERSPROC>("glGenSamplers");
        auto sampler_parameterf = osmesa_proc<PFNGLSAMPLERPARAMETERFPROC>("glSamplerParameterf");
        GLuint object = 0;
        gen_samplers(1, &object);
        sampler_parameterf(object, GL_TEXTURE_MAX_ANISOTROPY_EXT, 4.0f);
    } else {
        auto tex_parameterf = osmesa_proc<decltype(&glTexParameterf)>("glTexParameterf");
        GLuint texture = 0;
        glGenTextures(1, &texture);
        glBindTexture(GL_TEXTURE_2D, texture);
        tex_parameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 4.0f);
    }
    say("set GL_TEXTURE_MAX_ANISOTROPY_EXT");
    return glGetError() == GL_NO_ERROR ? 0 : 1;
}

int read_pixels() {
    make_osmesa_current();
    auto read = osmesa_proc<decltype(&glReadPixels)>("glReadPixels");
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    unsigned char pixel[4] = {};
    read(3, 5, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    std::printf("pixel\t%d %d %d %d\n", pixel[0], pixel[1], pixel[2], pixel[3]);
    return glGetError() == GL_NO_ERROR ? 0 : 1;
}

// glibc's dlsym interprets RTLD_NEXT relative to its caller. After this executable comes the
// injector when preloaded, libOSMesa otherwise: either way the first glGetString in the global
// scope. An override that called glibc itself would make RTLD_NEXT start after the injector.
int dlsym_next() {
    bool same = dlsym(RTLD_NEXT, "glGetString") == dlsym(RTLD_DEFAULT, "glGetString");
    std::printf("dlsym(RTLD_NEXT) == dlsym(RTLD_DEFAULT)\t%s\n", same ? "yes" : "no");
    return 0;
}

// The injector exports glX*, egl* and OSMesa* lookups; this process has no libGL, so
// dlsym(RTLD_DEFAULT) must still find no glXGetProcAddress, as without the injector.
int default_lookups() {
    for (const char* name : {"glGetString", "glTexImage2D", "OSMesaGetProcAddress",
                             "eglGetProcAddress", "glXGetProcAddress", "glXGetProcAddressARB"}) {
        std::printf("%s\t%s\n", name, dlsym(RTLD_DEFAULT, name) ? "found" : "missing");
    }
    return 0;
}

int usage() {
    std::fprintf(stderr,
                 "usage: fault_injector_probe renderers [osmesa|egl] | cube-face-upload |"
                 " aniso [texture|sampler] | read-pixels |"
                 " dlsym-next | default-lookups\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string mode = argc > 1 ? argv[1] : "";
    const std::string option = argc > 2 ? argv[2] : "";
    if (mode == "renderers" && (option.empty() || option == "osmesa")) {
        make_osmesa_current();
        print_renderers(osmesa_renderers());
        return 0;
    }
    if (mode == "renderers" && option == "egl") {
        make_egl_current();
        print_renderers(egl_renderers());
        return 0;
    }
    if (mode == "cube-face-upload") return upload_cube_face();
    if (mode == "aniso" && (option.empty() || option == "texture")) return set_anisotropy(false);
    if (mode == "aniso" && option == "sampler") return set_anisotropy(true);
    if (mode == "read-pixels") return read_pixels();
    if (mode == "dlsym-next") return dlsym_next();
    if (mode == "default-lookups") return default_lookups();
    return usage();
}
