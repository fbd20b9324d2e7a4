// LINEAR filtering at the edges of cube faces. Without seamless filtering each face is filtered
// as a 2D image of its own, the wrap modes deciding the texels beyond its edge (glspec21 3.8.6:
// "(s t) is used to find a texture value in the determined face's two-dimensional texture image
// using the rules given in sections 3.8.7 through 3.8.9"). With ARB_seamless_cube_map enabled
// the wrap modes are ignored and those texels come from the neighbouring face; a constant
// neighbourhood must then stay constant across the seam, and at a corner where the three texels
// agree the fourth must agree too.
#include <algorithm>
#include <optional>
#include <span>

#include <fmt/format.h>

#include "analysis/cubemap/filter_check.hpp"
#include "cases/all_cases.hpp"
#include "cases/cubemap/coded_cube.hpp"
#include "harness/gl/objects.hpp"
#include "reference/cubemap/edge_filter.hpp"
#include "reference/cubemap/explicit_scene.hpp"
#include "reference/cubemap/face_selection.hpp"

namespace glassay::cases {

namespace {

namespace rc = reference::cubemap;
namespace ac = analysis::cubemap;

const std::vector<Requirement> kCubeMaps = {{{1, 3}, {}}, {{1, 0}, {"GL_ARB_texture_cube_map"}}};
constexpr int kFaceSize = 8;
// Fixed-point weights: D3D10-class hardware and Mesa's llvmpipe use 8 fractional bits of the
// sample position (GL 2.1 states no precision for them); the position may be off by 2^-8 texel.
constexpr double kWeightSlack = 1.0 / 256;
// Filtered values: each of the two lerp stages may round or truncate to 8 bits (< 1 unit each),
// and the readback may be off by one unit (harmless-readback-ulp): 3 units per channel.
constexpr double kLinearTolerance = 3;
// A neighbourhood of one color filters to that color exactly: only the readback's unit.
constexpr double kConstantTolerance = 1;

GLint glWrap(rc::CubeWrap w) {
    switch (w) {
        case rc::CubeWrap::ClampToEdge:
            return GL_CLAMP_TO_EDGE;
        case rc::CubeWrap::Repeat:
            return GL_REPEAT;
        case rc::CubeWrap::Clamp:
            return GL_CLAMP;
        case rc::CubeWrap::MirroredRepeat:
            return GL_MIRRORED_REPEAT;
        case rc::CubeWrap::ClampToBorder:
            return GL_CLAMP_TO_BORDER;
    }
    return GL_REPEAT;
}

void uploadCube(const gl::Api& gl, const rc::CubeImages& img, rc::CubeWrap wrap,
                const rc::Rgba8& border) {
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int f = 0; f < rc::kFaceCount; ++f)
        gl.TexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA8, img.size, img.size, 0,
                      GL_RGBA, GL_UNSIGNED_BYTE, img.texels[f].data());
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    for (GLenum p : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
        gl.TexParameteri(GL_TEXTURE_CUBE_MAP, p, glWrap(wrap));
    const GLfloat color[4] = {border[0] / 255.f, border[1] / 255.f, border[2] / 255.f,
                              border[3] / 255.f};
    gl.TexParameterfv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BORDER_COLOR, color);
}

// The explicit scene (six face tiles reaching past every edge and corner, and the tie strip),
// drawn with `tex` holding `img` under LINEAR and `wrap` (border kRampBorder), seamless
// filtering on or off; returns what each pixel interpolates.
// The seven cases draw the same scene: the worker's memo keeps what it expects for the next one.
std::shared_ptr<const rc::PixelExpectations> expectScene(CaseContext& ctx,
                                                         const rc::ExplicitScene& scene,
                                                         const rc::SamplePrecision& precision) {
    const MemoKey key = MemoKey("cubemap.expectPixels")
                            .add(ctx.width())
                            .add(ctx.height())
                            .add(scene.triangles)
                            .add(kFaceSize)
                            .add(precision);
    return ctx.memo().get(
        key,
        [&] {
            return rc::expectPixels(ctx.width(), ctx.height(), scene.triangles, kFaceSize,
                                    precision);
        },
        [](const rc::PixelExpectations& e) {
            return e.pixels.size() * sizeof(e.pixels[0]) + e.ranges.size() * sizeof(e.ranges[0]) +
                   e.setups.size() * sizeof(e.setups[0]);
        });
}

