// LINEAR filtering at the edges of cube faces. Without seamless filtering each face is filtered
// as a 2D image of its own, the wrap modes deciding the texels beyond its edge (glspec21 3.8.6:
// "(s t) is used to find a texture value in the determined face's two-dimensional texture image
// using the rules given in sections 3.8.7 through 3.8.9"). With ARB_seamless_cube_map enabled
// the wrap modes are ignored and those texels come from the neighbouring face; a constant
// neighbourhood must then stay constant across the seam, and at a corner where the three texels
// agree the fourth must agree too.
#include <cctype>
#include <optional>

#include <fmt/format.h>

#include "cases/cubemap/edge_filter_scene.hpp"
#include "cases/cubemap/requirements.hpp"
#include "harness/registry.hpp"
#include "reference/cubemap/explicit_scene.hpp"
#include "reference/cubemap/face_selection.hpp"

namespace glassay::cases::cubemap {

namespace {

namespace rc = reference::cubemap;
namespace ac = analysis::cubemap;

constexpr int kFaceSize = kEdgeFaceSize;
// Fixed-point weights: D3D10-class hardware and Mesa's llvmpipe use 8 fractional bits of the
// sample position (GL 2.1 states no precision for them); the position may be off by 2^-8 texel.
constexpr double kWeightSlack = 1.0 / 256;
// Filtered values: each of the two lerp stages may round or truncate to 8 bits (< 1 unit each),
// and the readback may be off by one unit (harmless-readback-ulp): 3 units per channel.
constexpr double kLinearTolerance = 3;
// A neighbourhood of one color filters to that color exactly: only the readback's unit.
constexpr double kConstantTolerance = 1;

// One drawing of the ramp cube and what judging it needs.
struct EdgeDrawing {
    const rc::CubeImages& img;
    rc::CubeWrap wrap;
    bool seamless;
    const rc::SamplePrecision& precision;
    const rc::PixelExpectations& px;
    const core::Image8& actual;
    bool es = false;  // OpenGL ES 1.1: its sections are cited
    Seamless how = seamless ? Seamless::Enable : Seamless::Off;
    ClientApi api = ClientApi::Gl;

