// Faults that attack the harness itself rather than a rendering check: a driver that crashes or
// hangs inside a call, strings that try to inject markup into the report, and harmless changes
// that every check must survive.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "fault_effects.hpp"
#include "fault_registry.hpp"

namespace glassay::fault_injector {

namespace {

bool is_cube_map_face(GLenum target) {
    return target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z;
}

void crash_on_cube_face_upload(Next<ep::glTexImage2D> next, GLenum target, GLint level,
                               GLint internalformat, GLsizei width, GLsizei height, GLint border,
                               GLenum format, GLenum type, const void* pixels) {
    if (is_cube_map_face(target)) crash_with_segfault();
    next(target, level, internalformat, width, height, border, format, type, pixels);
}

// One body for the eight glTexParameter* / glSamplerParameter* forms: the object (a target or
// a sampler) and the value (scalar or pointer) differ, pname is always second.
template <class E, class Object, class Value>
void hang_on_anisotropy(Next<E> next, Object object, GLenum pname, Value value) {
    if (pname == GL_TEXTURE_MAX_ANISOTROPY_EXT) hang_forever();
    next(object, pname, value);
}

constexpr const char kMarkup[] =
    "<script>document.body.dataset.pwned=1</script>"
    "<img src=x onerror=\"document.body.dataset.pwned=1\">";
constexpr const char kHarmlessSuffix[] = " (fault injector: harmless)";

const GLubyte* markup_renderer(Next<ep::glGetString> next, GLenum name) {
    const GLubyte* real = next(name);
    return name == GL_RENDERER ? decorated_string(real, kMarkup, "") : real;
}

const GLubyte* harmless_renderer_suffix(Next<ep::glGetString> next, GLenum name) {
    const GLubyte* real = next(name);
    return name == GL_RENDERER ? decorated_string(real, "", kHarmlessSuffix) : real;
}

// With GLASSAY_FAULT_TRACE set, a harmless fault says on stderr, once per process, what it
// did: the proof that it acted at all, which "every check still passes" cannot give.
void trace_once(std::atomic<bool>& said, const char* what) {
    const char* trace = getenv("GLASSAY_FAULT_TRACE");
    if (trace == nullptr || *trace == '\0' || said.exchange(true)) return;
    std::fprintf(stderr, "glassay fault injector: acted: %s\n", what);
}

void finish_before_read_pixels(Next<ep::glReadPixels> next, GLint x, GLint y, GLsizei width,
                               GLsizei height, GLenum format, GLenum type, void* pixels) {
    static std::atomic<bool> said{false};
    if (auto finish = next.real<ep::glFinish>()) {
        finish();
        trace_once(said, "harmless-extra-finish called glFinish before glReadPixels");
    }
    next(x, y, width, height, format, type, pixels);
}

// Whether this process is an odd-numbered one among those sharing $GLASSAY_FAULT_STATE: a file
// holding a counter that each process bumps once, on its first use. Alternate processes
// misbehave, as a driver bug that strikes one run in two does. Without the variable, every one.
bool odd_process() {
    static const bool odd = [] {
        const char* path = getenv("GLASSAY_FAULT_STATE");
        if (path == nullptr || *path == '\0') return true;
        const int fd = open(path, O_RDWR | O_CREAT, 0644);
        if (fd < 0) return true;
        flock(fd, LOCK_EX);
        char buf[32] = {};
        const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
        const long count = (n > 0 ? strtol(buf, nullptr, 10) : 0) + 1;
        const int len = snprintf(buf, sizeof buf, "%ld\n", count);
        if (ftruncate(fd, 0) == 0 && pwrite(fd, buf, len, 0) == len) {
        }
        flock(fd, LOCK_UN);
        close(fd);
        return count % 2 == 1;
    }();
    return odd;
}

void crash_on_cube_face_upload_in_odd_processes(Next<ep::glTexImage2D> next, GLenum target,
                                                GLint level, GLint internalformat, GLsizei width,
                                                GLsizei height, GLint border, GLenum format,
                                                GLenum type, const void* pixels) {
    if (is_cube_map_face(target) && odd_process()) crash_with_segfault();
    next(target, level, internalformat, width, height, border, format, type, pixels);
}

// One unit in the last place, in both directions (v ^ 1 is v + 1 or v - 1, never out of range):
// checks with precision bounds must absorb it. Only 8-bit color reads: stencil and depth values
// are exact, and a harmless fault must not touch them.
void readback_one_ulp(Next<ep::glReadPixels> next, GLint x, GLint y, GLsizei width, GLsizei height,
                      GLenum format, GLenum type, void* pixels) {
    next(x, y, width, height, format, type, pixels);
    if (type != GL_UNSIGNED_BYTE || (format != GL_RGBA && format != GL_BGRA) || !pixels) return;
    GLint alignment = 4;
    if (auto get = next.real<ep::glGetIntegerv>()) get(GL_PACK_ALIGNMENT, &alignment);
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    const std::size_t stride = (row + alignment - 1) / alignment * alignment;
    auto* bytes = static_cast<unsigned char*>(pixels);
    for (GLsizei r = 0; r < height; ++r)
        for (std::size_t i = 0; i < row; ++i) bytes[r * stride + i] ^= 1;
    static std::atomic<bool> said{false};
    trace_once(said, "harmless-readback-ulp flipped the low bit of every colour byte read");
}

// A compiler that refuses every shader with a real diagnostic: the source handed on keeps its
// #version line and adds an #error, so the driver's own info log says why.
void refuse_every_shader(Next<ep::glShaderSource> next, GLuint shader, GLsizei count,
                         const GLchar* const* string, const GLint* length) {
    std::string first;
    if (count > 0 && string[0])
        first.assign(string[0],
                     length && length[0] >= 0 ? std::size_t(length[0]) : std::strlen(string[0]));
    std::string source =
        first.rfind("#version", 0) == 0 ? first.substr(0, first.find('\n') + 1) : "";
    source += "#error glassay fault injector: this compiler refuses every shader\n";
    const GLchar* text = source.c_str();
    next(shader, 1, &text, nullptr);
}

}  // namespace

std::span<const Fault> harness_faults() {
    // Function-local statics: built on first use, which may come before constructors run.
    static const Hook crash_hooks[] = {
        hook<ep::glTexImage2D>(&crash_on_cube_face_upload),
    };
    static const Hook flaky_crash_hooks[] = {
        hook<ep::glTexImage2D>(&crash_on_cube_face_upload_in_odd_processes),
    };
    static const Hook hang_hooks[] = {
        hook<ep::glTexParameterf>(&hang_on_anisotropy<ep::glTexParameterf>),
        hook<ep::glTexParameteri>(&hang_on_anisotropy<ep::glTexParameteri>),
        hook<ep::glTexParameterfv>(&hang_on_anisotropy<ep::glTexParameterfv>),
        hook<ep::glTexParameteriv>(&hang_on_anisotropy<ep::glTexParameteriv>),
        hook<ep::glSamplerParameterf>(&hang_on_anisotropy<ep::glSamplerParameterf>),
        hook<ep::glSamplerParameteri>(&hang_on_anisotropy<ep::glSamplerParameteri>),
        hook<ep::glSamplerParameterfv>(&hang_on_anisotropy<ep::glSamplerParameterfv>),
        hook<ep::glSamplerParameteriv>(&hang_on_anisotropy<ep::glSamplerParameteriv>),
    };
    static const Hook markup_hooks[] = {hook<ep::glGetString>(&markup_renderer)};
    static const Hook suffix_hooks[] = {hook<ep::glGetString>(&harmless_renderer_suffix)};
    static const Hook finish_hooks[] = {hook<ep::glReadPixels>(&finish_before_read_pixels)};
    static const Hook ulp_hooks[] = {hook<ep::glReadPixels>(&readback_one_ulp)};
    static const Hook refuse_hooks[] = {hook<ep::glShaderSource>(&refuse_every_shader)};

    static const Fault faults[] = {
        {"crash-cube-face-upload",
         "glTexImage2D on a cube-map face (+X..-Z) segfaults inside the driver", crash_hooks},
        {"hang-aniso-parameter",
         "setting GL_TEXTURE_MAX_ANISOTROPY_EXT (glTexParameter*, glSamplerParameter*) never "
         "returns",
         hang_hooks},
        {"markup-renderer",
         "glGetString(GL_RENDERER) starts with <script> and <img onerror> markup", markup_hooks},
        {"harmless-renderer-suffix",
         "glGetString(GL_RENDERER) ends in \" (fault injector: harmless)\"; every check must pass",
         suffix_hooks},
        {"harmless-extra-finish", "glReadPixels runs glFinish first; every check must pass",
         finish_hooks},
        {"harmless-readback-ulp",
         "glReadPixels of 8-bit RGBA moves every value by one unit in the last place (v ^ 1); "
         "every check with a precision bound must pass",
         ulp_hooks},
        {"shader-compile-refused",
         "glShaderSource hands the compiler an #error after the #version line: every shader "
         "fails to compile with the driver's own info log",
         refuse_hooks},
        {"flaky-cube-face-upload",
         "like crash-cube-face-upload, in every other process sharing the counter file "
         "$GLASSAY_FAULT_STATE (in every process without it)",
         flaky_crash_hooks},
    };
    return faults;
}

}  // namespace glassay::fault_injector