std::shared_ptr<const rc::PixelExpectations> drawScene(CaseContext& ctx, const gl::Texture& tex,
                                                       const rc::CubeImages& img, rc::CubeWrap wrap,
                                                       bool seamless,
                                                       rc::SamplePrecision& precision) {
    const auto& gl = ctx.gl;
    {
        auto t = ctx.phase(Phase::Setup);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
        uploadCube(gl, img, wrap, rc::kRampBorder);
        cases::cubemap::setUpCodedDrawing(gl, ctx.width(), ctx.height());
        if (seamless) gl.Enable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    }
    rc::ExplicitScene scene;
    rc::addExplicitPanel(scene, 0, 0, ctx.width(), ctx.height(), 0);
    precision = cases::cubemap::queryPrecision(gl);
    {
        auto t = ctx.phase(Phase::Render);
        cases::cubemap::drawExplicitTriangles(gl, scene.triangles);
    }
    auto t = ctx.phase(Phase::Reference);
    return expectScene(ctx, scene, precision);
}

std::string rgba(const core::Image8& img, int x, int y) {
    return fmt::format("{},{},{},{}", img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2),
                       img.at(x, y, 3));
}

std::string intervalText(const rc::ColorInterval& c) {
    std::string s;
    for (int k = 0; k < 4; ++k)
        s += fmt::format("{}{} {:.1f}..{:.1f}", k ? ", " : "", "RGBA"[k], c.lo[k], c.hi[k]);
    return s;
}

bool contains(const rc::ColorInterval& c, const core::Image8& img, int x, int y, double tol) {
    if (c.empty) return false;
    for (int k = 0; k < 4; ++k)
        if (img.at(x, y, k) < c.lo[k] - tol || img.at(x, y, k) > c.hi[k] + tol) return false;
    return true;
}

// Makes the allowed colors a band of rows at a time and checks each band as soon as it is made:
// the whole drawing's intervals (72 bytes a pixel) would be megabytes of fresh memory per case.
// make(x, y, expectation, allowed) fills in a covered pixel's interval or leaves it unchecked.
template <class Make>
ac::FilterCheck checkInBands(CaseContext& ctx, const core::Image8& actual,
                             const rc::PixelExpectations& px, double tolerance, Make make) {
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
                    const rc::PixelExpect& p = px.at(x, y);
                    if (p.covered) make(x, y, p, allowed);
                }
        }
        auto t = ctx.phase(Phase::Analysis);
        ac::checkFilteredRows(actual, y0, y1, std::span(band).first(size_t(y1 - y0) * w), tolerance,
                              check);
    }
    return check;
}