    // The colors a sample may filter to under `mode` without seamless filtering, or with it
    // (`acrossFaces`).
    rc::ColorInterval interval(const rc::CubeSample& p, rc::CubeWrap mode, bool acrossFaces) const {
        return acrossFaces ? rc::linearSeamlessExact(img, p, precision.relative, kWeightSlack)
                           : rc::linearWithoutSeamless(img, mode, rc::kRampBorder, p,
                                                       precision.relative, kWeightSlack);
    }
    bool fits(const rc::ColorInterval& c, int x, int y) const {
        if (c.empty) return false;
        for (int k = 0; k < 4; ++k)
            if (actual.at(x, y, k) < c.lo[k] - kLinearTolerance ||
                actual.at(x, y, k) > c.hi[k] + kLinearTolerance)
                return false;
        return true;
    }
};

// Every covered pixel against the bilinear interval of its face, corners under seamless
// filtering left out.
ac::FilterCheck checkIntervals(CaseContext& ctx, const EdgeDrawing& d) {
    std::optional<rc::FaceTexels> texels;
    {
        auto t = ctx.phase(Phase::Reference);
        texels = d.seamless ? rc::FaceTexels::seamless(d.img)
                            : rc::FaceTexels::wrapped(d.img, d.wrap, rc::kRampBorder);
    }
    const double relative = d.precision.relative;
    return checkInBands(
        ctx, d.actual, d.px, kLinearTolerance,
        [&](int x, int y, const rc::PixelExpect& p, ac::AllowedColor& allowed) {
            const rc::CubeSample sample = d.px.sample(x, y);
            const rc::ColorInterval c =
                d.seamless
                    ? rc::linearSeamlessExact(*texels, sample, relative, kWeightSlack)
                    : rc::linearWithoutSeamless(*texels, d.wrap, sample, relative, kWeightSlack);
            if (c.empty) return;  // a corner under seamless filtering
            allowed.kind = p.mayBeEmpty ? ac::AllowedColor::MayBeEmpty : ac::AllowedColor::Checked;
            allowed.lo = c.lo, allowed.hi = c.hi;
        });
}

// The covered pixels where a texel beyond the face edge takes part: the NEAREST range touches
// the edge texel and the sample position lies outside the outer texel centers.
std::size_t countEdgePixels(const rc::PixelExpectations& px) {
    std::size_t edgePixels = 0;
    for (const rc::PixelExpect& p : px.pixels) {
        if (!p.covered) continue;
        for (const rc::TexelRange& r : px.allowed(p).faces) {
            if (r.iMin == 0 || r.iMax == kFaceSize - 1 || r.jMin == 0 || r.jMax == kFaceSize - 1) {
                ++edgePixels;
                break;
            }
        }
    }
    return edgePixels;
}

// Which other rule the first wrong pixel fits: what a driver developer looks for.
std::string failureHint(const EdgeDrawing& d, int x, int y) {
    const rc::CubeSample sample = d.px.sample(x, y);
    for (rc::CubeWrap other : rc::kCubeWraps) {
        if (other == d.wrap && !d.seamless) continue;
        if (d.fits(d.interval(sample, other, false), x, y))
            return fmt::format("; it is what {}WRAP {} gives",
                               d.seamless ? "filtering without seamless, " : "",
                               rc::wrapName(other));
    }
    if (d.seamless) return "";
    if (d.fits(d.interval(sample, d.wrap, true), x, y))
        return "; it is what seamless filtering gives, which is disabled";
    const int blue = d.actual.at(x, y, 2);
    if ((blue - 20) % 40 > 3 && (blue - 20) % 40 < 37 && d.wrap != rc::CubeWrap::Clamp &&
        d.wrap != rc::CubeWrap::ClampToBorder)
        return fmt::format(
            "; blue {} lies between the face codes (20 + 40 face): texels of another face "
            "were blended in, as seamless filtering does, which is disabled",
            blue);
    return "";
}

// What a wrap or seamless-blend case reports as metrics.
struct WrapMetrics {
    std::size_t checked = 0, errors = 0, edgePixels = 0;

