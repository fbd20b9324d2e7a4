// Faults that imitate cubemap driver bugs: each must fail at least one cubemap case and no case of
// another feature. Each hook touches only cube-map face targets or cube texture coordinates, so a
// 2D texture (every other feature's) passes through untouched.
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "client_arrays.hpp"
#include "fault_effects.hpp"
#include "fault_registry.hpp"

namespace glassay::fault_injector {

namespace {

bool is_cube_face(GLenum target) {
    return target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z;
}

GLenum opposite_face(GLenum face) {  // +X <-> -X, +Y <-> -Y, +Z <-> -Z
    return GL_TEXTURE_CUBE_MAP_POSITIVE_X + ((face - GL_TEXTURE_CUBE_MAP_POSITIVE_X) ^ 1);
}

// A driver whose pixel-transfer path of glTexImage2D has the face enum -> slot table with +X
// and -X exchanged: an image given with data lands on the opposite face; storage allocated
// without data (pixels NULL, then filled by TexSubImage2D) goes where it belongs.
void swap_x_faces(Next<ep::glTexImage2D> next, GLenum target, GLint level, GLint internalformat,
                  GLsizei width, GLsizei height, GLint border, GLenum format, GLenum type,
                  const void* pixels) {
    if (pixels &&
        (target == GL_TEXTURE_CUBE_MAP_POSITIVE_X || target == GL_TEXTURE_CUBE_MAP_NEGATIVE_X))
        target = opposite_face(target);
    next(target, level, internalformat, width, height, border, format, type, pixels);
}

// A driver that computes the slot of a face's mip level with the face's low bit dropped for
// levels above the base: every level >= 1 lands on the opposite face.
void swap_faces_of_mip_levels(Next<ep::glTexImage2D> next, GLenum target, GLint level,
                              GLint internalformat, GLsizei width, GLsizei height, GLint border,
                              GLenum format, GLenum type, const void* pixels) {
    if (is_cube_face(target) && level >= 1) target = opposite_face(target);
    next(target, level, internalformat, width, height, border, format, type, pixels);
}

// The -rz row of table 3.19 implemented as sc = +rx: every -Z lookup lands at s mirrored, which
// is the same as storing the -Z image mirrored in s.
void mirror_s(int n, int& i, int&) {
    i = n - 1 - i;
}

// The +ry row of table 3.19 with sc and tc exchanged (sc = rz, tc = rx): the same as storing the
// +Y image transposed.
void transpose(int, int& i, int& j) {
    std::swap(i, j);
}

// A wrong row of table 3.19 for `face`: texel (i, j) of the face's stored image comes from source
// texel map(i, j). Other targets, and images not RGBA / UNSIGNED_BYTE, pass unchanged.
template <GLenum face, void (*map)(int n, int& i, int& j)>
void remap_face(Next<ep::glTexImage2D> next, GLenum target, GLint level, GLint internalformat,
                GLsizei width, GLsizei height, GLint border, GLenum format, GLenum type,
                const void* pixels) {
    if (target != face || !pixels || format != GL_RGBA || type != GL_UNSIGNED_BYTE ||
        width != height)
        return next(target, level, internalformat, width, height, border, format, type, pixels);
    GLint alignment = 4;
    if (auto get = next.real<ep::glGetIntegerv>()) get(GL_UNPACK_ALIGNMENT, &alignment);
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    const std::size_t stride = (row + alignment - 1) / alignment * alignment;
    const auto* src = static_cast<const unsigned char*>(pixels);
    std::vector<unsigned char> out(stride * height);
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            int si = i, sj = j;
            map(width, si, sj);
            std::memcpy(&out[j * stride + i * 4], &src[sj * stride + si * 4], 4);
        }
    next(target, level, internalformat, width, height, border, format, type, out.data());
}

// Ties resolved per vertex rather than as a function of the direction: where two magnitudes of a
// vertex's (s t r) are equal and largest, the driver nudges one of them, toward alternating axes
// from vertex to vertex, so fragments of one tied direction land on different faces.
std::atomic<unsigned> tie_vertex_count{0};

void break_tie(GLfloat c[3]) {
    const float m = std::fmax(std::fabs(c[0]), std::fmax(std::fabs(c[1]), std::fabs(c[2])));
    int tied[3], n = 0;
    for (int a = 0; a < 3; ++a)
        if (m > 0 && std::fabs(c[a]) == m) tied[n++] = a;
    if (n >= 2) {
        const int a = tied[tie_vertex_count.fetch_add(1, std::memory_order_relaxed) % n];
        c[a] *= 1.0f + 1.0f / 4096;
    }
}

void inconsistent_ties(Next<ep::glTexCoord3f> next, GLfloat s, GLfloat t, GLfloat r) {
    GLfloat c[3] = {s, t, r};
    break_tie(c);
    next(c[0], c[1], c[2]);
}

// The same on ES 1.1: each vertex of a drawn (s t r) array, with a cube map enabled.
void inconsistent_ties_es(Next<ep::glDrawArrays> next, GLenum mode, GLint first, GLsizei count) {
    const FloatArray tc =
        cube_map_enabled(next) && es_context(next) ? tex_coord_array(next) : FloatArray{};
    if (!tc || tc.size != 3 || first < 0 || count <= 0) return next(mode, first, count);
    std::vector<float> coords(std::size_t(first + count) * 3);
    for (GLint k = first; k < first + count; ++k) {
        float* c = &coords[std::size_t(k) * 3];
        std::memcpy(c, tc.at(k), 3 * sizeof(float));
        break_tie(c);
    }
    draw_with_tex_coords(next, tc, 3, coords, mode, first, count);
}

// REFLECTION_MAP computed as r = u - nf (nf . u), without the factor 2. With NORMALIZE off the
// driver uses nf as given, so shrinking each normal of a primitive drawn under REFLECTION_MAP
// texgen by 1/sqrt(2) produces exactly that bug. glBegin decides, outside Begin/End where
// queries are allowed, whether the primitive's normals are affected; the state belongs to the
// current context, so nothing carries over to the next case.
std::atomic<bool> reflection_primitive{false};

void note_reflection_primitive(Next<ep::glBegin> next, GLenum mode) {
    auto get = next.real<ep::glGetTexGeniv>();
    auto enabled = next.real<ep::glIsEnabled>();
    GLint gen = 0;
    if (get) get(GL_S, GL_TEXTURE_GEN_MODE, &gen);
    reflection_primitive.store(enabled && enabled(GL_TEXTURE_GEN_S) && gen == GL_REFLECTION_MAP,
                               std::memory_order_relaxed);
    next(mode);
}

void end_reflection_primitive(Next<ep::glEnd> next) {
    next();
    reflection_primitive.store(false, std::memory_order_relaxed);
}

void reflection_without_factor_2(Next<ep::glNormal3f> next, GLfloat x, GLfloat y, GLfloat z) {
    if (reflection_primitive.load(std::memory_order_relaxed)) {
        const float k = 0.70710678f;
        x *= k, y *= k, z *= k;
    }
    next(x, y, z);
}

// The same on ES 1.1: the normal array of a draw under REFLECTION_MAP_OES texgen, shrunk.
void reflection_without_factor_2_es(Next<ep::glDrawArrays> next, GLenum mode, GLint first,
                                    GLsizei count) {
    const FloatArray na = es_context(next) && es_texgen_mode(next) == GL_REFLECTION_MAP
                              ? normal_array(next)
                              : FloatArray{};
    if (!na || first < 0 || count <= 0) return next(mode, first, count);
    std::vector<float> normals(std::size_t(first + count) * 3);
    for (GLint k = first; k < first + count; ++k)
        for (int c = 0; c < 3; ++c) normals[std::size_t(k) * 3 + c] = na.at(k)[c] * 0.70710678f;
    draw_with_normals(next, na, normals, mode, first, count);
}

// NORMAL_MAP returning the eye-space vertex position instead of the normal: as if the mode were
// EYE_LINEAR with planes that pick xe, ye, ze. EYE_PLANE is multiplied by the inverse modelview
// when it is set (glspec21 2.11.4), so the plane for coordinate c is row c of the modelview.
void normal_map_eye_position(Next<ep::glTexGeni> next, GLenum coord, GLenum pname, GLint param) {
    auto getf = next.real<ep::glGetFloatv>();
    auto planes = next.real<ep::glTexGenfv>();
    if (pname != GL_TEXTURE_GEN_MODE || param != GL_NORMAL_MAP || coord < GL_S || coord > GL_R ||
        !getf || !planes)
        return next(coord, pname, param);
    GLfloat m[16];
    getf(GL_MODELVIEW_MATRIX, m);
    const int c = static_cast<int>(coord - GL_S);
    const GLfloat plane[4] = {m[c], m[4 + c], m[8 + c], m[12 + c]};
    next(coord, pname, GL_EYE_LINEAR);
    planes(coord, GL_EYE_PLANE, plane);
}

// The same on ES 1.1, which has no EYE_LINEAR to switch to: under NORMAL_MAP_OES texgen each
// normal n is replaced by M^T (M p + t), M the modelview's upper 3x3 and t its translation, so
// that nf = M^-T n is the eye-space position M p + t itself (2.11.3; with NORMALIZE on, its
// direction, which is all a cube map looks up).
void normal_map_eye_position_es(Next<ep::glDrawArrays> next, GLenum mode, GLint first,
                                GLsizei count) {
    auto getf = next.real<ep::glGetFloatv>();
    const bool on = getf && es_context(next) && es_texgen_mode(next) == GL_NORMAL_MAP;
    const FloatArray na = on ? normal_array(next) : FloatArray{};
    const FloatArray va = na ? vertex_array(next) : FloatArray{};
    if (!va || va.size < 2 || first < 0 || count <= 0) return next(mode, first, count);
    GLfloat m[16];
    getf(GL_MODELVIEW_MATRIX, m);
    std::vector<float> normals(std::size_t(first + count) * 3);
    for (GLint k = first; k < first + count; ++k) {
        const float* p = va.at(k);
        const float z = va.size >= 3 ? p[2] : 0.f;
        float e[3];
        for (int r = 0; r < 3; ++r) e[r] = m[r] * p[0] + m[4 + r] * p[1] + m[8 + r] * z + m[12 + r];
        for (int c = 0; c < 3; ++c)  // row c of M^T is column c of M
            normals[std::size_t(k) * 3 + c] =
                m[c * 4] * e[0] + m[c * 4 + 1] * e[1] + m[c * 4 + 2] * e[2];
    }
    draw_with_normals(next, na, normals, mode, first, count);
}

// SPHERE_MAP with m = 2 sqrt(rx^2 + ry^2 + rz^2), the +1 dropped: for the unit r of unit normals
// that is s = rx/2 + 1/2, t = ry/2 + 1/2, which REFLECTION_MAP followed by a texture matrix
// scaling by 1/2 and translating by 1/2 computes exactly.
void sphere_map_without_plus_one(Next<ep::glTexGeni> next, GLenum coord, GLenum pname,
                                 GLint param) {
    if (pname != GL_TEXTURE_GEN_MODE || param != GL_SPHERE_MAP || (coord != GL_S && coord != GL_T))
        return next(coord, pname, param);
    next(coord, pname, GL_REFLECTION_MAP);
    auto get = next.real<ep::glGetIntegerv>();
    auto matrixMode = next.real<ep::glMatrixMode>();
    auto load = next.real<ep::glLoadMatrixf>();
    if (!get || !matrixMode || !load) return;
    GLint previous = GL_MODELVIEW;
    get(GL_MATRIX_MODE, &previous);
    static const GLfloat half[16] = {0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 1, 0, 0.5f, 0.5f, 0, 1};
    matrixMode(GL_TEXTURE);
    load(half);
    matrixMode(static_cast<GLenum>(previous));
}

// Cube completeness judged by +X alone: a face specified with another size or internal format
// than +X at that level is silently stored with +X's (contents undefined), so the texture is
// complete and samples where the spec demands texturing act as disabled. +X's last
// specification per level is remembered (constant-initialized atomics: no constructor needed).
constexpr int kTrackedLevels = 16;
std::atomic<int> pos_x_size[kTrackedLevels] = {};
std::atomic<int> pos_x_format[kTrackedLevels] = {};

void completeness_by_pos_x(Next<ep::glTexImage2D> next, GLenum target, GLint level,
                           GLint internalformat, GLsizei width, GLsizei height, GLint border,
                           GLenum format, GLenum type, const void* pixels) {
    if (!is_cube_face(target) || level < 0 || level >= kTrackedLevels || width != height)
        return next(target, level, internalformat, width, height, border, format, type, pixels);
    if (target == GL_TEXTURE_CUBE_MAP_POSITIVE_X) {
        pos_x_size[level].store(width, std::memory_order_relaxed);
        pos_x_format[level].store(internalformat, std::memory_order_relaxed);
        next(target, level, internalformat, width, height, border, format, type, pixels);
        return;
    }
    const int size = pos_x_size[level].load(std::memory_order_relaxed);
    const int ifmt = pos_x_format[level].load(std::memory_order_relaxed);
    // On ES 1.1 internalformat must equal format (es_full_spec_1.1 3.7.1): +X's base format is
    // then the format too. Desktop's sized formats leave the format as given.
    const bool baseFormat = ifmt == GL_RGBA || ifmt == GL_RGB || ifmt == GL_ALPHA ||
                            ifmt == GL_LUMINANCE || ifmt == GL_LUMINANCE_ALPHA;
    if (size > 0 && (size != width || ifmt != internalformat))
        return next(target, level, ifmt, size, size, border, baseFormat ? GLenum(ifmt) : format,
                    type, nullptr);
    next(target, level, internalformat, width, height, border, format, type, pixels);
}

// Wrap modes of cube maps ignored: every TEXTURE_WRAP_* of TEXTURE_CUBE_MAP is stored as
// CLAMP_TO_EDGE, as a driver that hard-wires the cube sampler's wrap does.
void cube_wrap_forced_clamp_to_edge(Next<ep::glTexParameteri> next, GLenum target, GLenum pname,
                                    GLint param) {
    if (target == GL_TEXTURE_CUBE_MAP &&
        (pname == GL_TEXTURE_WRAP_S || pname == GL_TEXTURE_WRAP_T || pname == GL_TEXTURE_WRAP_R))
        param = GL_CLAMP_TO_EDGE;
    next(target, pname, param);
}

// Enable(TEXTURE_CUBE_MAP_SEAMLESS) never reaches the sampler: the faces are filtered with
// their wrap modes as if it were disabled.
void cube_seamless_ignored(Next<ep::glEnable> next, GLenum cap) {
    if (cap == GL_TEXTURE_CUBE_MAP_SEAMLESS) return;
    next(cap);
}

// Seamless filtering implemented as REPEAT within the face: the texels beyond an edge come from
// the face's opposite edge instead of the neighbouring face. The bound cube map's wraps are set
// to REPEAT when seamless filtering is enabled.
void cube_seamless_as_repeat(Next<ep::glEnable> next, GLenum cap) {
    if (cap != GL_TEXTURE_CUBE_MAP_SEAMLESS) return next(cap);
    if (auto param = next.real<ep::glTexParameteri>()) {
        param(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_REPEAT);
        param(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_REPEAT);
    }
}

// Seamless filtering always on for cube maps (as on hardware whose cube sampler has no
// non-seamless mode), whatever TEXTURE_CUBE_MAP_SEAMLESS says: each primitive drawn with
// TEXTURE_CUBE_MAP enabled is filtered across faces.
void cube_seamless_always(Next<ep::glBegin> next, GLenum mode) {
    auto enabled = next.real<ep::glIsEnabled>();
    auto enable = next.real<ep::glEnable>();
    if (enabled && enable && enabled(GL_TEXTURE_CUBE_MAP)) enable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    next(mode);
}

// Cube coordinates interpolated affinely in window space, ignoring clip w. Each vertex's
// (s t r) is sent as (s w, t w, r w, w): a GL interpolating perspective-correctly then yields
// the affine interpolation of the direction. w comes from the matrices current at glBegin
// (queries are not allowed inside Begin/End), only while TEXTURE_CUBE_MAP is enabled.
std::atomic<bool> affine_primitive{false};
std::atomic<float> affine_w_row[4] = {};  // row 3 of projection * modelview
std::atomic<float> affine_coord[3] = {};

void affine_begin(Next<ep::glBegin> next, GLenum mode) {
    auto enabled = next.real<ep::glIsEnabled>();
    auto getf = next.real<ep::glGetFloatv>();
    const bool on = enabled && getf && enabled(GL_TEXTURE_CUBE_MAP);
    if (on) {
        GLfloat mv[16], p[16];
        getf(GL_MODELVIEW_MATRIX, mv);
        getf(GL_PROJECTION_MATRIX, p);
        for (int c = 0; c < 4; ++c) {  // column-major: element (row 3, col c) of p * mv
            float v = 0;
            for (int k = 0; k < 4; ++k) v += p[k * 4 + 3] * mv[c * 4 + k];
            affine_w_row[c].store(v, std::memory_order_relaxed);
        }
    }
    affine_primitive.store(on, std::memory_order_relaxed);
    next(mode);
}

void affine_end(Next<ep::glEnd> next) {
    next();
    affine_primitive.store(false, std::memory_order_relaxed);
}

void affine_tex_coord(Next<ep::glTexCoord3f> next, GLfloat s, GLfloat t, GLfloat r) {
    affine_coord[0].store(s, std::memory_order_relaxed);
    affine_coord[1].store(t, std::memory_order_relaxed);
    affine_coord[2].store(r, std::memory_order_relaxed);
    next(s, t, r);
}

void affine_vertex(Next<ep::glVertex3f> next, GLfloat x, GLfloat y, GLfloat z) {
    auto coord4 = next.real<ep::glTexCoord4f>();
    if (affine_primitive.load(std::memory_order_relaxed) && coord4) {
        const float w = affine_w_row[0].load(std::memory_order_relaxed) * x +
                        affine_w_row[1].load(std::memory_order_relaxed) * y +
                        affine_w_row[2].load(std::memory_order_relaxed) * z +
                        affine_w_row[3].load(std::memory_order_relaxed);
        if (w > 0)
            coord4(affine_coord[0].load(std::memory_order_relaxed) * w,
                   affine_coord[1].load(std::memory_order_relaxed) * w,
                   affine_coord[2].load(std::memory_order_relaxed) * w, w);
    }
    next(x, y, z);
}

// The same on ES 1.1: the (s t r) array of a draw with a cube map enabled becomes
// (s w, t w, r w, w), w from the vertex array and the current matrices.
void affine_es(Next<ep::glDrawArrays> next, GLenum mode, GLint first, GLsizei count) {
    auto getf = next.real<ep::glGetFloatv>();
    const bool on = getf && cube_map_enabled(next) && es_context(next);
    const FloatArray tc = on ? tex_coord_array(next) : FloatArray{};
    const FloatArray va = tc && tc.size == 3 ? vertex_array(next) : FloatArray{};
    if (!va || va.size < 2 || first < 0 || count <= 0) return next(mode, first, count);
    GLfloat mv[16], p[16], row[4];
    getf(GL_MODELVIEW_MATRIX, mv);
    getf(GL_PROJECTION_MATRIX, p);
    for (int c = 0; c < 4; ++c) {  // column-major: element (row 3, col c) of p * mv
        row[c] = 0;
        for (int k = 0; k < 4; ++k) row[c] += p[k * 4 + 3] * mv[c * 4 + k];
    }
    std::vector<float> coords(std::size_t(first + count) * 4);
    for (GLint k = first; k < first + count; ++k) {
        const float* v = va.at(k);
        const float z = va.size >= 3 ? v[2] : 0.f, vw = va.size >= 4 ? v[3] : 1.f;
        float w = row[0] * v[0] + row[1] * v[1] + row[2] * z + row[3] * vw;
        if (w <= 0) w = 1;
        float* out = &coords[std::size_t(k) * 4];
        for (int c = 0; c < 3; ++c) out[c] = tc.at(k)[c] * w;
        out[3] = w;
    }
    draw_with_tex_coords(next, tc, 4, coords, mode, first, count);
}

// The cube proxy checks nothing: PROXY_TEXTURE_CUBE_MAP reads back whatever size was asked
// for, even beyond MAX_CUBE_MAP_TEXTURE_SIZE, as though it were supported.
std::atomic<int> proxy_cube_size{0};

void proxy_record_size(Next<ep::glTexImage2D> next, GLenum target, GLint level,
                       GLint internalformat, GLsizei width, GLsizei height, GLint border,
                       GLenum format, GLenum type, const void* pixels) {
    if (target == GL_PROXY_TEXTURE_CUBE_MAP)
        proxy_cube_size.store(width, std::memory_order_relaxed);
    next(target, level, internalformat, width, height, border, format, type, pixels);
}

void proxy_report_size(Next<ep::glGetTexLevelParameteriv> next, GLenum target, GLint level,
                       GLenum pname, GLint* params) {
    next(target, level, pname, params);
    if (target == GL_PROXY_TEXTURE_CUBE_MAP && params &&
        (pname == GL_TEXTURE_WIDTH || pname == GL_TEXTURE_HEIGHT))
        *params = proxy_cube_size.load(std::memory_order_relaxed);
}

}  // namespace

