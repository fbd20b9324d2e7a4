// The talk's comparison, measured: the same bubble (a tessellated mirror sphere in front of the
// viewer) drawn once with a cube map under REFLECTION_MAP texgen and once with a sphere map under
// SPHERE_MAP texgen, with about the same texel budget (6 faces of 26x26 = 4056 texels against
// 64x64 = 4096). Both textures are coordinate-encoding, so each pixel says which texel the
// driver used; the case fails only where that texel is not one the spec's formulas allow
// (glspec21 2.11.4, 3.8.6). Everything else is information: the sphere map's area split, the
// angular error of each technique's lookup from front to back (formulas and driver), and the
// analytic environment as each technique shows it next to the truth.
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include <glm/geometric.hpp>

#include "analysis/cubemap/cube_samples.hpp"
#include "cases/all_cases.hpp"
#include "cases/cubemap/coded_cube.hpp"
#include "cases/cubemap/draw_sphere_mesh.hpp"
#include "harness/gl/objects.hpp"
#include "reference/cubemap/env_compare.hpp"
#include "reference/cubemap/face_selection.hpp"
#include "reference/cubemap/texel_code.hpp"
#include "reference/cubemap/texgen_sphere.hpp"

namespace glassay::cases {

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
        precision = cases::cubemap::queryPrecision(gl);
        bubble = rc::texgenSphereTriangles(mesh, view, mode, w, h);
        cases::cubemap::loadSphereView(gl, view);
        const GLint glMode = sphereMap ? GL_SPHERE_MAP : GL_REFLECTION_MAP;
        for (GLenum coord : {GL_S, GL_T, GL_R}) {
            if (sphereMap && coord == GL_R) continue;  // SPHERE_MAP is an error for r
            gl.TexGeni(coord, GL_TEXTURE_GEN_MODE, glMode);
            gl.Enable(GL_TEXTURE_GEN_S + (coord - GL_S));
        }
    }
    {
        auto t = ctx.phase(Phase::Render);
        gl.Clear(GL_COLOR_BUFFER_BIT);
        cases::cubemap::drawSphereMesh(gl, mesh, bubble.drawn);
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

Verdict sphereVersusCube(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    cases::cubemap::setUpCodedDrawing(gl, w, h);
    gl::Texture cube(gl), sphere(gl);
    {
        auto t = ctx.phase(Phase::Setup);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, cube.id());
        cases::cubemap::uploadCodedCube(gl, kCubeSize, 1);
    }
    const Bubble cubeDrawn = drawBubble(ctx, rc::CubeTexgen::ReflectionMap, kCubeSize);
    {
        auto t = ctx.phase(Phase::Setup);
        gl.Disable(GL_TEXTURE_CUBE_MAP);
        gl.BindTexture(GL_TEXTURE_2D, sphere.id());
        cases::cubemap::uploadCoded2D(gl, kSphereSize, rc::PosZ);
        gl.Enable(GL_TEXTURE_2D);
    }
    const Bubble sphereDrawn = drawBubble(ctx, rc::CubeTexgen::SphereMap, kSphereSize);

    // The truth per pixel: the exact reflection there, against which both techniques err.
    core::Image8 truth(w, h, 3, 0), cubeEnv(w, h, 3, 0), sphereEnv(w, h, 3, 0);
    core::Image8 cubeErr(w, h, 3, 0), sphereErr(w, h, 3, 0);
    struct Bin {
        double sum = 0, max = 0;
        int count = 0;
    };
    std::vector<Bin> cubeBins(kBins), sphereBins(kBins);
    double cubeSum = 0, sphereSum = 0, cubeMax = 0, sphereMax = 0;
    std::size_t pixels = 0;
    {
        auto t = ctx.phase(Phase::Analysis);
        DrawnTexels cubeTexels(cubeDrawn.actual, false, kCubeSize);
        DrawnTexels sphereTexels(sphereDrawn.actual, true, kSphereSize);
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
                ++pixels;
                paint(truth, x, y, rc::environment(*r));
                paint(cubeEnv, x, y, cube->environment);
                paint(sphereEnv, x, y, sphere->environment);
                const glm::dvec3 ur = glm::normalize(*r);
                const double ec = rc::unitAngleDegrees(ur, cube->unit);
                const double es = rc::unitAngleDegrees(ur, sphere->unit);
                paint(cubeErr, x, y, glm::dvec3(255 * ec / kErrorWhiteDegrees));
                paint(sphereErr, x, y, glm::dvec3(255 * es / kErrorWhiteDegrees));
                const int b =
                    std::min(kBins - 1, int(rc::unitAngleDegrees(ur, kFront) / kBinDegrees));
                cubeBins[b].sum += ec, cubeBins[b].max = std::max(cubeBins[b].max, ec);
                sphereBins[b].sum += es, sphereBins[b].max = std::max(sphereBins[b].max, es);
                ++cubeBins[b].count, ++sphereBins[b].count;
                cubeSum += ec, sphereSum += es;
                cubeMax = std::max(cubeMax, ec), sphereMax = std::max(sphereMax, es);
            }
    }
    ctx.savePng("truth", truth);
    ctx.savePng("cube_map", cubeEnv);
    ctx.savePng("sphere_map", sphereEnv);
    ctx.savePng("cube_map_error", cubeErr);
    ctx.savePng("sphere_map_error", sphereErr);
    ctx.savePng("cube_map_actual", cubeDrawn.actual);
    ctx.savePng("sphere_map_actual", sphereDrawn.actual);

    std::vector<std::string> problems = cubeDrawn.problems;
    problems.insert(problems.end(), sphereDrawn.problems.begin(), sphereDrawn.problems.end());
    Verdict v = problems.empty()
                    ? Verdict::pass(fmt::format(
                          "both techniques sample the texels the spec's formulas give at every "
                          "pixel; over {} bubble pixels the lookup errs by {:.2f} degrees on "
                          "average with the cube map and {:.2f} with the sphere map (at worst "
                          "{:.1f} and {:.1f})",
                          pixels, cubeSum / std::max<size_t>(pixels, 1),
                          sphereSum / std::max<size_t>(pixels, 1), cubeMax, sphereMax))
                    : Verdict::fail(fmt::format("{}", fmt::join(problems, "\n")));

    // The formulas alone: NEAREST lookup error by angle from the front.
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
    reports::Plot driver{
        "Angular error in the rendered bubble (driver's texels against the exact "
        "reflection)",
        "reflection's angle from the front (degrees)",
        "angle to the truth (degrees)",
        {}};
    for (auto [bins, name] :
         {std::pair{&cubeBins, "cube map"}, std::pair{&sphereBins, "sphere map"}}) {
        reports::Series mx{std::string(name) + ", worst", {}},
            mean{std::string(name) + ", mean", {}};
        for (int b = 0; b < kBins; ++b) {
            const Bin& bin = (*bins)[b];
            if (bin.count == 0) continue;
            const double x = (b + 0.5) * kBinDegrees;
            mx.points.push_back({x, bin.max});
            mean.points.push_back({x, bin.sum / bin.count});
        }
        driver.series.push_back(mx);
        driver.series.push_back(mean);
    }
    v.plots = {formulas, driver};

    const rc::SphereMapAreas area = rc::sphereMapAreas();
    const rc::SphereMapTexelSplit texels = rc::sphereMapTexelSplit(kSphereSize);
    v.tables.push_back(
        {"Sphere map area split",
         {"region", "analytic", "texel centers (64x64)", "the talk"},
         {{"front hemisphere (rz >= 0)", percent(area.front), percent(texels.front), "about 40%"},
          {"back hemisphere (rz < 0)", percent(area.back), percent(texels.back), "about 40%"},
          {"unused corners", percent(area.unused), percent(texels.unused), "about 20%"}}});
    v.metrics["sphere_map_front_area"] = area.front;
    v.metrics["sphere_map_back_area"] = area.back;
    v.metrics["sphere_map_unused_area"] = area.unused;
    v.metrics["bubble_pixels"] = double(pixels);
    v.metrics["cube_map_mean_error_deg"] = cubeSum / std::max<size_t>(pixels, 1);
    v.metrics["sphere_map_mean_error_deg"] = sphereSum / std::max<size_t>(pixels, 1);
    v.metrics["cube_map_max_error_deg"] = cubeMax;
    v.metrics["sphere_map_max_error_deg"] = sphereMax;
    v.metrics["cube_map_error_pixels"] = double(cubeDrawn.check.errors);
    v.metrics["sphere_map_error_pixels"] = double(sphereDrawn.check.errors);
    v.info["error_images"] = fmt::format("black 0, white {} degrees or more", kErrorWhiteDegrees);
    return v;
}

}  // namespace

void addCubemapCompare(Registry& r) {
    r.add({"cubemap.compare.sphere_vs_cube",
           "The talk's comparison: the same bubble with a cube map and a sphere map of equal "
           "texel budget, each pixel's texel checked, their errors against the exact reflection "
           "plotted from front to back",
           {{{2, 0}, {}}, {{1, 3}, {"GL_ARB_texture_non_power_of_two"}}}},
          sphereVersusCube);
}

}  // namespace glassay::cases