    void writeTo(Verdict& v) const {
        v.metrics["checked_pixels"] = double(checked);
        v.metrics["error_pixels"] = double(errors);
        v.metrics["edge_texel_pixels"] = double(edgePixels);
        v.metrics["face_size"] = kFaceSize;
    }
};

// How the rule reads on each API: the fixed-function wording unchanged, the shader APIs naming
// how seamless filtering was asked for and their own sections.
std::string ruleOf(const EdgeDrawing& d) {
    if (!d.seamless) return fmt::format("LINEAR, TEXTURE_WRAP_S/T = {}", rc::wrapName(d.wrap));
    switch (d.how) {
        case Seamless::Always:
            return fmt::format("LINEAR on OpenGL ES 3, seamless always (WRAP {}, to be ignored)",
                               rc::wrapName(d.wrap));
        case Seamless::PerTexture:
            return fmt::format(
                "LINEAR with the texture's TEXTURE_CUBE_MAP_SEAMLESS = TRUE (WRAP {}, to be "
                "ignored)",
                rc::wrapName(d.wrap));
        default:
            return fmt::format("LINEAR with TEXTURE_CUBE_MAP_SEAMLESS (WRAP {}, to be ignored)",
                               rc::wrapName(d.wrap));
    }
}

const char* sourceOf(const EdgeDrawing& d) {
    if (d.api == ClientApi::Gles3)
        return "es_spec_3.2 8.13.1 (seamless filtering, always on in ES 3)";
    if (d.api == ClientApi::GlCore)
        return d.how == Seamless::PerTexture ? "ARB_seamless_cubemap_per_texture; glspec46.core "
                                               "8.13.1 (Seamless Cube Map Filtering)"
               : d.seamless                  ? "glspec46.core 8.13.1 (Seamless Cube Map Filtering)"
                            : "glspec46.core 8.13.1 (seamless disabled: the selected face's "
                              "image), 8.14.2 (wrap modes and LINEAR)";
    return d.seamless ? "ARB_seamless_cube_map, Seamless Cube Map Filtering"
           : d.es     ? "OES_texture_cube_map 3.8.10 (the selected face's image); es_full_spec_1.1 "
                        "3.7.6 (wrap modes), 3.7.7 (LINEAR)"
                      : "glspec21 3.8.6 (the selected face's image), 3.8.7 (wrap modes), 3.8.8 "
                        "(LINEAR)";
}

Verdict wrapVerdict(const EdgeDrawing& d, const ac::FilterCheck& check, std::size_t edgePixels) {
    const std::string rule = ruleOf(d);
    const char* model = d.seamless ? "blended across the edge from the neighbouring face"
                                   : "filtered as its own 2D image";
    const char* source = sourceOf(d);
    Verdict v;
    if (check.errors == 0) {
        v = Verdict::pass(fmt::format(
            "{}: all {} pixels lie within the bilinear interval of their face {} ({} sample the "
            "outer texels)",
            rule, check.checked, model, edgePixels));
    } else {
        const int x = check.firstX, y = check.firstY;
        const rc::CubeSample sample = d.px.sample(x, y);
        v = Verdict::fail(fmt::format(
            "{}: {} of {} pixels lie outside the interval of their face {}, by up to {:.1f} units "
            "beyond the {} unit tolerance (first at {},{}, face {}, direction {}: RGBA {}, "
            "allowed {}){}; {}",
            rule, check.errors, check.checked, model, check.worstExcess, kLinearTolerance, x, y,
            rc::faceName(d.px.at(x, y).tableFace), rc::formatDirection(sample.direction),
            rgbaAt(d.actual, x, y), intervalText(d.interval(sample, d.wrap, d.seamless)),
            failureHint(d, x, y), source));
    }
    WrapMetrics{check.checked, check.errors, edgePixels}.writeTo(v);
    return v;
}

}  // namespace

// Without seamless filtering under `wrap`; or, with `seamless`, exactly as seamless filtering
// must blend across an edge (CLAMP_TO_BORDER set, to be ignored), corners left out.
Verdict wrapAtFaceEdges(CaseContext& ctx, rc::CubeWrap wrap, Seamless how,
                        const gl::Program* program) {
    const rc::CubeImages img = rc::rampCube(kFaceSize);
    gl::Texture tex(ctx.gl);
    rc::SamplePrecision precision;
    const auto expected = drawEdgeScene(ctx, tex, img, wrap, how, program, precision);
    const core::Image8 actual = ctx.readColor();
    const bool seamless = seamlessOn(how);
    const EdgeDrawing drawing{img,    wrap,        seamless, precision, *expected,
                              actual, ctx.gl.es(), how,      ctx.api()};
    const ac::FilterCheck check = checkIntervals(ctx, drawing);
    std::size_t edgePixels = 0;
    {
        auto t = ctx.phase(Phase::Analysis);
        edgePixels = countEdgePixels(*expected);
    }
    ctx.savePng("expected", check.expected, ac::kMiddleOfIntervalCaption);
    ctx.savePng("actual", actual);
    ctx.savePng("error", check.errorMap);
    return wrapVerdict(drawing, check, edgePixels);
}

namespace {

// What the constant-zone case counts and reports.
struct SeamlessMetrics {
    std::size_t checked = 0, errors = 0, seams = 0, corners = 0;