// Without seamless filtering under `wrap`; or, with `seamless`, exactly as seamless filtering
// must blend across an edge (CLAMP_TO_BORDER set, to be ignored), corners left out.
Verdict wrapAtFaceEdges(CaseContext& ctx, rc::CubeWrap wrap, bool seamless = false) {
    const auto& gl = ctx.gl;
    const rc::CubeImages img = rc::rampCube(kFaceSize);
    gl::Texture tex(gl);
    rc::SamplePrecision precision;
    const auto expected = drawScene(ctx, tex, img, wrap, seamless, precision);
    const rc::PixelExpectations& px = *expected;
    auto interval = [&](const rc::CubeSample& p, rc::CubeWrap mode, bool acrossFaces) {
        return acrossFaces ? rc::linearSeamlessExact(img, p, precision.relative, kWeightSlack)
                           : rc::linearWithoutSeamless(img, mode, rc::kRampBorder, p,
                                                       precision.relative, kWeightSlack);
    };
    const core::Image8 actual = ctx.readColor();
    std::optional<rc::FaceTexels> texels;
    {
        auto t = ctx.phase(Phase::Reference);
        texels = seamless ? rc::FaceTexels::seamless(img)
                          : rc::FaceTexels::wrapped(img, wrap, rc::kRampBorder);
    }
    const ac::FilterCheck check = checkInBands(
        ctx, actual, px, kLinearTolerance,
        [&](int x, int y, const rc::PixelExpect& p, ac::AllowedColor& allowed) {
            const rc::CubeSample sample = px.sample(x, y);
            const rc::ColorInterval c =
                seamless
                    ? rc::linearSeamlessExact(*texels, sample, precision.relative, kWeightSlack)
                    : rc::linearWithoutSeamless(*texels, wrap, sample, precision.relative,
                                                kWeightSlack);
            if (c.empty) return;  // a corner under seamless filtering
            allowed.kind = p.mayBeEmpty ? ac::AllowedColor::MayBeEmpty : ac::AllowedColor::Checked;
            allowed.lo = c.lo, allowed.hi = c.hi;
        });
    std::size_t edgePixels = 0;
    {
        auto t = ctx.phase(Phase::Analysis);
        for (size_t k = 0; k < px.pixels.size(); ++k) {
            const rc::PixelExpect& p = px.pixels[k];
            if (!p.covered) continue;
            // A texel beyond the face edge takes part: the NEAREST range touches the edge texel
            // and the sample position lies outside the outer texel centers.
            for (const rc::TexelRange& r : px.allowed(p).faces) {
                if (r.iMin == 0 || r.iMax == kFaceSize - 1 || r.jMin == 0 ||
                    r.jMax == kFaceSize - 1) {
                    ++edgePixels;
                    break;
                }
            }
        }
    }
    ctx.savePng("actual", actual);
    ctx.savePng("error", check.errorMap);
    const std::string rule =
        seamless ? "LINEAR with TEXTURE_CUBE_MAP_SEAMLESS (WRAP CLAMP_TO_BORDER, to be ignored)"
                 : fmt::format("LINEAR, TEXTURE_WRAP_S/T = {}", rc::wrapName(wrap));
    const char* model = seamless ? "blended across the edge from the neighbouring face"
                                 : "filtered as its own 2D image";
    const char* source =
        seamless ? "ARB_seamless_cube_map, Seamless Cube Map Filtering"
                 : "glspec21 3.8.6 (the selected face's image), 3.8.7 (wrap modes), 3.8.8 (LINEAR)";
    Verdict v;
    if (check.errors == 0) {
        v = Verdict::pass(fmt::format(
            "{}: all {} pixels lie within the bilinear interval of their face {} ({} sample the "
            "outer texels)",
            rule, check.checked, model, edgePixels));
    } else {
        const int x = check.firstX, y = check.firstY;
        const rc::PixelExpect& p = px.at(x, y);
        const rc::CubeSample sample = px.sample(x, y);
        // Which other rule the first wrong pixel fits: what a driver developer looks for.
        std::string hint;
        for (rc::CubeWrap other : rc::kCubeWraps) {
            if (other == wrap && !seamless) continue;
            if (contains(interval(sample, other, false), actual, x, y, kLinearTolerance)) {
                hint = fmt::format("; it is what {}WRAP {} gives",
                                   seamless ? "filtering without seamless, " : "",
                                   rc::wrapName(other));
                break;
            }
        }
        if (hint.empty() && !seamless &&
            contains(interval(sample, wrap, true), actual, x, y, kLinearTolerance))
            hint = "; it is what seamless filtering gives, which is disabled";
        const int blue = actual.at(x, y, 2);
        if (hint.empty() && !seamless && (blue - 20) % 40 > 3 && (blue - 20) % 40 < 37 &&
            wrap != rc::CubeWrap::Clamp && wrap != rc::CubeWrap::ClampToBorder)
            hint = fmt::format(
                "; blue {} lies between the face codes (20 + 40 face): texels of another face "
                "were blended in, as seamless filtering does, which is disabled",
                blue);
        v = Verdict::fail(fmt::format(
            "{}: {} of {} pixels lie outside the interval of their face {}, by up to {:.1f} units "
            "beyond the {} unit tolerance (first at {},{}, face {}, direction {}: RGBA {}, "
            "allowed {}){}; {}",
            rule, check.errors, check.checked, model, check.worstExcess, kLinearTolerance, x, y,
            rc::faceName(p.tableFace), rc::formatDirection(sample.direction), rgba(actual, x, y),
            intervalText(interval(sample, wrap, seamless)), hint, source));
    }
    v.metrics["checked_pixels"] = double(check.checked);
    v.metrics["error_pixels"] = double(check.errors);
    v.metrics["edge_texel_pixels"] = double(edgePixels);
    v.metrics["face_size"] = kFaceSize;
    return v;
}

