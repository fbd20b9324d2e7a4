#pragma once
// One triangle in 2D homogeneous window coordinates (Olano and Greer, "Triangle scan conversion
// using 2D homogeneous coordinates", 1997): with M = [x_i; y_i; w_i] (window x and y scaled by
// w), u = M^-1 (X, Y, 1) at a pixel centre (X, Y) is linear in X and Y, the pixel lies on the
// visible (w > 0) part of the triangle exactly when every u_i > 0, and z/w there is u . z.
// This handles vertices behind the eye without clipping them, the way the GL's clipped polygon
// covers the screen (glspec21 2.12 clipping, 3.5.1 polygon rasterization).
#include <array>

#include <glm/glm.hpp>

namespace glassay::reference::stencil {

// A linear function a*X + b*Y + c of window coordinates.
struct Plane {
    double a = 0, b = 0, c = 0;
    double at(double x, double y) const { return a * x + b * y + c; }
    double gradient() const;
};

class HomogeneousTriangle {
  public:
    // `clip` points at three clip-space vertices; the viewport is (0, 0, width, height) and the
    // depth range [0, 1].
    HomogeneousTriangle(const glm::vec4* clip, int width, int height);

    double determinant() const { return det_; }
    bool degenerate() const { return degenerate_; }
    // Edge functions scaled to signed distances in pixels (positive inside).
    const std::array<Plane, 3>& edges() const { return edges_; }
    // Window depth, 0.5 * z/w + 0.5, as a function of the pixel centre (before any clamp).
    const Plane& depth() const { return depth_; }
    // Pixel bounds that contain every covered centre, clamped to the viewport, inclusive.
    int x0, y0, x1, y1;
    // max |window z| over the vertices in front of the eye, at least 1: scales the float error
    // of the GL's depth interpolation.
    double depthMagnitude = 1;

  private:
    double det_ = 0;
    bool degenerate_ = false;
    std::array<Plane, 3> edges_;
    Plane depth_;
};

}  // namespace glassay::reference::stencil