    void writeTo(Verdict& v) const {
        v.metrics["checked_pixels"] = double(checked);
        v.metrics["error_pixels"] = double(errors);
        v.metrics["seam_pixels"] = double(seams);
        v.metrics["corner_pixels"] = double(corners);
    }
};

// How the constant-zone messages name the seamless rule and cite it on each API: the desktop
// wording unchanged; ES 3 has no enable (always seamless), the core profile its own section.
struct SeamlessText {
    std::string rule;
    std::string source;
};
SeamlessText seamlessText(ClientApi api, Seamless how) {
    if (api == ClientApi::Gles3)
        return {"LINEAR on OpenGL ES 3 (always seamless)",
                "es_spec_3.2 8.13.1 (seamless filtering, always on in ES 3)"};
    if (api == ClientApi::GlCore && how == Seamless::PerTexture)
        return {"LINEAR with the texture's TEXTURE_CUBE_MAP_SEAMLESS = TRUE",
                "ARB_seamless_cubemap_per_texture; glspec46.core 8.13.1 (Seamless Cube Map "
                "Filtering)"};
    if (api == ClientApi::GlCore)
        return {"LINEAR with TEXTURE_CUBE_MAP_SEAMLESS enabled",
                "glspec46.core 8.13.1 (Seamless Cube Map Filtering)"};
    return {"LINEAR with TEXTURE_CUBE_MAP_SEAMLESS",
            "ARB_seamless_cube_map, Seamless Cube Map Filtering"};
}

// The wrap modes seamless filtering ignores, as set: with the border where there is one.
std::string ignoredWrap(rc::CubeWrap wrap) {
    const auto& b = rc::kRampBorder;
    if (wrap != rc::CubeWrap::ClampToBorder) return fmt::format("{} here", rc::wrapName(wrap));
    return fmt::format("CLAMP_TO_BORDER here, border {},{},{},{}", b[0], b[1], b[2], b[3]);
}

Verdict seamlessFailure(const ac::FilterCheck& check, const rc::SeamlessExpect& e,
                        const rc::PixelExpect& p, const rc::CubeSample& sample,
                        const core::Image8& actual, const SeamlessText& text, rc::CubeWrap wrap) {
    return Verdict::fail(fmt::format(
        "{}: {} of {} pixels whose 2x2 footprint lies in "
        "one constant-colored zone{} do not keep its color, by up to {:.1f} units (first at "
        "{},{}, face {}, direction {}: RGBA {} where every texel is {},{},{},{}); seamless "
        "filtering takes the texels beyond an edge from the neighbouring face and ignores the "
        "wrap modes ({}); {}",
        text.rule, check.errors, check.checked,
        e.crossesCorner ? " (here at a corner, where the fourth texel must equal the three)" : "",
        check.worstExcess, check.firstX, check.firstY, rc::faceName(p.tableFace),
        rc::formatDirection(sample.direction), rgbaAt(actual, check.firstX, check.firstY),
        e.color[0], e.color[1], e.color[2], e.color[3], ignoredWrap(wrap), text.source));
}

}  // namespace

Verdict seamlessAtFaceEdges(CaseContext& ctx, Seamless how, const gl::Program* program) {
    const rc::CubeImages img = rc::zoneCube(kFaceSize);
    gl::Texture tex(ctx.gl);
    rc::SamplePrecision precision;
    // CLAMP_TO_BORDER with a border color no zone has: seamless filtering ignores it. ES 3.0
    // and 3.1 have no CLAMP_TO_BORDER (es_spec_3.2 adds it): CLAMP_TO_EDGE is ignored there.
    const rc::CubeWrap wrap =
        how == Seamless::Always ? rc::CubeWrap::ClampToEdge : rc::CubeWrap::ClampToBorder;
    const auto expected = drawEdgeScene(ctx, tex, img, wrap, how, program, precision);
    const rc::PixelExpectations& px = *expected;
    const core::Image8 actual = ctx.readColor();
    SeamlessMetrics m;
    const ac::FilterCheck check = checkInBands(
        ctx, actual, px, kConstantTolerance,
        [&](int x, int y, const rc::PixelExpect& p, ac::AllowedColor& allowed) {
            const rc::SeamlessExpect e =
                rc::linearSeamless(img, px.sample(x, y), precision.relative, kWeightSlack);
            if (!e.checked) return;
            allowed.kind = p.mayBeEmpty ? ac::AllowedColor::MayBeEmpty : ac::AllowedColor::Checked;
            for (int c = 0; c < 4; ++c) allowed.lo[c] = allowed.hi[c] = e.color[c];
            m.seams += e.crossesEdge && !e.crossesCorner;
            m.corners += e.crossesCorner;
        });
    ctx.savePng("expected", check.expected, ac::kMiddleOfIntervalCaption);
    ctx.savePng("actual", actual);
    ctx.savePng("error", check.errorMap);
    m.checked = check.checked, m.errors = check.errors;
    const SeamlessText text = seamlessText(ctx.api(), how);
    Verdict v;
    if (check.errors == 0) {
        v = Verdict::pass(
            fmt::format("{}: all {} pixels whose footprint lies in one "
                        "constant zone keep its color ({} across a seam, {} at a cube corner)",
                        text.rule, check.checked, m.seams, m.corners));
    } else {
        const rc::CubeSample sample = px.sample(check.firstX, check.firstY);
        v = seamlessFailure(check,
                            rc::linearSeamless(img, sample, precision.relative, kWeightSlack),
                            px.at(check.firstX, check.firstY), sample, actual, text, wrap);
    }
    m.writeTo(v);
    return v;
}

namespace {

// A wrap mode without seamless filtering, or one of the two seamless checks.
enum class EdgeCheck { WrapMode, SeamlessBlend, SeamlessConstant };

struct EdgeFilterCase {
    EdgeCheck check;
    rc::CubeWrap wrap = rc::CubeWrap::ClampToBorder;

