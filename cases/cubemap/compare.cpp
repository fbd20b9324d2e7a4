// Cube maps against sphere maps as environment maps, measured: the same bubble (a tessellated
// mirror sphere in front of the viewer) drawn once with a cube map under REFLECTION_MAP texgen and
// once with a sphere map under SPHERE_MAP texgen, with about the same texel budget (6 faces of
// 26x26 = 4056 texels against 64x64 = 4096). Both textures are coordinate-encoding, so each pixel
// says which texel the driver used; the case fails only where that texel is not one the spec's
// formulas allow (glspec21 2.11.4, 3.8.6). Everything else is information: the sphere map's area
// split, the angular error of each technique's lookup from front to back (formulas and driver), and
// the analytic environment as each technique shows it next to the truth.
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include <glm/geometric.hpp>

#include "analysis/cubemap/cube_samples.hpp"
#include "cases/cubemap/coded_cube.hpp"
#include "cases/cubemap/draw_sphere_mesh.hpp"
#include "cases/cubemap/requirements.hpp"
#include "harness/gl/objects.hpp"
#include "harness/registry.hpp"
#include "reference/cubemap/env_compare.hpp"
#include "reference/cubemap/face_selection.hpp"
#include "reference/cubemap/texel_code.hpp"
#include "reference/cubemap/texgen_sphere.hpp"

namespace glassay::cases::cubemap {

namespace {

namespace rc = reference::cubemap;
namespace ac = analysis::cubemap;

constexpr int kCubeSize = 26, kSphereSize = 64;
constexpr double kHalf = 1.15;             // glOrtho half extent, as in the texgen cases
constexpr double kBinDegrees = 5;          // reflection-angle bins of the driver's errors
constexpr double kErrorWhiteDegrees = 30;  // error images: black at 0, white from this on
constexpr int kBins = int(180 / kBinDegrees);
const glm::dvec3 kFront = glm::normalize(glm::dvec3(0, 0, 1));

struct Bubble {
    core::Image8 actual;
    ac::CubeSampleCheck check;
    std::vector<std::string> problems;
};

// Draws the bubble under `mode` with the bound texture (texSize texels on a side) and checks
// every pixel's texel against the spec's formulas.
Bubble drawBubble(CaseContext& ctx, rc::CubeTexgen mode, int texSize) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const bool sphereMap = mode == rc::CubeTexgen::SphereMap;
    rc::SphereView view;
    view.modelview = glm::dmat4(1);
    view.modelview[3] = glm::dvec4(0, 0, -3, 1);
    view.half = kHalf;
    const rc::SphereMesh mesh = rc::tessellatedSphere(24, 48);
    rc::TexgenSphere bubble;
    rc::SamplePrecision precision;
    {
        auto t = ctx.phase(Phase::Setup);
        precision = queryPrecision(gl);
        bubble = rc::texgenSphereTriangles(mesh, view, mode, w, h);
        loadSphereView(gl, view);
        enableTexgen(gl, mode);
    }
    {
        auto t = ctx.phase(Phase::Render);
        gl.Clear(GL_COLOR_BUFFER_BIT);
        drawSphereMesh(gl, mesh, bubble.drawn);
    }
    rc::PixelExpectations expected;
    {
        auto t = ctx.phase(Phase::Reference);
        expected = rc::expectPixels(w, h, bubble.triangles, texSize, precision);
    }
    Bubble out;
    out.actual = ctx.readColor();
    auto t = ctx.phase(Phase::Analysis);
    out.check =
        ac::checkCubeSamples(out.actual, expected, "TEXTURE_BASE_LEVEL = TEXTURE_MAX_LEVEL");
    for (std::string p : out.check.problems) {
        if (sphereMap)  // the 2D texels carry the +Z label (texgen_sphere.hpp)
            for (size_t at; (at = p.find("face +Z")) != std::string::npos;)
                p.replace(at, 7, "the sphere map");
        out.problems.push_back(
            fmt::format("{}: {}", sphereMap ? "SPHERE_MAP" : "REFLECTION_MAP", p));
    }
    for (GLenum g : {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R}) gl.Disable(g);
    return out;
}

// What the driver's texel at pixel k shows: its center direction and the environment there
// (none where no texel was decoded), per technique. Each texel's are computed once, when first
// seen: the bubble shows every texel at many pixels.
class DrawnTexels {
  public:
    struct Texel {
        glm::dvec3 unit, environment;  // the direction normalized, and the environment there
    };
    DrawnTexels(const core::Image8& actual, bool sphereMap, int n)
        : actual_(actual), sphereMap_(sphereMap), n_(n), known_(size_t(6) * n * n) {}
    const Texel* at(size_t k) {
        const auto d = rc::decodeTexel(&actual_.data[k * actual_.channels]);
        if (d.kind != rc::Decoded::Texel) return nullptr;
        if (d.id.i >= n_ || d.id.j >= n_) {  // beyond the texture: a driver's fault
            beyond_ = texel(d.id);
            return &beyond_;
        }
        auto& slot = known_[(size_t(d.id.face) * n_ + d.id.j) * n_ + d.id.i];
        if (!slot) slot = texel(d.id);
        return &*slot;
    }