Verdict seamlessAtFaceEdges(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    const rc::CubeImages img = rc::zoneCube(kFaceSize);
    gl::Texture tex(gl);
    rc::SamplePrecision precision;
    // CLAMP_TO_BORDER with a border color no zone has: seamless filtering ignores it.
    const auto expected = drawScene(ctx, tex, img, rc::CubeWrap::ClampToBorder, true, precision);
    const rc::PixelExpectations& px = *expected;
    const core::Image8 actual = ctx.readColor();
    std::size_t seams = 0, corners = 0;
    const ac::FilterCheck check = checkInBands(
        ctx, actual, px, kConstantTolerance,
        [&](int x, int y, const rc::PixelExpect& p, ac::AllowedColor& allowed) {
            const rc::SeamlessExpect e =
                rc::linearSeamless(img, px.sample(x, y), precision.relative, kWeightSlack);
            if (!e.checked) return;
            allowed.kind = p.mayBeEmpty ? ac::AllowedColor::MayBeEmpty : ac::AllowedColor::Checked;
            for (int c = 0; c < 4; ++c) allowed.lo[c] = allowed.hi[c] = e.color[c];
            seams += e.crossesEdge && !e.crossesCorner;
            corners += e.crossesCorner;
        });
    ctx.savePng("actual", actual);
    ctx.savePng("error", check.errorMap);
    Verdict v;
    if (check.errors == 0) {
        v = Verdict::pass(fmt::format(
            "LINEAR with TEXTURE_CUBE_MAP_SEAMLESS: all {} pixels whose footprint lies in one "
            "constant zone keep its color ({} across a seam, {} at a cube corner)",
            check.checked, seams, corners));
    } else {
        const int x = check.firstX, y = check.firstY;
        const rc::PixelExpect& p = px.at(x, y);
        const rc::CubeSample sample = px.sample(x, y);
        const rc::SeamlessExpect e =
            rc::linearSeamless(img, sample, precision.relative, kWeightSlack);
        v = Verdict::fail(fmt::format(
            "LINEAR with TEXTURE_CUBE_MAP_SEAMLESS: {} of {} pixels whose 2x2 footprint lies in "
            "one constant-colored zone{} do not keep its color, by up to {:.1f} units (first at "
            "{},{}, face {}, direction {}: RGBA {} where every texel is {},{},{},{}); seamless "
            "filtering takes the texels beyond an edge from the neighbouring face and ignores the "
            "wrap modes (CLAMP_TO_BORDER here, border {},{},{},{}); ARB_seamless_cube_map, "
            "Seamless Cube Map Filtering",
            check.errors, check.checked,
            e.crossesCorner ? " (here at a corner, where the fourth texel must equal the three)"
                            : "",
            check.worstExcess, x, y, rc::faceName(p.tableFace),
            rc::formatDirection(sample.direction), rgba(actual, x, y), e.color[0], e.color[1],
            e.color[2], e.color[3], rc::kRampBorder[0], rc::kRampBorder[1], rc::kRampBorder[2],
            rc::kRampBorder[3]));
    }
    v.metrics["checked_pixels"] = double(check.checked);
    v.metrics["error_pixels"] = double(check.errors);
    v.metrics["seam_pixels"] = double(seams);
    v.metrics["corner_pixels"] = double(corners);
    return v;
}

}  // namespace

void addCubemapEdgeFilter(Registry& r) {
    struct Variant {
        const char* id;
        rc::CubeWrap wrap;
        std::vector<Requirement> needs;
    };
    const std::vector<Requirement> mirrored = {{{1, 4}, {}},
                                               {{1, 3}, {"GL_ARB_texture_mirrored_repeat"}}};
    const Variant variants[] = {
        {"cubemap.edge_filter.clamp_to_edge", rc::CubeWrap::ClampToEdge, kCubeMaps},
        {"cubemap.edge_filter.repeat", rc::CubeWrap::Repeat, kCubeMaps},
        {"cubemap.edge_filter.clamp", rc::CubeWrap::Clamp, kCubeMaps},
        {"cubemap.edge_filter.mirrored_repeat", rc::CubeWrap::MirroredRepeat, mirrored},
        {"cubemap.edge_filter.clamp_to_border", rc::CubeWrap::ClampToBorder, kCubeMaps},
    };
    for (const auto& v : variants)
        r.add({v.id,
               fmt::format("LINEAR without seamless filtering, WRAP {}: each face filtered as its "
                           "own 2D image at its edges and corners",
                           rc::wrapName(v.wrap)),
               v.needs},
              [wrap = v.wrap](CaseContext& ctx) { return wrapAtFaceEdges(ctx, wrap); });
    r.add({"cubemap.edge_filter.seamless_blend",
           "LINEAR with TEXTURE_CUBE_MAP_SEAMLESS: at an edge the neighbouring face's texels are "
           "blended in, the wrap mode ignored",
           {{{3, 2}, {}}, {{1, 3}, {"GL_ARB_seamless_cube_map"}}}},
          [](CaseContext& ctx) { return wrapAtFaceEdges(ctx, rc::CubeWrap::ClampToBorder, true); });
    r.add({"cubemap.edge_filter.seamless",
           "LINEAR with TEXTURE_CUBE_MAP_SEAMLESS: constant neighbourhoods stay constant across "
           "seams and at corners",
           {{{3, 2}, {}}, {{1, 3}, {"GL_ARB_seamless_cube_map"}}}},
          seamlessAtFaceEdges);
}

}  // namespace glassay::cases
