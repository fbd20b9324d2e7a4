// DOT3 bump mapping end to end (glspec21 3.8.13): a normal map made from a height map by the
// content tool, the light vector rotated into tangent space per vertex and carried in the primary
// color, stage 0 DOT3_RGB(primary color, normal map), stage 1 MODULATE(base texture, previous);
// four positions of the circling light, one per quadrant. Also the light vectors alone (stage 0
// REPLACE of the primary color), smooth and flat.
#include <cmath>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "cases/dot3/bodies.hpp"
#include "cases/dot3/bump_mapping.hpp"
#include "cases/dot3/judge.hpp"
#include "cases/dot3/light_vector_view.hpp"
#include "reference/dot3/expectation.hpp"
#include "reference/dot3/normal_map.hpp"
#include "reference/dot3/precision.hpp"
#include "reference/dot3/scene.hpp"

namespace glassay::cases::dot3 {

namespace {

// The quadrant q (0..3) of the framebuffer, in whole pixels.
Span quadrant(int q, int w, int h) {
    const int x0 = (q % 2) * (w / 2), y0 = (q / 2) * (h / 2);
    return {x0, y0, (q % 2) ? w - w / 2 : w / 2, (q / 2) ? h - h / 2 : h / 2};
}

struct Scene {
    std::vector<ref::Mesh> meshes;  // one per quadrant
    std::vector<Span> spans;
};

Scene buildScene(int w, int h, int cells) {
    const ref::BumpScene s = ref::tiltedQuad();
    Scene out;
    for (int q = 0; q < 4; ++q) {
        const Span sp = quadrant(q, w, h);
        const glm::dvec3 light = ref::circlingLight(s, q * M_PI / 2 + 0.4);
        out.meshes.push_back(ref::gridMesh(sp.x0, sp.y0, sp.w, sp.h, cells,
                                           ref::vertexLightColors(s, light, cells)));
        out.spans.push_back(sp);
    }
    return out;
}

struct Located {
    int quadrant = -1;
    ref::ColorInterval primary{};
};

Located locateIn(const Scene& scene, int x, int y, bool flat = false) {
    for (int q = 0; q < 4; ++q) {
        const Span& s = scene.spans[q];  // a mesh covers only its own quadrant
        if (x < s.x0 || x >= s.x0 + s.w || y < s.y0 || y >= s.y0 + s.h) continue;
        if (auto c = ref::primaryColorAt(scene.meshes[q], x, y, flat)) return {q, *c};
    }
    return {};
}

// locateIn for every pixel, each quadrant's mesh located once over its own quadrant.
class SceneIndex {
  public:
    explicit SceneIndex(const Scene& scene) : scene_(scene) {
        for (int q = 0; q < 4; ++q) {
            const Span& s = scene.spans[q];
            quadrants_.emplace_back(scene.meshes[q], s.x0, s.y0, s.w, s.h);
        }
    }
    Located at(int x, int y, bool flat = false) const {
        for (int q = 0; q < 4; ++q) {
            const Span& s = scene_.spans[q];
            if (x < s.x0 || x >= s.x0 + s.w || y < s.y0 || y >= s.y0 + s.h) continue;
            if (auto c = quadrants_[q].primaryColorAt(x, y, flat)) return {q, *c};
        }
        return {};
    }

  private:
    const Scene& scene_;
    std::vector<ref::MeshIndex> quadrants_;
};

}  // namespace

Verdict bumpedQuadrants(CaseContext& ctx, int cells) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    const BumpTextures textures = bumpTextures();
    const core::Image8 &normals = textures.normals, &base = textures.base;
    const Scene scene = buildScene(w, h, cells);

    const std::vector<ref::Stage> stages = ref::bumpThenModulate();

