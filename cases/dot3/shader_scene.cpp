#include "cases/dot3/shader_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include "cases/common/glsl.hpp"
#include "reference/dot3/normal_map.hpp"

namespace glassay::cases::dot3 {

namespace ref = reference::dot3;

namespace {

constexpr int kNormalMapSize = 64;
constexpr double kBumpiness = 0.3;
constexpr int kCubeSize = 32;  // as dot3.normalization.cube_map's
constexpr int kCells = 2;
// The point light of the interpolated vectors, in units of the quad (0..1 across), close to the
// surface so the vertex vectors lie far apart and their interpolation shortens visibly.
constexpr glm::dvec3 kLight = {0.35, 0.6, 0.3};

// One more unit either way on the UNORM result: the readback tolerance of the family's other
// bounds (reference/dot3/precision.hpp, kFinalSlackUnits), which a readback off by one unit
// (the harmless-readback-ulp fault) must not fail.
constexpr int kReadbackUnits = 1;

glm::vec3 quadrantLight(int q) {
    const double a = (q * 90.0 + 23.0) * M_PI / 180.0;
    return glm::vec3(glm::normalize(glm::dvec3(0.6 * std::cos(a), 0.6 * std::sin(a), 0.8)));
}

}  // namespace

ShaderScene::ShaderScene(int width, int height, ShaderLight light)
    : width_(width),
      height_(height),
      light_(light),
      normals_(
          ref::normalMapFromHeights(ref::bumpyHeights(kNormalMapSize, kNormalMapSize), kBumpiness)),
      cube_(light == ShaderLight::CubeMap ? ref::normalizationCubeMap(kCubeSize) : ref::CubeMap{}),
      mesh_(ref::gridMesh(
          0, 0, width, height, kCells,
          std::vector<std::array<int, 4>>((kCells + 1) * (kCells + 1), {0, 0, 0, 255}))) {
    // The vertex vectors as the GL receives them (floats), so the reference interpolates those.
    for (const glm::dvec2& pos : mesh_.positions) {
        const glm::dvec3 at(pos.x / width, pos.y / height, 0.0);
        mesh_.texcoords.push_back(glm::dvec3(glm::vec3(glm::normalize(kLight - at))));
    }
    for (int q = 0; q < 4; ++q) quadrantLights_.push_back(quadrantLight(q));
}

std::string ShaderScene::vertexSource(const CaseContext& ctx) const {
    return glslHeader(ctx) +
           "in vec2 position;\n"
           "in vec3 vector;\n"
           "out vec3 lightVector;\n"
           "void main() {\n"
           "    lightVector = vector;\n"
           "    gl_Position = vec4(position, 0.0, 1.0);\n"
           "}\n";
}

std::string ShaderScene::fragmentSource(const CaseContext& ctx, const char* precision,
                                        bool rgba) const {
    std::string s = glslHeader(ctx, precision);
    if (ctx.es())  // texture results at the case's precision, not the default lowp (4.7.4)
        s += fmt::format("precision {0} sampler2D;\nprecision {0} samplerCube;\n", precision);
    else  // declared on desktop too, where it must change nothing (GLSL 4.60 4.7)
        s += fmt::format("precision {} float;\n", precision);
    s += "uniform sampler2D normalMap;\nuniform samplerCube normalizer;\nuniform vec3 light;\n"
         "in vec3 lightVector;\nout vec4 color;\nvoid main() {\n";
    s += fmt::format(
        "    vec3 n = texelFetch(normalMap, ivec2(gl_FragCoord.xy) % {}, 0).rgb * 2.0 - 1.0;\n",
        kNormalMapSize);
    switch (light_) {
        case ShaderLight::Uniform:
            s += "    vec3 l = light;\n";
            break;
        case ShaderLight::Interpolated:
            s += "    vec3 l = lightVector;\n";
            break;
        case ShaderLight::CubeMap:
            s += "    vec3 l = texture(normalizer, lightVector).rgb * 2.0 - 1.0;\n";
            break;
    }
    s += "    float d = clamp(dot(n, l), 0.0, 1.0);\n";
    s += rgba ? "    color = vec4(d);\n}\n" : "    color = vec4(vec3(d), 1.0);\n}\n";
    return s;
}

namespace {

// Storage first, texels after (TexSubImage2D), as dot3.normalization fills its cube map: the
// cube map family's upload faults stay out of this family's results.
void upload(const gl::Api& gl, GLenum target, const core::Image8& img) {
    gl.TexImage2D(target, 0, GL_RGBA8, img.width, img.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                  nullptr);
    gl.TexSubImage2D(target, 0, 0, 0, img.width, img.height, GL_RGBA, GL_UNSIGNED_BYTE,
                     img.data.data());
}

void nearestClampToEdge(const gl::Api& gl, GLenum target) {
    gl.TexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);  // complete without mipmaps
    gl.TexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

}  // namespace

core::Image8 ShaderScene::render(CaseContext& ctx, const gl::Program& program) const {
    const auto& gl = ctx.gl;
    auto t = ctx.phase(Phase::Render);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl::Texture normalTex(gl), cubeTex(gl);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, normalTex.id());
    upload(gl, GL_TEXTURE_2D, normals_);
    nearestClampToEdge(gl, GL_TEXTURE_2D);
    if (light_ == ShaderLight::CubeMap) {
        gl.ActiveTexture(GL_TEXTURE1);
        gl.BindTexture(GL_TEXTURE_CUBE_MAP, cubeTex.id());
        for (int f = 0; f < 6; ++f) upload(gl, GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, cube_.faces[f]);
        nearestClampToEdge(gl, GL_TEXTURE_CUBE_MAP);
        gl.ActiveTexture(GL_TEXTURE0);
    }
    program.use();
    gl.Uniform1i(program.uniform("normalMap"), 0);
    gl.Uniform1i(program.uniform("normalizer"), 1);

