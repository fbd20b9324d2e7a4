// The dot3 faults of the rasterizer: how the primary color reaches the fragments (flat shading's
// provoking vertex, perspective-correct interpolation). They change the draw itself, not the
// texture environment, and only while some unit is in TEXTURE_ENV_MODE COMBINE.
#include <array>
#include <cstddef>
#include <vector>

#include "faults_dot3.hpp"

namespace glassay::fault_injector::dot3 {

namespace {

// Whether some unit's environment is COMBINE: these faults keep to the texture-environment draws
// of this family, so other features' fixed-function draws are left alone.
bool anyCombineUnit(const GlCalls& gl) {
    GLint active = GL_TEXTURE0, units = 1;
    gl.getIntegerv(GL_ACTIVE_TEXTURE, &active);
    gl.getIntegerv(GL_MAX_TEXTURE_UNITS, &units);
    bool any = false;
    for (int u = 0; u < units && u < kMaxUnits && !any; ++u) {
        gl.activeTexture(GL_TEXTURE0 + u);
        GLint mode = 0;
        gl.getTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
        any = mode == GL_COMBINE;
    }
    gl.activeTexture(static_cast<GLenum>(active));
    return any;
}

// A rasterizer that takes the first vertex of each independent triangle for flat shading (the
// Direct3D convention) instead of the third (glspec21 table 2.12). Imitated by drawing every
// triangle with its vertices turned one place, (v1, v2, v0): the same triangle, same winding,
// whose third vertex is the application's first.
void flatFirstVertex(Next<ep::glDrawArrays> next, GLenum mode, GLint first, GLsizei count) {
    const GlCalls gl = calls(next);
    const auto drawElements = next.real<ep::glDrawElements>();
    GLint shade = GL_SMOOTH, elementBuffer = 0;
    if (gl.ok()) {
        gl.getIntegerv(GL_SHADE_MODEL, &shade);
        gl.getIntegerv(GL_ELEMENT_ARRAY_BUFFER_BINDING, &elementBuffer);
    }
    if (!gl.ok() || !drawElements || mode != GL_TRIANGLES || shade != GL_FLAT ||
        elementBuffer != 0 || count < 3 || !anyCombineUnit(gl))
        return next(mode, first, count);
    std::vector<GLuint> order;
    for (GLsizei i = 0; i + 2 < count; i += 3)
        for (int k : {1, 2, 0}) order.push_back(static_cast<GLuint>(first + i + k));
    drawElements(GL_TRIANGLES, static_cast<GLsizei>(order.size()), GL_UNSIGNED_INT, order.data());
}

// A rasterizer that interpolates colors linearly in window coordinates under a perspective
// projection (the shortcut PERSPECTIVE_CORRECTION_HINT once allowed; glspec21 3.5.1 equation 3.8
// and appendix J.5 forbid it), while texture coordinates stay perspective-correct. Imitated by
// projecting the vertices on the CPU (clip w 1 for every vertex, identity matrices), so colors
// interpolate linearly, and sending each texture coordinate as (s, t, r, q) / w, which the GL's
// division by q turns back into perspective-correct coordinates.
struct Matrix {
    GLfloat m[16];
    void apply(const GLfloat in[4], GLfloat out[4]) const {
        for (int r = 0; r < 4; ++r)
            out[r] = m[r] * in[0] + m[4 + r] * in[1] + m[8 + r] * in[2] + m[12 + r] * in[3];
    }
};

struct ClientArray {
    GLint size = 4, type = GL_FLOAT, stride = 0;
    void* pointer = nullptr;
    // Component k of element i, with the GL's defaults for absent components.
    GLfloat at(GLint i, int k) const {
        if (k >= size) return k == 3 ? 1.f : 0.f;
        const auto* base = static_cast<const unsigned char*>(pointer);
        const GLsizei step = stride ? stride : static_cast<GLsizei>(size * sizeof(GLfloat));
        return reinterpret_cast<const GLfloat*>(base + static_cast<std::size_t>(i) * step)[k];
    }
};

// Vertices first .. first + count - 1 through the modelview and projection matrices: their
// normalized device coordinates (w 1) and 1 / clip w.
void projectVertices(const ClientArray& vertex, const Matrix& view, const Matrix& proj, GLint first,
                     GLsizei count, std::vector<GLfloat>& ndc, std::vector<GLfloat>& invW) {
    for (GLint i = first; i < first + count; ++i) {
        const GLfloat in[4] = {vertex.at(i, 0), vertex.at(i, 1), vertex.at(i, 2), vertex.at(i, 3)};
        GLfloat eye[4], clip[4];
        view.apply(in, eye);
        proj.apply(eye, clip);
        invW[i] = 1.f / clip[3];
        for (int k = 0; k < 3; ++k) ndc[4 * i + k] = clip[k] * invW[i];
        ndc[4 * i + 3] = 1.f;
    }
}

void colorScreenLinear(Next<ep::glDrawArrays> next, GLenum mode, GLint first, GLsizei count) {
    const GlCalls gl = calls(next);
    const auto getFloatv = next.real<ep::glGetFloatv>();
    const auto getPointerv = next.real<ep::glGetPointerv>();
    const auto vertexPointer = next.real<ep::glVertexPointer>();
    const auto texCoordPointer = next.real<ep::glTexCoordPointer>();
    const auto clientActive = next.real<ep::glClientActiveTexture>();
    const auto isEnabled = next.real<ep::glIsEnabled>();
    const auto matrixMode = next.real<ep::glMatrixMode>();
    const auto push = next.real<ep::glPushMatrix>();
    const auto pop = next.real<ep::glPopMatrix>();
    const auto identity = next.real<ep::glLoadIdentity>();
    if (!gl.ok() || !getFloatv || !getPointerv || !vertexPointer || !texCoordPointer ||
        !clientActive || !isEnabled || !matrixMode || !push || !pop || !identity)
        return next(mode, first, count);
    Matrix proj{}, view{};
    getFloatv(GL_PROJECTION_MATRIX, proj.m);
    getFloatv(GL_MODELVIEW_MATRIX, view.m);
    GLint arrayBuffer = 0;
    gl.getIntegerv(GL_ARRAY_BUFFER_BINDING, &arrayBuffer);
    ClientArray vertex;
    gl.getIntegerv(GL_VERTEX_ARRAY_SIZE, &vertex.size);
    gl.getIntegerv(GL_VERTEX_ARRAY_TYPE, &vertex.type);
    gl.getIntegerv(GL_VERTEX_ARRAY_STRIDE, &vertex.stride);
    getPointerv(GL_VERTEX_ARRAY_POINTER, &vertex.pointer);
    const bool perspective = proj.m[11] != 0.f;  // clip w depends on eye z
    if (!perspective || arrayBuffer != 0 || !isEnabled(GL_VERTEX_ARRAY) ||
        vertex.type != GL_FLOAT || !vertex.pointer || first < 0 || count <= 0 ||
        !anyCombineUnit(gl))
        return next(mode, first, count);

    const std::size_t n = static_cast<std::size_t>(first) + static_cast<std::size_t>(count);
    std::vector<GLfloat> ndc(4 * n, 0.f), invW(n, 1.f);
    projectVertices(vertex, view, proj, first, count, ndc, invW);
    GLint clientUnit = GL_TEXTURE0, units = 1;
    gl.getIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &clientUnit);
    gl.getIntegerv(GL_MAX_TEXTURE_COORDS, &units);
    units = units < kMaxUnits ? units : kMaxUnits;
    std::array<ClientArray, kMaxUnits> coords{};
    std::array<std::vector<GLfloat>, kMaxUnits> homogeneous;
    for (int u = 0; u < units; ++u) {
        clientActive(GL_TEXTURE0 + u);
        if (!isEnabled(GL_TEXTURE_COORD_ARRAY)) continue;
        ClientArray& c = coords[u];
        gl.getIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE, &c.size);
        gl.getIntegerv(GL_TEXTURE_COORD_ARRAY_TYPE, &c.type);
        gl.getIntegerv(GL_TEXTURE_COORD_ARRAY_STRIDE, &c.stride);
        getPointerv(GL_TEXTURE_COORD_ARRAY_POINTER, &c.pointer);
        if (c.type != GL_FLOAT || !c.pointer) continue;
        homogeneous[u].assign(4 * n, 0.f);
        for (GLint i = first; i < first + count; ++i)
            for (int k = 0; k < 4; ++k) homogeneous[u][4 * i + k] = c.at(i, k) * invW[i];
        texCoordPointer(4, GL_FLOAT, 0, homogeneous[u].data());
    }
    GLint matrix = GL_MODELVIEW;
    gl.getIntegerv(GL_MATRIX_MODE, &matrix);
    for (GLenum m : {GL_PROJECTION, GL_MODELVIEW}) {
        matrixMode(m);
        push();
        identity();
    }
    vertexPointer(4, GL_FLOAT, 0, ndc.data());
    next(mode, first, count);
    vertexPointer(vertex.size, static_cast<GLenum>(vertex.type), vertex.stride, vertex.pointer);
    for (int u = 0; u < units; ++u) {
        if (homogeneous[u].empty()) continue;
        clientActive(GL_TEXTURE0 + u);
        texCoordPointer(coords[u].size, static_cast<GLenum>(coords[u].type), coords[u].stride,
                        coords[u].pointer);
    }
    clientActive(static_cast<GLenum>(clientUnit));
    for (GLenum m : {GL_PROJECTION, GL_MODELVIEW}) {
        matrixMode(m);
        pop();
    }
    matrixMode(static_cast<GLenum>(matrix));
}

}  // namespace

std::span<const Hook> flatFirstVertexHooks() {
    static const Hook hooks[] = {hook<ep::glDrawArrays>(&flatFirstVertex)};
    return hooks;
}

std::span<const Hook> colorScreenLinearHooks() {
    static const Hook hooks[] = {hook<ep::glDrawArrays>(&colorScreenLinear)};
    return hooks;
}

}  // namespace glassay::fault_injector::dot3