  private:
    Texel texel(const rc::TexelId& id) const {
        const glm::dvec3 d =
            sphereMap_ ? rc::sphereMapTexelDirection(id.i, id.j, n_).value_or(glm::dvec3(0, 0, -1))
                       : rc::cubeTexelDirection(id.face, id.i, id.j, n_);
        return {glm::normalize(d), rc::environment(d)};
    }
    const core::Image8& actual_;
    bool sphereMap_;
    int n_;
    std::vector<std::optional<Texel>> known_;
    Texel beyond_{};
};

void paint(core::Image8& img, int x, int y, const glm::dvec3& c) {
    for (int k = 0; k < 3; ++k) img.at(x, y, k) = std::uint8_t(std::clamp(c[k], 0.0, 255.0));
}

std::string percent(double f) {
    return fmt::format("{:.1f}%", 100 * f);
}

// Both bubbles, drawn with a 6x26x26 cube map and with a 64x64 sphere map.
struct BothBubbles {
    Bubble cube, sphere;
};

BothBubbles drawBothBubbles(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    setUpCodedDrawing(gl, ctx.width(), ctx.height());
    gl::Texture cube(gl), sphere(gl);
    {
        auto t = ctx.phase(Phase::Setup);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, cube.id());
        uploadCodedCube(gl, kCubeSize, 1);
    }
    BothBubbles out;
    out.cube = drawBubble(ctx, rc::CubeTexgen::ReflectionMap, kCubeSize);
    {
        auto t = ctx.phase(Phase::Setup);
        gl.Disable(GL_TEXTURE_CUBE_MAP);
        gl.BindTexture(GL_TEXTURE_2D, sphere.id());
        uploadCoded2D(gl, kSphereSize, rc::PosZ);
        gl.Enable(GL_TEXTURE_2D);
    }
    out.sphere = drawBubble(ctx, rc::CubeTexgen::SphereMap, kSphereSize);
    return out;
}

// One technique's lookups against the exact reflection: the environment it shows, its angular
// error per pixel (an image) and per bin of the reflection's angle from the front.
struct TechniqueErrors {
    struct Bin {
        double sum = 0, max = 0;
        int count = 0;
    };
    core::Image8 environment, error;
    std::vector<Bin> bins;
    double sum = 0, max = 0;

    TechniqueErrors(int w, int h) : environment(w, h, 3, 0), error(w, h, 3, 0), bins(kBins) {}
    void add(int x, int y, const DrawnTexels::Texel& texel, const glm::dvec3& truth, int bin) {
        paint(environment, x, y, texel.environment);
        const double e = rc::unitAngleDegrees(truth, texel.unit);
        paint(error, x, y, glm::dvec3(255 * e / kErrorWhiteDegrees));
        bins[bin].sum += e, bins[bin].max = std::max(bins[bin].max, e);
        ++bins[bin].count;
        sum += e, max = std::max(max, e);
    }
    double mean(std::size_t pixels) const { return sum / std::max<size_t>(pixels, 1); }
};

