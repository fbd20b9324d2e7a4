#pragma once
// The aniso scenes drawn through GLSL on OpenGL ES 3 and the core profile, where there is no
// fixed function: the bands of textured_bands.hpp sampled with textureGrad and the derivatives
// of their affine maps passed explicitly (the footprint is then exactly the one the reference
// uses, whatever derivatives the rasterizer would have formed), and the receding plane of
// reference/aniso/receding_plane.hpp sampled with texture(), its projection a GLM matrix.
#include <optional>
#include <vector>

#include "cases/aniso/textured_bands.hpp"
#include "harness/case.hpp"
#include "harness/gl/program.hpp"
#include "reference/aniso/receding_plane.hpp"

namespace glassay::cases::aniso {

// A full-screen program whose fragment shader computes each band's texture coordinate from
// gl_FragCoord and samples unit 0 with textureGrad(st, dPdx, dPdy), dPdx and dPdy the band's
// map derivatives in texture coordinates (GLSL ES 3.20 8.9.2, 4.60 8.9.2).
class GradientBands {
  public:
    // The program and the band quads; `build` says whether the program built.
    GradientBands(CaseContext& ctx, const std::vector<Band>& bands);
    const gl::ProgramBuild& build() const { return build_; }
    // Draws every band with the bound TEXTURE_2D of base size baseWidth x baseHeight.
    void draw(int baseWidth, int baseHeight) const;

  private:
    CaseContext& ctx_;
    std::vector<Band> bands_;
    gl::ProgramBuild build_;
    std::optional<gl::VertexData> quads_;
};

// The receding plane as geometry: its four corners in plane coordinates (texels), projected by
// a perspective matrix that puts each plane point where RecedingPlane's homography does, and
// texture() of the interpolated coordinate (perspective-correct interpolation, glspec46.core
// 14.6.1, reproduces the homography). The slide is a texture-matrix uniform.
class PerspectivePlane {
  public:
    PerspectivePlane(CaseContext& ctx, const ref::RecedingPlane& plane, int textureSize);
    const gl::ProgramBuild& build() const { return build_; }
    void draw(double slide) const;

  private:
    CaseContext& ctx_;
    int textureSize_;
    gl::ProgramBuild build_;
    std::optional<gl::VertexData> quad_;
};

}  // namespace glassay::cases::aniso
