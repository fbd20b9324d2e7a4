#include "cases/cubemap/draw_sphere_mesh.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "cases/common/portable.hpp"
#include "cases/cubemap/es_arrays.hpp"

namespace glassay::cases::cubemap {

void loadSphereView(const gl::Api& gl, const reference::cubemap::SphereView& view) {
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadIdentity();
    if (gl.es())
        gl.Orthof(float(-view.half), float(view.half), float(-view.half), float(view.half), 0.25f,
                  20.f);
    else
        gl.Ortho(-view.half, view.half, -view.half, view.half, 0.25, 20);
    gl.MatrixMode(GL_MODELVIEW);
    const glm::mat4 mv(view.modelview);
    gl.LoadMatrixf(glm::value_ptr(mv));
}

void enableTexgen(const gl::Api& gl, reference::cubemap::CubeTexgen mode) {
    using reference::cubemap::CubeTexgen;
    const GLint glMode = mode == CubeTexgen::ReflectionMap ? GL_REFLECTION_MAP
                         : mode == CubeTexgen::NormalMap   ? GL_NORMAL_MAP
                                                           : GL_SPHERE_MAP;
    // ES 1.1: one glTexGeniOES on TEXTURE_GEN_STR_OES (OES_texture_cube_map 2.11.4); it has no
    // SPHERE_MAP, so no ES case asks for it.
    if (gl.es()) {
        texGenMode(gl, glMode);
        enableTexGen(gl, true);
        return;
    }
    for (GLenum coord : {GL_S, GL_T, GL_R}) {
        if (mode == CubeTexgen::SphereMap && coord == GL_R) continue;
        gl.TexGeni(coord, GL_TEXTURE_GEN_MODE, glMode);
        gl.Enable(GL_TEXTURE_GEN_S + (coord - GL_S));
    }
}

void drawSphereMesh(const gl::Api& gl, const reference::cubemap::SphereMesh& mesh,
                    std::span<const std::array<int, 3>> drawn, double normalScale) {
    if (gl.es()) {
        TriangleArrays a;
        a.positionSize = 3;
        for (const auto& tri : drawn)
            for (int k : tri) {
                const glm::dvec3 n = mesh.normals[k] * normalScale;
                const glm::dvec3 p = mesh.positions[k];
                a.normal.insert(a.normal.end(), {float(n.x), float(n.y), float(n.z)});
                a.position.insert(a.position.end(), {float(p.x), float(p.y), float(p.z)});
            }
        drawTriangleArrays(gl, a);
        return;
    }
    gl.Begin(GL_TRIANGLES);
    for (const auto& tri : drawn)
        for (int k : tri) {
            const glm::dvec3 n = mesh.normals[k] * normalScale;
            const glm::dvec3 p = mesh.positions[k];
            gl.Normal3f(float(n.x), float(n.y), float(n.z));
            gl.Vertex3f(float(p.x), float(p.y), float(p.z));
        }
    gl.End();
}

}  // namespace glassay::cases::cubemap