std::span<const Fault> cubemap_faults() {
    // Function-local statics: built on first use, which may come before constructors run.
    static const Hook swap_x_hooks[] = {hook<ep::glTexImage2D>(&swap_x_faces)};
    static const Hook mip_hooks[] = {hook<ep::glTexImage2D>(&swap_faces_of_mip_levels)};
    static const Hook sign_hooks[] = {
        hook<ep::glTexImage2D>(&remap_face<GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, mirror_s>)};
    static const Hook transpose_hooks[] = {
        hook<ep::glTexImage2D>(&remap_face<GL_TEXTURE_CUBE_MAP_POSITIVE_Y, transpose>)};
    static const Hook tie_hooks[] = {hook<ep::glTexCoord3f>(&inconsistent_ties),
                                     hook<ep::glDrawArrays>(&inconsistent_ties_es)};
    static const Hook factor_hooks[] = {hook<ep::glBegin>(&note_reflection_primitive),
                                        hook<ep::glEnd>(&end_reflection_primitive),
                                        hook<ep::glNormal3f>(&reflection_without_factor_2),
                                        hook<ep::glDrawArrays>(&reflection_without_factor_2_es)};
    static const Hook normal_map_hooks[] = {hook<ep::glTexGeni>(&normal_map_eye_position),
                                            hook<ep::glDrawArrays>(&normal_map_eye_position_es)};
    static const Hook sphere_hooks[] = {hook<ep::glTexGeni>(&sphere_map_without_plus_one)};
    static const Hook completeness_hooks[] = {hook<ep::glTexImage2D>(&completeness_by_pos_x)};
    static const Hook wrap_hooks[] = {hook<ep::glTexParameteri>(&cube_wrap_forced_clamp_to_edge)};
    static const Hook seamless_ignored_hooks[] = {hook<ep::glEnable>(&cube_seamless_ignored)};
    static const Hook seamless_repeat_hooks[] = {hook<ep::glEnable>(&cube_seamless_as_repeat)};
    static const Hook seamless_always_hooks[] = {hook<ep::glBegin>(&cube_seamless_always)};
    static const Hook affine_hooks[] = {
        hook<ep::glBegin>(&affine_begin), hook<ep::glEnd>(&affine_end),
        hook<ep::glTexCoord3f>(&affine_tex_coord), hook<ep::glVertex3f>(&affine_vertex),
        hook<ep::glDrawArrays>(&affine_es)};
    static const Hook proxy_hooks[] = {hook<ep::glTexImage2D>(&proxy_record_size),
                                       hook<ep::glGetTexLevelParameteriv>(&proxy_report_size)};
    static const Fault faults[] = {
        {"cube-faces-swapped-x",
         "glTexImage2D with data stores TEXTURE_CUBE_MAP_POSITIVE_X into -X and -X into +X",
         swap_x_hooks},
        {"cube-mip-levels-opposite-face",
         "glTexImage2D of a cube face at mip level >= 1 stores it into the opposite face",
         mip_hooks},
        {"cube-neg-z-sc-sign",
         "table 3.19 row -rz uses sc = +rx instead of -rx (the -Z face is read mirrored in s)",
         sign_hooks},
        {"cube-pos-y-transposed",
         "table 3.19 row +ry exchanges sc and tc (the +Y face is read transposed)",
         transpose_hooks},
        {"cube-ties-inconsistent",
         "equal largest magnitudes in (s,t,r) are broken per vertex toward alternating axes, so "
         "one tied direction samples different faces",
         tie_hooks},
        {"texgen-reflection-no-factor-2",
         "REFLECTION_MAP texgen computes r = u - nf (nf . u), without the factor 2 (seen where "
         "NORMALIZE is off)",
         factor_hooks},
        {"texgen-normal-map-eye-position",
         "NORMAL_MAP texgen yields the eye-space vertex position instead of the eye-space normal",
         normal_map_hooks},
        {"texgen-sphere-map-without-plus-one",
         "SPHERE_MAP texgen uses m = 2 sqrt(rx^2 + ry^2 + rz^2), without the +1 on rz",
         sphere_hooks},
        {"cube-completeness-by-pos-x",
         "cube completeness is judged by +X alone: a face of another size or internal format is "
         "stored with +X's, so an incomplete cube map samples",
         completeness_hooks},
        {"cube-wrap-forced-clamp-to-edge",
         "TEXTURE_WRAP_S/T/R of a cube map are stored as CLAMP_TO_EDGE whatever is set "
         "(REPEAT, CLAMP, CLAMP_TO_BORDER ignored at face edges)",
         wrap_hooks},
        {"cube-seamless-ignored",
         "Enable(TEXTURE_CUBE_MAP_SEAMLESS) is ignored: faces are filtered with their wrap modes",
         seamless_ignored_hooks},
        {"cube-seamless-as-repeat",
         "seamless cube filtering takes the texels beyond an edge from the same face's opposite "
         "edge (REPEAT) instead of the neighbouring face",
         seamless_repeat_hooks},
        {"cube-seamless-always",
         "cube maps are always filtered seamlessly, even with TEXTURE_CUBE_MAP_SEAMLESS disabled",
         seamless_always_hooks},
        {"cube-coords-affine",
         "cube (s,t,r) are interpolated affinely in window space, ignoring clip w (no "
         "perspective correction)",
         affine_hooks},
        {"cube-proxy-accepts-any-size",
         "PROXY_TEXTURE_CUBE_MAP reads back any requested size as supported, even beyond "
         "MAX_CUBE_MAP_TEXTURE_SIZE",
         proxy_hooks},
    };
    return faults;
}

}  // namespace glassay::fault_injector
