// The group dot3.interpolation: how the light vectors and texture coordinates DOT3 bump mapping
// reads reach the fragments: flat shading's provoking vertex, perspective correction, the
// shortening of interpolated vectors and its cure by a normalization cube map, and every
// polygon mode. The bodies are bump_quadrants.cpp's, perspective.cpp's, normalization.cpp's and
// primitives.cpp's.
#include "cases/dot3/bodies.hpp"
#include "cases/dot3/requirements.hpp"
#include "cases/dot3/rows.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::dot3 {

namespace {

enum class InterpolationDrawing {
    LightVectorQuadrants,  // the tilted quad's light vectors in four quadrants
    PerspectiveQuads,      // two quads receding under Frustum: primary color, texture
    VectorBands,           // bands of vectors 0-170 degrees apart, shown and lit
    PrimitivePanels,       // one panel per polygon mode
};

struct InterpolationCase : GroupRow<InterpolationCase> {
    static constexpr const char* kGroup = "interpolation";
    InterpolationDrawing drawing;
    bool flat = false;     // LightVectorQuadrants, PrimitivePanels: ShadeModel(FLAT)
    bool cubeMap = false;  // VectorBands: renormalized by a normalization cube map
};

constexpr InterpolationCase kInterpolationCases[] = {
    {{"flat_light_vectors",
      "The light vectors with ShadeModel(FLAT): each triangle takes its provoking vertex's "
      "color, per pixel",
      combineDot3Requirements, esCombineRequirements},
     InterpolationDrawing::LightVectorQuadrants,
     true},
    {{"perspective",
      "A quad receding under Frustum: primary color and texture coordinates interpolated "
      "perspective-correctly (equation 3.8), per pixel",
      combineDot3Requirements, esCombineRequirements},
     InterpolationDrawing::PerspectiveQuads},
    {{"vector_shortening",
      "Interpolated light vectors 0-170 degrees apart, shown and used for DOT3, per pixel; "
      "their shortening and the lighting error against per-pixel normalization measured",
      combineDot3Requirements, esCombineRequirements},
     InterpolationDrawing::VectorBands},
    {{"normalization_cube_map",
      "Light vectors renormalized by a normalization cube map on unit 0 and dotted with the "
      "normal map of unit 1 through crossbar, per pixel; shortening and lighting error "
      "measured",
      cubeMapCrossbarRequirements, esCubeMapCrossbarRequirements},
     InterpolationDrawing::VectorBands,
     false,
     true},
    {{"flat_primitives",
      "ShadeModel(FLAT) light vectors for all six polygon modes: the provoking vertex of "
      "table 2.12 per primitive, per pixel",
      combineDot3Requirements, esCombineRequirements},
     InterpolationDrawing::PrimitivePanels,
     true},
    {{"smooth_primitives",
      "ShadeModel(SMOOTH) light vectors for all six polygon modes: barycentric on "
      "triangles, convex combinations on quads and polygons, per pixel",
      combineDot3Requirements, esCombineRequirements},
     InterpolationDrawing::PrimitivePanels},
};

Verdict runInterpolation(CaseContext& ctx, const InterpolationCase& c) {
    switch (c.drawing) {
        case InterpolationDrawing::LightVectorQuadrants:
            return lightVectorQuadrants(ctx, c.flat);
        case InterpolationDrawing::PerspectiveQuads:
            return perspectiveInterpolation(ctx);
        case InterpolationDrawing::VectorBands:
            return vectorBands(ctx, c.cubeMap);
        case InterpolationDrawing::PrimitivePanels:
            break;
    }
    return primitivePanels(ctx, c.flat);
}

}  // namespace

void addInterpolation(Registry& r) {
    addRows(r, kInterpolationCases, runInterpolation);
}

}  // namespace glassay::cases::dot3
