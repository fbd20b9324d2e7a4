#pragma once
// What dot3.shader draws and expects: a window-filling quad of 2 x 2 cells, the 64 x 64 normal
// map fetched texel by texel (texelFetch at gl_FragCoord, tiled, so no texture coordinate
// rounding enters), and the light vector of the case. Shared between the GLSL sources, the draw
// and the reference, so the three cannot drift apart.
#include <string>
#include <vector>

#include "core/byte_bounds.hpp"
#include "harness/case.hpp"
#include "harness/gl/program.hpp"
#include "reference/dot3/cube_map.hpp"
#include "reference/dot3/raster.hpp"
#include "reference/dot3/shader_precision.hpp"

namespace glassay::cases::dot3 {

enum class ShaderLight {
    Uniform,       // a uniform, a different one per quadrant
    Interpolated,  // per-vertex unit vectors to a point light, interpolated (they shorten)
    CubeMap,       // the interpolated vectors looked up in a normalization cube map
};

class ShaderScene {
  public:
    ShaderScene(int width, int height, ShaderLight light);

    std::string vertexSource(const CaseContext& ctx) const;
    // `precision`: "highp" or "mediump", the fragment shader's default float precision (on the
    // core profile it is declared too, and has no effect: GLSL 4.60 4.7).
    std::string fragmentSource(const CaseContext& ctx, const char* precision, bool rgba) const;

    // In the render phase; returns the color buffer read back.
    core::Image8 render(CaseContext& ctx, const gl::Program& program) const;

    // The bytes allowed at every pixel with every operation at `p`.
    core::ByteBounds bounds(reference::dot3::ShaderPrecision p, bool rgba) const;

  private:
    int width_, height_;
    ShaderLight light_;
    core::Image8 normals_;
    reference::dot3::CubeMap cube_;
    reference::dot3::Mesh mesh_;  // window coordinates; texcoords hold the vertex light vectors
    std::vector<glm::vec3> quadrantLights_;

    // The light vector at a pixel as the shader holds it at `p`, and its exact value.
    struct LightSample {
        reference::dot3::Vec3Interval held;
        glm::dvec3 exact;
    };
    LightSample lightAt(const reference::dot3::MeshIndex* index, int x, int y,
                        const reference::dot3::ShaderDot3& dot3) const;
};

}  // namespace glassay::cases::dot3