    std::string id() const {
        if (check == EdgeCheck::SeamlessBlend) return "cubemap.edge_filter.seamless_blend";
        if (check == EdgeCheck::SeamlessConstant) return "cubemap.edge_filter.seamless";
        std::string name = rc::wrapName(wrap);
        for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
        return "cubemap.edge_filter." + name;
    }
    std::string description() const {
        switch (check) {
            case EdgeCheck::WrapMode:
                return fmt::format(
                    "LINEAR without seamless filtering, WRAP {}: each face filtered as its own 2D "
                    "image at its edges and corners",
                    rc::wrapName(wrap));
            case EdgeCheck::SeamlessBlend:
                return "LINEAR with TEXTURE_CUBE_MAP_SEAMLESS: at an edge the neighbouring face's "
                       "texels are blended in, the wrap mode ignored";
            case EdgeCheck::SeamlessConstant:
                break;
        }
        return "LINEAR with TEXTURE_CUBE_MAP_SEAMLESS: constant neighbourhoods stay constant "
               "across seams and at corners";
    }
    Requirements requirements() const {
        if (check != EdgeCheck::WrapMode) return seamlessFiltering();
        return wrap == rc::CubeWrap::MirroredRepeat ? mirroredRepeatCubeMaps() : cubeMaps();
    }
    // ES 1.1 has REPEAT and CLAMP_TO_EDGE (es_full_spec_1.1 3.7.6), MIRRORED_REPEAT with
    // OES_texture_mirrored_repeat; no CLAMP, no CLAMP_TO_BORDER and no seamless switch.
    std::vector<ClientApi> apis() const {
        return apisOf(check == EdgeCheck::WrapMode &&
                      (wrap == rc::CubeWrap::ClampToEdge || wrap == rc::CubeWrap::Repeat ||
                       wrap == rc::CubeWrap::MirroredRepeat));
    }
    Requirements requirements(ClientApi a) const {
        if (a == ClientApi::Gl) return requirements();
        return wrap == rc::CubeWrap::MirroredRepeat ? esMirroredRepeatCubeMaps() : esCubeMaps();
    }
};

constexpr EdgeFilterCase kEdgeFilter[] = {
    {EdgeCheck::WrapMode, rc::CubeWrap::ClampToEdge},
    {EdgeCheck::WrapMode, rc::CubeWrap::Repeat},
    {EdgeCheck::WrapMode, rc::CubeWrap::Clamp},
    {EdgeCheck::WrapMode, rc::CubeWrap::MirroredRepeat},
    {EdgeCheck::WrapMode, rc::CubeWrap::ClampToBorder},
    {EdgeCheck::SeamlessBlend},  // CLAMP_TO_BORDER set, to be ignored
    {EdgeCheck::SeamlessConstant},
};

}  // namespace

void addEdgeFilter(Registry& r) {
    addRows(r, kEdgeFilter, [](CaseContext& ctx, const EdgeFilterCase& row) {
        if (row.check == EdgeCheck::SeamlessConstant) return seamlessAtFaceEdges(ctx);
        return wrapAtFaceEdges(
            ctx, row.wrap,
            row.check == EdgeCheck::SeamlessBlend ? Seamless::Enable : Seamless::Off);
    });
}

}  // namespace glassay::cases::cubemap
