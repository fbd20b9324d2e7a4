// Completeness and immutable storage of cube maps on OpenGL ES 3 and the core profile.
//  - A cube map that is not cube complete, or not mipmap cube complete under a mipmap filter, is
//    incomplete, and a shader sampling it gets (0, 0, 0, 1) (es_spec_3.2 8.17, 11.1.3.5;
//    glspec46.core 8.17, 11.1.3.5): every pixel of the drawing must read exactly that.
//  - TexStorage2D(TEXTURE_CUBE_MAP) allocates every level of all six faces, immutable: its
//    errors, its queries, the TexImage2D it forbids afterwards, and TexSubImage2D filling it to a
//    texture sampled like any other (es_spec_3.2 8.18, glspec46.core 8.19).
#include <cstdlib>
#include <vector>

#include <fmt/format.h>

#include "cases/common/glsl.hpp"
#include "cases/common/rules.hpp"
#include "cases/cubemap/coded_cube.hpp"
#include "cases/cubemap/glsl_cube.hpp"
#include "harness/gl/objects.hpp"
#include "harness/registry.hpp"
#include "reference/cubemap/explicit_scene.hpp"
#include "reference/cubemap/face_selection.hpp"
#include "reference/cubemap/texel_code.hpp"

namespace glassay::cases::cubemap {

namespace {

namespace rc = reference::cubemap;

constexpr int kSize = 16;

enum class Check { FaceSize, FaceFormat, MipLevel, StorageRules, StorageSampled };

const char* sectionsOf(const CaseContext& ctx, Check c) {
    if (c == Check::StorageRules || c == Check::StorageSampled)
        return ctx.es() ? "es_spec_3.2 8.18" : "glspec46.core 8.19";
    return ctx.es() ? "es_spec_3.2 8.17 and 11.1.3.5" : "glspec46.core 8.17 and 11.1.3.5";
}

// Breaks the coded cube bound to TEXTURE_CUBE_MAP; returns how, in the verdict's words.
std::string breakCube(const gl::Api& gl, Check c) {
    std::vector<std::uint8_t> texels(kSize * kSize * 4, 0x80);
    switch (c) {
        case Check::FaceSize:
            gl.TexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, GL_RGBA8, kSize / 2, kSize / 2, 0,
                          GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
            return fmt::format("level 0 of -Y is {0}x{0}, the other faces {1}x{1}", kSize / 2,
                               kSize);
        case Check::FaceFormat:
            gl.TexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_RGB8, kSize, kSize, 0, GL_RGB,
                          GL_UNSIGNED_BYTE, texels.data());
            return "level 0 of -Z has internal format RGB8, the other faces RGBA";
        default:
            break;
    }
    gl.TexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 2, GL_RGBA8, kSize / 2, kSize / 2, 0, GL_RGBA,
                  GL_UNSIGNED_BYTE, texels.data());
    return fmt::format(
        "level 2 of +Z is {0}x{0} where a mipmap needs {1}x{1}, with NEAREST_MIPMAP_NEAREST",
        kSize / 2, kSize / 4);
}

// Every pixel of the drawing of an incomplete cube must be (0, 0, 0, 1).
Verdict sampleIncomplete(CaseContext& ctx, const gl::Program& program, Check c) {
    const auto& gl = ctx.gl;
    gl::Texture tex(gl);
    std::string broken;
    rc::ExplicitScene scene;
    {
        auto t = ctx.phase(Phase::Setup);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
        uploadCodedCube(gl, kSize, c == Check::MipLevel ? 5 : 1);
        broken = breakCube(gl, c);
        setUpCodedDrawing(gl, ctx.width(), ctx.height());
        rc::addExplicitPanel(scene, 0, 0, ctx.width(), ctx.height(), 0);
    }
    {
        auto t = ctx.phase(Phase::Render);
        drawGlslCubeTriangles(ctx, program, scene.triangles);
    }
    const core::Image8 actual = ctx.readColor();
    std::size_t wrong = 0;
    int fx = -1, fy = -1;
    core::Image8 error(actual.width, actual.height, 3, 0);
    {
        auto t = ctx.phase(Phase::Analysis);
        constexpr int kIncomplete[4] = {0, 0, 0, 255};
        for (int y = 0; y < actual.height; ++y)
            for (int x = 0; x < actual.width; ++x) {
                bool same = true;
                for (int k = 0; k < 4; ++k)
                    same = same && std::abs(actual.at(x, y, k) - kIncomplete[k]) <= 1;
                if (same) continue;
                if (wrong++ == 0) fx = x, fy = y;
                error.at(x, y, 0) = 255;
            }
    }
    ctx.savePng("actual", actual);
    ctx.savePng("error", error);
    const std::size_t n = std::size_t(actual.width) * actual.height;
    Verdict v =
        wrong == 0
            ? Verdict::pass(fmt::format(
                  "{}: the cube map is incomplete and all {} pixels sampled (0,0,0,1)", broken, n))
            : Verdict::fail(fmt::format(
                  "{}: the cube map is incomplete, yet {} of {} pixels sampled something "
                  "else than (0,0,0,1) (first at {},{}: RGBA {},{},{},{}); an incomplete "
                  "texture returns (0,0,0,1) to the shader, {}",
                  broken, wrong, n, fx, fy, actual.at(fx, fy, 0), actual.at(fx, fy, 1),
                  actual.at(fx, fy, 2), actual.at(fx, fy, 3), sectionsOf(ctx, c)));
    v.metrics["error_pixels"] = double(wrong);
    return v;
}

