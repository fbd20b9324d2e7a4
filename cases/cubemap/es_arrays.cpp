#include "cases/cubemap/es_arrays.hpp"

namespace glassay::cases::cubemap {

void drawTriangleArrays(const gl::Api& gl, const TriangleArrays& a) {
    if (a.count() == 0) return;
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.VertexPointer(a.positionSize, GL_FLOAT, 0, a.position.data());
    if (!a.texCoord.empty()) {
        gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
        gl.TexCoordPointer(3, GL_FLOAT, 0, a.texCoord.data());
    }
    if (!a.normal.empty()) {
        gl.EnableClientState(GL_NORMAL_ARRAY);
        gl.NormalPointer(GL_FLOAT, 0, a.normal.data());
    }
    gl.DrawArrays(GL_TRIANGLES, 0, a.count());
    gl.DisableClientState(GL_VERTEX_ARRAY);
    gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
    gl.DisableClientState(GL_NORMAL_ARRAY);
}

}  // namespace glassay::cases::cubemap
