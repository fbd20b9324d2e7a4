#pragma once
// OpenGL ES 1.1 has no Begin/End, glTexCoord* or glNormal* (es_full_spec_1.1 2.7, 2.8): the
// cubemap cases give ES the same vertices through client arrays and one DrawArrays.
#include <vector>

#include "harness/case.hpp"

namespace glassay::cases::cubemap {

// Separate TRIANGLES vertices: `positionSize` floats of position each, and optionally 3 of
// (s t r) and 3 of normal (left empty: that array is not enabled).
struct TriangleArrays {
    int positionSize = 2;
    std::vector<float> position, texCoord, normal;

    int count() const { return int(position.size()) / positionSize; }
};

// Draws them with DrawArrays(TRIANGLES), enabling only the arrays given and disabling them after.
void drawTriangleArrays(const gl::Api& gl, const TriangleArrays& arrays);

}  // namespace glassay::cases::cubemap