    const core::Image8 actual = renderBumpMapping(
        ctx, textures, stages, [&] { windowProjection(gl, w, h); },
        [&] {
            for (int q = 0; q < 4; ++q) drawMesh(gl, scene.meshes[q], 2, scene.spans[q]);
        });
    core::ByteBounds bounds;
    {
        auto t = ctx.phase(Phase::Reference);
        const SceneIndex located(scene);
        std::vector<ref::NearestTexels> normalTexels, baseTexels;  // per quadrant
        for (const Span& s : scene.spans) {
            normalTexels.emplace_back(normals, s, w, h);
            baseTexels.emplace_back(base, s, w, h);
        }
        auto setup = [&](int x, int y) {
            ref::PixelSetup p;
            const Located l = located.at(x, y);
            if (l.quadrant < 0) return p;
            p.stages = &stages;
            p.fragment.primary = l.primary;
            p.fragment.textures[0] = normalTexels[size_t(l.quadrant)].at(x, y);
            p.fragment.textures[1] = baseTexels[size_t(l.quadrant)].at(x, y);
            return p;
        };
        bounds = ref::expectChain(w, h, setup, {});
    }
    Judgement j;
    j.rule = fmt::format(
        "bump mapping of a {} quad (stage 0 DOT3_RGB(PRIMARY_COLOR light vector, TEXTURE normal "
        "map), stage 1 MODULATE(TEXTURE base, PREVIOUS)) with the light at four positions",
        cells == 1 ? "two-triangle" : fmt::format("{}x{}-cell", cells, cells));
    j.section =
        "glspec21 3.8.13 tables 3.23-3.24 (DOT3_RGB, MODULATE, PREVIOUS); 3.5.1 equation 3.8 "
        "(the light vector interpolated at the pixel center)";
    j.esSection =
        "es_full_spec_1.1 3.7.12 tables 3.17-3.18 (DOT3_RGB, MODULATE, PREVIOUS); 3.5.1 equation "
        "3.6 (the light vector interpolated at the pixel center)";
    j.drawnAt = [&](int x, int y) {
        const int q = locateIn(scene, x, y).quadrant;
        return fmt::format("quadrant {} (light at {:.0f} degrees on its circle)", q,
                           (q * M_PI / 2 + 0.4) * 180 / M_PI);
    };
    return judge(ctx, actual, bounds, j);
}

// The light vectors alone: REPLACE of the primary color, smooth or flat shaded. With FLAT each
// triangle takes its third vertex's color (2.14.7, table 2.12 for independent triangles).
Verdict lightVectorQuadrants(CaseContext& ctx, bool flat) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    constexpr int kCells = 8;
    const Scene scene = buildScene(w, h, kCells);
    const LightVectorView view;
    const core::Image8 actual = view.render(ctx, flat, [&] {
        for (int q = 0; q < 4; ++q) drawMesh(gl, scene.meshes[q], 1, scene.spans[q]);
    });
    core::ByteBounds bounds;
    {
        auto t = ctx.phase(Phase::Reference);
        const SceneIndex located(scene);
        bounds = ref::expectChain(w, h,
                                  [&](int x, int y) {
                                      ref::PixelSetup p;
                                      const Located l = located.at(x, y, flat);
                                      if (l.quadrant < 0) return p;
                                      p = view.pixel(l.primary);
                                      return p;
                                  },
                                  {});
    }
    Judgement j;
    j.rule = flat ? "with ShadeModel(FLAT) every triangle carries its provoking (third) vertex's "
                    "encoded light vector (on a shared edge either triangle's)"
                  : "with ShadeModel(SMOOTH) the encoded light vectors interpolate barycentrically "
                    "at pixel centers";
    j.section = flat ? "glspec21 2.14.7 and table 2.12 (independent triangle i: vertex 3i)"
                     : "glspec21 3.5.1 equation 3.8; 2.14.7 (SMOOTH)";
    j.esSection = flat
                      ? "es_full_spec_1.1 2.12.6 and table 2.10 (independent triangle i: vertex 3i)"
                      : "es_full_spec_1.1 3.5.1 equation 3.6; 2.12.6 (SMOOTH)";
    Verdict v = judge(ctx, actual, bounds, j);

    // The known weakness of interpolated vectors: between vertices they shorten (cos of half the
    // angle between them at the middle; see normalization.cpp). Measured on what the driver drew,
    // reported, not judged.
    double minLength = 1e9, sum = 0;
    std::size_t n = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (bounds.hi.at(x, y, 3) <= ref::kFinalSlackUnits) continue;  // nothing drawn there
            const double len = glm::length(
                ref::decodeVector(actual.at(x, y, 0), actual.at(x, y, 1), actual.at(x, y, 2)));
            minLength = std::min(minLength, len);
            sum += len;
            ++n;
        }
    if (n) {
        v.metrics["light_vector_min_length"] = minLength;
        v.metrics["light_vector_mean_length"] = sum / static_cast<double>(n);
    }
    return v;
}

}  // namespace glassay::cases::dot3