    std::vector<GLfloat> data;  // per vertex: position in NDC, light vector
    for (const auto& tri : mesh_.triangles)
        for (int v : tri) {
            const glm::dvec2 p = mesh_.positions[v];
            const glm::dvec3 l = mesh_.texcoords[v];
            for (double f : {2 * p.x / width_ - 1, 2 * p.y / height_ - 1, l.x, l.y, l.z})
                data.push_back(static_cast<GLfloat>(f));
        }
    const gl::VertexData vertices(gl, data, {{0, 2}, {1, 3}});
    if (light_ != ShaderLight::Uniform) {
        vertices.draw(GL_TRIANGLES);
    } else {
        // One draw per quadrant, scissored, its light a uniform.
        gl.Enable(GL_SCISSOR_TEST);
        for (int q = 0; q < 4; ++q) {
            const int x0 = (q % 2) * (width_ / 2), y0 = (q / 2) * (height_ / 2);
            gl.Scissor(x0, y0, (q % 2) ? width_ - x0 : width_ / 2,
                       (q / 2) ? height_ - y0 : height_ / 2);
            const glm::vec3 l = quadrantLights_[q];
            gl.Uniform3f(program.uniform("light"), l.x, l.y, l.z);
            vertices.draw(GL_TRIANGLES);
        }
        gl.Disable(GL_SCISSOR_TEST);
    }
    gl.UseProgram(0);
    return ctx.readColor();
}

ShaderScene::LightSample ShaderScene::lightAt(const ref::MeshIndex* index, int x, int y,
                                              const ref::ShaderDot3& dot3) const {
    const ref::ShaderPrecision p = dot3.precision();
    LightSample l{};
    if (light_ == ShaderLight::Uniform) {
        const int q = (x >= width_ / 2 ? 1 : 0) + (y >= height_ / 2 ? 2 : 0);
        l.exact = glm::dvec3(quadrantLights_[q]);
        for (int i = 0; i < 3; ++i)  // converted to the uniform's precision
            l.held[i] = ref::rounded(ref::Interval::exact(l.exact[i]), p);
        return l;
    }
    const auto at = index->locate(x, y);
    if (!at) return l;  // not reached: the quad covers every pixel center
    // The interpolated output (es_spec_3.2 13.7.1 equation 13.7, glspec46.core 14.6.1
    // equation 14.9) held at the fragment input's precision.
    const auto v = ref::interpolatedTexcoord(mesh_, *at);
    for (int i = 0; i < 3; ++i) {
        l.exact[i] = (v[i].lo + v[i].hi) / 2;
        l.held[i] = ref::rounded(v[i], p);
    }
    if (light_ == ShaderLight::Interpolated) return l;
    const ref::ColorInterval texel = ref::cubeNearest(cube_, l.held);
    const ref::ColorInterval exactTexel =
        ref::cubeNearest(cube_, {ref::Interval::exact(l.exact.x), ref::Interval::exact(l.exact.y),
                                 ref::Interval::exact(l.exact.z)});
    for (int i = 0; i < 3; ++i) {
        l.held[i] = dot3.decodedByte(texel[i]);
        l.exact[i] = exactTexel[i].lo + exactTexel[i].hi - 1.0;  // 2 * midpoint - 1
    }
    return l;
}

core::ByteBounds ShaderScene::bounds(ref::ShaderPrecision p, bool rgba) const {
    core::ByteBounds b(width_, height_);
    std::optional<ref::MeshIndex> index;
    if (light_ != ShaderLight::Uniform) index.emplace(mesh_, 0, 0, width_, height_);
    const ref::ShaderDot3 dot3(p);
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            const auto* t = &normals_.at(x % kNormalMapSize, y % kNormalMapSize, 0);
            const std::array<int, 3> n = {t[0], t[1], t[2]};
            const LightSample l = lightAt(index ? &*index : nullptr, x, y, dot3);
            const ref::UnormBytes bytes = ref::unormBytes(dot3(n, l.held));
            // The exact value, for the error maps: the same arithmetic without rounding.
            const glm::dvec3 normal = ref::decodeVector(n[0], n[1], n[2]);
            const float mid =
                static_cast<float>(255.0 * std::clamp(glm::dot(normal, l.exact), 0.0, 1.0));
            auto* lo = &b.lo.at(x, y, 0);
            auto* hi = &b.hi.at(x, y, 0);
            auto* exact = &b.exact.at(x, y, 0);
            for (int c = 0; c < 4; ++c) {
                const bool one = c == 3 && !rgba;  // vec4(d, d, d, 1.0): 1.0 converts to 255
                lo[c] = static_cast<std::uint8_t>(one ? 255 - kReadbackUnits
                                                      : std::max(bytes.lo - kReadbackUnits, 0));
                hi[c] =
                    static_cast<std::uint8_t>(one ? 255 : std::min(bytes.hi + kReadbackUnits, 255));
                exact[c] = one ? 255.f : mid;
            }
        }
    return b;
}

}  // namespace glassay::cases::dot3
