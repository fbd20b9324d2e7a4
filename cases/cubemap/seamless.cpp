// Seamless cube map filtering in the fragment shader (texture(samplerCube, dir) under LINEAR).
// OpenGL ES 3 always filters cube maps seamlessly (es_spec_3.2 8.13.1); the core profile does
// where TEXTURE_CUBE_MAP_SEAMLESS is enabled (glspec46.core 8.13.1) or, with
// ARB_seamless_cubemap_per_texture, where the texture's own TEXTURE_CUBE_MAP_SEAMLESS is TRUE,
// and otherwise filters the selected face as its own 2D image under its wrap modes. The checks
// and the reference are those of the fixed-function edge_filter group (edge_filter.cpp).
#include <cctype>

#include <fmt/format.h>

#include "cases/common/glsl.hpp"
#include "cases/cubemap/edge_filter_scene.hpp"
#include "cases/cubemap/glsl_cube.hpp"
#include "harness/registry.hpp"

namespace glassay::cases::cubemap {

namespace {

namespace rc = reference::cubemap;

// The exact blend across edges, or constant zones across seams and corners.
enum class Check { Blend, Constant, WrapMode };

struct SeamlessCase {
    ClientApi api;
    Seamless how;
    Check check;
    rc::CubeWrap wrap;  // without seamless, the rule; with it, set and to be ignored

    std::string id() const {
        std::string name = rc::wrapName(wrap);
        for (char& c : name) c = char(std::tolower(static_cast<unsigned char>(c)));
        const char* switched = how == Seamless::Always       ? "always"
                               : how == Seamless::Enable     ? "enabled"
                               : how == Seamless::PerTexture ? "per_texture"
                                                             : "disabled";
        const char* what = check == Check::Blend      ? "blend"
                           : check == Check::Constant ? "zones"
                                                      : "";
        return check == Check::WrapMode ? fmt::format("cubemap.seamless.{}_{}", switched, name)
                                        : fmt::format("cubemap.seamless.{}_{}", switched, what);
    }
    std::string description() const {
        const char* switched = how == Seamless::Always ? "OpenGL ES 3, where it is always on"
                               : how == Seamless::Enable
                                   ? "glEnable(TEXTURE_CUBE_MAP_SEAMLESS)"
                                   : "the texture's TEXTURE_CUBE_MAP_SEAMLESS = TRUE "
                                     "(ARB_seamless_cubemap_per_texture)";
        switch (check) {
            case Check::Blend:
                return fmt::format(
                    "texture(samplerCube) under LINEAR with seamless filtering by {}: at an edge "
                    "the neighbouring face's texels are blended in, WRAP {} ignored",
                    switched, rc::wrapName(wrap));
            case Check::Constant:
                return fmt::format(
                    "texture(samplerCube) under LINEAR with seamless filtering by {}: constant "
                    "neighbourhoods stay constant across seams and at corners",
                    switched);
            case Check::WrapMode:
                break;
        }
        return fmt::format(
            "texture(samplerCube) under LINEAR, TEXTURE_CUBE_MAP_SEAMLESS disabled, WRAP {}: each "
            "face filtered as its own 2D image",
            rc::wrapName(wrap));
    }
    Requirements requirements() const { return requirements(api); }
    std::vector<ClientApi> apis() const { return {api}; }
    Requirements requirements(ClientApi) const {
        if (how == Seamless::PerTexture) return extension("GL_ARB_seamless_cubemap_per_texture");
        return {};
    }
};

constexpr ClientApi kEs = ClientApi::Gles3, kCore = ClientApi::GlCore;
constexpr rc::CubeWrap kEdge = rc::CubeWrap::ClampToEdge, kBorder = rc::CubeWrap::ClampToBorder;

const SeamlessCase kSeamless[] = {
    {kEs, Seamless::Always, Check::Blend, kEdge},
    {kEs, Seamless::Always, Check::Constant, kEdge},
    {kCore, Seamless::Enable, Check::Blend, kBorder},
    {kCore, Seamless::Enable, Check::Constant, kBorder},
    {kCore, Seamless::PerTexture, Check::Blend, kBorder},
    {kCore, Seamless::Off, Check::WrapMode, kEdge},
    {kCore, Seamless::Off, Check::WrapMode, rc::CubeWrap::Repeat},
};

}  // namespace

void addSeamless(Registry& r) {
    addRows(r, kSeamless, [](CaseContext& ctx, const SeamlessCase& row) {
        gl::ProgramBuild build = buildCubeSampler(ctx);
        if (!build) return buildFailure(ctx, build, "the cube sampling program");
        if (row.check == Check::Constant) return seamlessAtFaceEdges(ctx, row.how, &*build.program);
        return wrapAtFaceEdges(ctx, row.wrap, row.how, &*build.program);
    });
}

}  // namespace glassay::cases::cubemap
