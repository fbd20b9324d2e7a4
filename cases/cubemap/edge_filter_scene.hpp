#pragma once
// What the edge_filter cases share: the explicit scene drawn with an 8x8 cube map under LINEAR
// and a wrap mode, seamless filtering on or off, and a check of the drawing against allowed
// color intervals made a band of rows at a time.
#include <algorithm>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "analysis/cubemap/filter_check.hpp"
#include "harness/case.hpp"
#include "harness/gl/objects.hpp"
#include "harness/gl/program.hpp"
#include "reference/cubemap/edge_filter.hpp"
#include "reference/cubemap/pixel_expectations.hpp"

namespace glassay::cases::cubemap {

inline constexpr int kEdgeFaceSize = 8;

// How a drawing asks for seamless filtering: not at all; glEnable(TEXTURE_CUBE_MAP_SEAMLESS)
// (ARB_seamless_cube_map, glspec46.core 8.13.1); the texture's own TEXTURE_CUBE_MAP_SEAMLESS
// parameter (ARB_seamless_cubemap_per_texture); or not at all because it is always on (OpenGL
// ES 3, es_spec_3.2 8.13.1).
enum class Seamless { Off, Enable, PerTexture, Always };
inline bool seamlessOn(Seamless s) {
    return s != Seamless::Off;
}

// The explicit scene (six face tiles reaching past every edge and corner, and the tie strip),
// drawn with `tex` holding `img` under LINEAR and `wrap` (border kRampBorder), seamless
// filtering as `seamless` asks; with `program` (glsl_cube.hpp's sampler, texture()) on the
// shader APIs, fixed function where it is null. Returns what each pixel interpolates and sets
// `precision`.
std::shared_ptr<const reference::cubemap::PixelExpectations> drawEdgeScene(
    CaseContext& ctx, const gl::Texture& tex, const reference::cubemap::CubeImages& img,
    reference::cubemap::CubeWrap wrap, Seamless seamless, const gl::Program* program,
    reference::cubemap::SamplePrecision& precision);

// The edge_filter checks (edge_filter.cpp), for the seamless group of the shader APIs too:
// LINEAR without seamless filtering under `wrap`, or with it blended exactly across an edge
// (`wrap` set, to be ignored); and constant zones kept across seams and corners.
Verdict wrapAtFaceEdges(CaseContext& ctx, reference::cubemap::CubeWrap wrap, Seamless seamless,
                        const gl::Program* program = nullptr);
Verdict seamlessAtFaceEdges(CaseContext& ctx, Seamless seamless = Seamless::Enable,
                            const gl::Program* program = nullptr);

// "R,G,B,A" of a pixel, and "R lo..hi, G lo..hi, ..." of an interval, for messages.
std::string rgbaAt(const core::Image8& img, int x, int y);
std::string intervalText(const reference::cubemap::ColorInterval& c);

// Makes the allowed colors a band of rows at a time and checks each band as soon as it is made:
// the whole drawing's intervals (72 bytes a pixel) would be megabytes of fresh memory per case.
// make(x, y, expectation, allowed) fills in a covered pixel's interval or leaves it unchecked.
template <class Make>
analysis::cubemap::FilterCheck checkInBands(CaseContext& ctx, const core::Image8& actual,
                                            const reference::cubemap::PixelExpectations& px,
                                            double tolerance, Make make) {
    namespace ac = analysis::cubemap;
    constexpr int kBandRows = 16;
    const int w = px.width;
    std::vector<ac::AllowedColor> band(size_t(kBandRows) * w);
    ac::FilterCheck check;
    for (int y0 = 0; y0 < px.height; y0 += kBandRows) {
        const int y1 = std::min(px.height, y0 + kBandRows);
        {
            auto t = ctx.phase(Phase::Reference);
            for (int y = y0; y < y1; ++y)
                for (int x = 0; x < w; ++x) {
                    ac::AllowedColor& allowed = band[size_t(y - y0) * w + x];
                    allowed.kind = ac::AllowedColor::Unchecked;  // lo and hi unread then
                    const reference::cubemap::PixelExpect& p = px.at(x, y);
                    if (p.covered) make(x, y, p, allowed);
                }
        }
        auto t = ctx.phase(Phase::Analysis);
        ac::checkFilteredRows(actual, y0, y1, std::span(band).first(size_t(y1 - y0) * w), tolerance,
                              check);
    }
    return check;
}

}  // namespace glassay::cases::cubemap