// TexStorage2D's errors on a cube map and the state it leaves.
Verdict storageRules(CaseContext& ctx) {
    const auto& gl = ctx.gl;
    const std::string src = sectionsOf(ctx, Check::StorageRules);
    Rules rules(gl);
    gl::Texture bad(gl), tex(gl);
    gl.BindTexture(GL_TEXTURE_CUBE_MAP, bad.id());
    // Faces of a cube are square: the pseudocode's TexImage2D fails (es_spec_3.2 8.5).
    rules.rule("bad_storage_rejected",
               "TexStorage2D of non-square faces, too many levels, an unsized format or zero "
               "levels is rejected and leaves the texture mutable");
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_VALUE,
                         gl.TexStorage2D(GL_TEXTURE_CUBE_MAP, 1, GL_RGBA8, 16, 8), src);
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_OPERATION,
                         gl.TexStorage2D(GL_TEXTURE_CUBE_MAP, 6, GL_RGBA8, 16, 16), src);
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_ENUM,
                         gl.TexStorage2D(GL_TEXTURE_CUBE_MAP, 1, GL_RGBA, 16, 16), src);
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_VALUE,
                         gl.TexStorage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA8, 16, 16), src);
    GLint immutable = -1;
    gl.GetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_IMMUTABLE_FORMAT, &immutable);
    rules.expectInt("TEXTURE_IMMUTABLE_FORMAT after the failed TexStorage2D calls", immutable,
                    GL_FALSE, src);
    gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
    rules.rule("storage_made_immutable",
               "TexStorage2D of 5 levels succeeds and makes them immutable (IMMUTABLE_FORMAT, "
               "IMMUTABLE_LEVELS 5)");
    GLASSAY_EXPECT_NO_ERROR(rules, gl.TexStorage2D(GL_TEXTURE_CUBE_MAP, 5, GL_RGBA8, 16, 16), src);
    GLint levels = -1;
    gl.GetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_IMMUTABLE_FORMAT, &immutable);
    gl.GetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
    rules.expectInt("TEXTURE_IMMUTABLE_FORMAT", immutable, GL_TRUE, src);
    rules.expectInt("TEXTURE_IMMUTABLE_LEVELS", levels, 5, src);
    std::vector<std::uint8_t> texels(16 * 16 * 4, 0);
    rules.rule("immutable_respecification_rejected",
               "TexImage2D and TexStorage2D on immutable storage give INVALID_OPERATION");
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_OPERATION,
                         gl.TexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA8, 16, 16, 0,
                                       GL_RGBA, GL_UNSIGNED_BYTE, texels.data()),
                         src);
    GLASSAY_EXPECT_ERROR(rules, GL_INVALID_OPERATION,
                         gl.TexStorage2D(GL_TEXTURE_CUBE_MAP, 1, GL_RGBA8, 16, 16), src);
    rules.rule("immutable_sub_image_accepted",
               "TexSubImage2D into a level of immutable storage is accepted");
    GLASSAY_EXPECT_NO_ERROR(rules,
                            gl.TexSubImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 4, 0, 0, 1, 1, GL_RGBA,
                                             GL_UNSIGNED_BYTE, texels.data()),
                            src);
    return rules.verdict(
        "TexStorage2D(TEXTURE_CUBE_MAP): non-square, too many levels, unsized formats and zero "
        "levels rejected; 5 immutable levels made; TexImage2D and TexStorage2D on them "
        "rejected, TexSubImage2D accepted");
}

