// The group dot3.pipeline: the two-stage DOT3 bump mapping end to end, stage 0
// DOT3_RGB(PRIMARY_COLOR light vector, TEXTURE normal map), stage 1 MODULATE(TEXTURE base,
// PREVIOUS), and the light vectors it is fed. The bodies are bump_quadrants.cpp's and
// perspective.cpp's.
#include "cases/dot3/bodies.hpp"
#include "cases/dot3/requirements.hpp"
#include "cases/dot3/rows.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::dot3 {

namespace {

enum class PipelineDrawing {
    BumpedQuadrants,       // the tilted quad in four quadrants, window coordinates
    LightVectorQuadrants,  // the same quads showing their smooth-shaded light vectors
    PerspectiveQuad,       // one quad receding under Frustum
};

struct PipelineCase : GroupRow<PipelineCase> {
    static constexpr const char* kGroup = "pipeline";
    PipelineDrawing drawing;
    int cells = 1;  // BumpedQuadrants: the quad as cells x cells cells
};

constexpr PipelineCase kPipelineCases[] = {
    {{"flat_quad",
      "Two-stage DOT3 bump mapping of a two-triangle quad, light at four positions, per pixel",
      combineDot3Requirements, esCombineRequirements},
     PipelineDrawing::BumpedQuadrants,
     1},
    {{"tessellated_quad",
      "Two-stage DOT3 bump mapping of an 8x8-cell quad, light at four positions, per pixel",
      combineDot3Requirements, esCombineRequirements},
     PipelineDrawing::BumpedQuadrants,
     8},
    {{"light_vectors",
      "The encoded per-vertex light vectors alone (stage 0 REPLACE of the primary color), "
      "smooth shaded, per pixel",
      combineDot3Requirements, esCombineRequirements},
     PipelineDrawing::LightVectorQuadrants},
    // GL 2.1: before it the light vectors could interpolate linearly in window coordinates
    // (dot3.interpolation.perspective accepts and reports that on older contexts).
    {{"perspective_quad",
      "Two-stage DOT3 bump mapping of a quad receding under Frustum: light vectors and both "
      "units' texture coordinates perspective-correct, per pixel",
      perspectiveCorrectRequirements},
     PipelineDrawing::PerspectiveQuad},
};

Verdict runPipeline(CaseContext& ctx, const PipelineCase& c) {
    switch (c.drawing) {
        case PipelineDrawing::BumpedQuadrants:
            return bumpedQuadrants(ctx, c.cells);
        case PipelineDrawing::LightVectorQuadrants:
            return lightVectorQuadrants(ctx, false);
        case PipelineDrawing::PerspectiveQuad:
            break;
    }
    return perspectiveBumpMapping(ctx);
}

}  // namespace

void addPipeline(Registry& r) {
    addRows(r, kPipelineCases, runPipeline);
}

}  // namespace glassay::cases::dot3