struct Comparison {
    core::Image8 truth;  // the exact reflection's environment per pixel
    TechniqueErrors cube, sphere;
    std::size_t pixels = 0;  // covered by both bubbles and the exact sphere
};

Comparison compareWithTruth(const BothBubbles& drawn, int w, int h) {
    Comparison out{core::Image8(w, h, 3, 0), TechniqueErrors(w, h), TechniqueErrors(w, h)};
    DrawnTexels cubeTexels(drawn.cube.actual, false, kCubeSize);
    DrawnTexels sphereTexels(drawn.sphere.actual, true, kSphereSize);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const size_t k = size_t(y) * w + x;
            const DrawnTexels::Texel* cube = cubeTexels.at(k);
            if (!cube) continue;
            const DrawnTexels::Texel* sphere = sphereTexels.at(k);
            if (!sphere) continue;  // both must cover it
            const double xe = ((x + 0.5) / w * 2 - 1) * kHalf;
            const double ye = ((y + 0.5) / h * 2 - 1) * kHalf;
            const auto r = rc::exactReflection(xe, ye, glm::dvec3(0, 0, -3), 1);
            if (!r) continue;
            ++out.pixels;
            paint(out.truth, x, y, rc::environment(*r));
            const glm::dvec3 ur = glm::normalize(*r);
            const int b = std::min(kBins - 1, int(rc::unitAngleDegrees(ur, kFront) / kBinDegrees));
            out.cube.add(x, y, *cube, ur, b);
            out.sphere.add(x, y, *sphere, ur, b);
        }
    return out;
}

void saveImages(CaseContext& ctx, const BothBubbles& drawn, const Comparison& c) {
    ctx.savePng("truth", c.truth);
    ctx.savePng("cube_map", c.cube.environment);
    ctx.savePng("sphere_map", c.sphere.environment);
    ctx.savePng("cube_map_error", c.cube.error);
    ctx.savePng("sphere_map_error", c.sphere.error);
    ctx.savePng("cube_map_actual", drawn.cube.actual);
    ctx.savePng("sphere_map_actual", drawn.sphere.actual);
}

// The formulas alone: NEAREST lookup error by angle from the front.
reports::Plot formulaPlot() {
    reports::Plot formulas{"Angular error of the NEAREST environment lookup (formulas)",
                           "direction's angle from the front (degrees)",
                           "angle to the texel center (degrees)",
                           {}};
    for (auto [t, name, n] :
         {std::tuple{rc::EnvTechnique::CubeMap, "cube map 6x26x26", kCubeSize},
          std::tuple{rc::EnvTechnique::SphereMap, "sphere map 64x64", kSphereSize}}) {
        reports::Series mx{std::string(name) + ", worst", {}},
            mean{std::string(name) + ", mean", {}};
        for (const auto& e : rc::lookupErrorByAngle(t, n, 2.5, 2.5)) {
            mx.points.push_back({e.angle, e.max});
            mean.points.push_back({e.angle, e.mean});
        }
        formulas.series.push_back(mx);
        formulas.series.push_back(mean);
    }
    return formulas;
}

// The driver's texels against the exact reflection, by the reflection's angle from the front.
reports::Plot driverPlot(const Comparison& c) {
    reports::Plot driver{
        "Angular error in the rendered bubble (driver's texels against the exact "
        "reflection)",
        "reflection's angle from the front (degrees)",
        "angle to the truth (degrees)",
        {}};
    for (auto [errors, name] :
         {std::pair{&c.cube, "cube map"}, std::pair{&c.sphere, "sphere map"}}) {
        reports::Series mx{std::string(name) + ", worst", {}},
            mean{std::string(name) + ", mean", {}};
        for (int b = 0; b < kBins; ++b) {
            const TechniqueErrors::Bin& bin = errors->bins[b];
            if (bin.count == 0) continue;
            const double x = (b + 0.5) * kBinDegrees;
            mx.points.push_back({x, bin.max});
            mean.points.push_back({x, bin.sum / bin.count});
        }
        driver.series.push_back(mx);
        driver.series.push_back(mean);
    }
    return driver;
}