// Immutable storage filled face by face with TexSubImage2D samples as the coded cube does.
Verdict storageSampled(CaseContext& ctx, const gl::Program& program) {
    const auto& gl = ctx.gl;
    const int w = ctx.width(), h = ctx.height();
    gl::Texture tex(gl);
    rc::ExplicitScene scene;
    rc::SamplePrecision precision;
    {
        auto t = ctx.phase(Phase::Setup);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, tex.id());
        gl.TexStorage2D(GL_TEXTURE_CUBE_MAP, 1, GL_RGBA8, kSize, kSize);
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
        std::vector<std::uint8_t> texels(kSize * kSize * 4);
        for (int face = 0; face < rc::kFaceCount; ++face) {
            for (int j = 0; j < kSize; ++j)
                for (int i = 0; i < kSize; ++i) {
                    const auto c = rc::encodeTexel({face, 0, i, j});
                    std::copy(c.begin(), c.end(), texels.begin() + (size_t(j) * kSize + i) * 4);
                }
            gl.TexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, 0, 0, kSize, kSize, GL_RGBA,
                             GL_UNSIGNED_BYTE, texels.data());
        }
        gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl.TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        setUpCodedDrawing(gl, w, h);
        precision = queryPrecision(gl);
        rc::addExplicitPanel(scene, 0, 0, w, h, 0);
    }
    {
        auto t = ctx.phase(Phase::Render);
        drawGlslCubeTriangles(ctx, program, scene.triangles);
    }
    rc::PixelExpectations expected;
    std::map<int, glm::dvec3> tieGroups;
    {
        auto t = ctx.phase(Phase::Reference);
        expected = rc::expectPixels(w, h, scene.triangles, kSize, precision);
        for (size_t k = 0; k < scene.tieDirections.size(); ++k)
            tieGroups[rc::kTieGroupBase + int(k)] = scene.tieDirections[k];
    }
    Verdict v = judgeCubeDrawing(ctx, expected, tieGroups, "a single immutable level",
                                 fmt::format("TexStorage2D {0}x{0} faces filled by TexSubImage2D, "
                                             "texture(samplerCube, dir)",
                                             kSize));
    if (v.status == Status::Fail)
        v.message += fmt::format("\nimmutable storage: {}", sectionsOf(ctx, Check::StorageSampled));
    return v;
}

struct StorageCase {
    Check check;

    std::string id() const {
        constexpr const char* kNames[] = {"incomplete_face_size", "incomplete_face_format",
                                          "incomplete_mip_level", "immutable_rules",
                                          "immutable_sampled"};
        return std::string("cubemap.storage.") + kNames[int(check)];
    }
    std::string description() const {
        switch (check) {
            case Check::FaceSize:
            case Check::FaceFormat:
            case Check::MipLevel:
                return "A cube map that is not (mipmap) cube complete samples (0,0,0,1) in the "
                       "fragment shader at every pixel";
            case Check::StorageRules:
                return "TexStorage2D(TEXTURE_CUBE_MAP): its errors, TEXTURE_IMMUTABLE_FORMAT and "
                       "_LEVELS, and the TexImage2D it forbids afterwards";
            case Check::StorageSampled:
                break;
        }
        return "Immutable cube storage filled by TexSubImage2D samples the face and texel of the "
               "selection table";
    }
    Requirements requirements() const { return {}; }
    std::vector<ClientApi> apis() const { return shaderApis(); }
    // TexStorage2D: ES 3.0; GL 4.2 or ARB_texture_storage on the core profile.
    Requirements requirements(ClientApi a) const {
        if (a == ClientApi::GlCore &&
            (check == Check::StorageRules || check == Check::StorageSampled))
            return anyOf(glVersion(4, 2), extension("GL_ARB_texture_storage"));
        return {};
    }
};

constexpr StorageCase kStorage[] = {{Check::FaceSize},
                                    {Check::FaceFormat},
                                    {Check::MipLevel},
                                    {Check::StorageRules},
                                    {Check::StorageSampled}};

}  // namespace

void addStorage(Registry& r) {
    addRows(r, kStorage, [](CaseContext& ctx, const StorageCase& row) {
        if (row.check == Check::StorageRules) return storageRules(ctx);
        gl::ProgramBuild build = buildCubeSampler(ctx);
        if (!build) return buildFailure(ctx, build, "the cube sampling program");
        if (row.check == Check::StorageSampled) return storageSampled(ctx, *build.program);
        return sampleIncomplete(ctx, *build.program, row.check);
    });
}

}  // namespace glassay::cases::cubemap