// The sphere map's area split, analytic and by texel centers, next to the rule of thumb of the
// presentation docs/ cites (the column's header, "the talk", is public output and stays).
reports::Table areaTable() {
    const rc::SphereMapAreas area = rc::sphereMapAreas();
    const rc::SphereMapTexelSplit texels = rc::sphereMapTexelSplit(kSphereSize);
    return {
        "Sphere map area split",
        {"region", "analytic", "texel centers (64x64)", "the talk"},
        {{"front hemisphere (rz >= 0)", percent(area.front), percent(texels.front), "about 40%"},
         {"back hemisphere (rz < 0)", percent(area.back), percent(texels.back), "about 40%"},
         {"unused corners", percent(area.unused), percent(texels.unused), "about 20%"}}};
}

void writeMetrics(Verdict& v, const BothBubbles& drawn, const Comparison& c) {
    const rc::SphereMapAreas area = rc::sphereMapAreas();
    v.metrics["sphere_map_front_area"] = area.front;
    v.metrics["sphere_map_back_area"] = area.back;
    v.metrics["sphere_map_unused_area"] = area.unused;
    v.metrics["bubble_pixels"] = double(c.pixels);
    v.metrics["cube_map_mean_error_deg"] = c.cube.mean(c.pixels);
    v.metrics["sphere_map_mean_error_deg"] = c.sphere.mean(c.pixels);
    v.metrics["cube_map_max_error_deg"] = c.cube.max;
    v.metrics["sphere_map_max_error_deg"] = c.sphere.max;
    v.metrics["cube_map_error_pixels"] = double(drawn.cube.check.errors);
    v.metrics["sphere_map_error_pixels"] = double(drawn.sphere.check.errors);
}

Verdict sphereVersusCube(CaseContext& ctx) {
    const BothBubbles drawn = drawBothBubbles(ctx);
    std::optional<Comparison> c;
    {
        auto t = ctx.phase(Phase::Analysis);
        c = compareWithTruth(drawn, ctx.width(), ctx.height());
    }
    saveImages(ctx, drawn, *c);
    std::vector<std::string> problems = drawn.cube.problems;
    problems.insert(problems.end(), drawn.sphere.problems.begin(), drawn.sphere.problems.end());
    Verdict v = problems.empty()
                    ? Verdict::pass(fmt::format(
                          "both techniques sample the texels the spec's formulas give at every "
                          "pixel; over {} bubble pixels the lookup errs by {:.2f} degrees on "
                          "average with the cube map and {:.2f} with the sphere map (at worst "
                          "{:.1f} and {:.1f})",
                          c->pixels, c->cube.mean(c->pixels), c->sphere.mean(c->pixels),
                          c->cube.max, c->sphere.max))
                    : Verdict::fail(fmt::format("{}", fmt::join(problems, "\n")));
    v.plots = {formulaPlot(), driverPlot(*c)};
    v.tables.push_back(areaTable());
    writeMetrics(v, drawn, *c);
    v.info["error_images"] = fmt::format("black 0, white {} degrees or more", kErrorWhiteDegrees);
    return v;
}

struct CompareCase {
    std::string id() const { return "cubemap.compare.sphere_vs_cube"; }
    // "The talk" is the presentation docs/ cites for this comparison; the description is public
    // output and stays as it is.
    std::string description() const {
        return "The talk's comparison: the same bubble with a cube map and a sphere map of equal "
               "texel budget, each pixel's texel checked, their errors against the exact "
               "reflection plotted from front to back";
    }
    Requirements requirements() const { return npotCubeMaps(); }
};

constexpr CompareCase kCompare[] = {{}};

}  // namespace

void addCompare(Registry& r) {
    addRows(r, kCompare,
            [](CaseContext& ctx, const CompareCase&) { return sphereVersusCube(ctx); });
}

}  // namespace glassay::cases::cubemap
