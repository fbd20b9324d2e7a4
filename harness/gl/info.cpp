#include "harness/gl/info.hpp"

#include <cstdio>
#include <regex>
#include <sstream>

namespace glassay::gl {

namespace {

std::string str(const Api& gl, GLenum name) {
    const GLubyte* s = gl.GetString(name);
    return s ? reinterpret_cast<const char*>(s) : "";
}

std::set<std::string> extensionsOf(const Api& gl, Version v) {
    std::set<std::string> out;
    if (v >= Version{3, 0} && gl.GetStringi) {
        GLint n = 0;
        gl.GetIntegerv(GL_NUM_EXTENSIONS, &n);
        for (GLint i = 0; i < n; ++i) {
            if (const GLubyte* e = gl.GetStringi(GL_EXTENSIONS, i))
                out.insert(reinterpret_cast<const char*>(e));
        }
        if (!out.empty()) return out;
    }
    std::istringstream words(str(gl, GL_EXTENSIONS));
    for (std::string w; words >> w;) out.insert(w);
    return out;
}

struct LimitQuery {
    const char* name;
    GLenum pname;
    int count;  // values returned
    bool isFloat;
    Version since;          // desktop core version that guarantees the query
    const char* extension;  // or this desktop extension; null when only the version counts
    // On OpenGL ES 1.1 and on ES 3: "" where the query is core there, an extension that adds
    // it, or null.
    const char* es1;
    const char* es3;
    bool core;  // in the core profile (glspec46.core table 23.x) from `since` on
};

// The limits glassay's four effects depend on, each with where the spec introduces it (ES 1.1:
// es_full_spec_1.1 table 6.21 and the extension pack).
constexpr LimitQuery kLimits[] = {
    {"MAX_TEXTURE_SIZE", GL_MAX_TEXTURE_SIZE, 1, false, {1, 0}, nullptr, "", "", true},
    {"MAX_VIEWPORT_DIMS", GL_MAX_VIEWPORT_DIMS, 2, false, {1, 0}, nullptr, "", "", true},
    {"SUBPIXEL_BITS", GL_SUBPIXEL_BITS, 1, false, {1, 0}, nullptr, "", "", true},
    {"MAX_CUBE_MAP_TEXTURE_SIZE",
     GL_MAX_CUBE_MAP_TEXTURE_SIZE,
     1,
     false,
     {1, 3},
     "GL_ARB_texture_cube_map",
     "GL_OES_texture_cube_map",
     "",
     true},
    {"MAX_TEXTURE_UNITS",
     GL_MAX_TEXTURE_UNITS,
     1,
     false,
     {1, 3},
     "GL_ARB_multitexture",
     "",
     nullptr,
     false},
    {"MAX_TEXTURE_IMAGE_UNITS",
     GL_MAX_TEXTURE_IMAGE_UNITS,
     1,
     false,
     {2, 0},
     nullptr,
     nullptr,
     "",
     true},
    {"MAX_TEXTURE_LOD_BIAS",
     GL_MAX_TEXTURE_LOD_BIAS,
     1,
     true,
     {1, 4},
     "GL_EXT_texture_lod_bias",
     "GL_EXT_texture_lod_bias",
     nullptr,
     true},
    {"MAX_TEXTURE_MAX_ANISOTROPY",
     GL_MAX_TEXTURE_MAX_ANISOTROPY,
     1,
     true,
     {4, 6},
     "GL_EXT_texture_filter_anisotropic",
     "GL_EXT_texture_filter_anisotropic",
     "GL_EXT_texture_filter_anisotropic",
     true},
    {"MAX_RENDERBUFFER_SIZE",
     GL_MAX_RENDERBUFFER_SIZE,
     1,
     false,
     {3, 0},
     "GL_ARB_framebuffer_object",
     "GL_OES_framebuffer_object",
     "",
     true},
};

bool exposes(const Info& info, const LimitQuery& q) {
    auto es = [&](const char* ext) { return ext && (!*ext || info.has(ext)); };
    if (info.api == ClientApi::Gles1) return es(q.es1);
    if (info.api == ClientApi::Gles3) return es(q.es3);
    if (info.api == ClientApi::GlCore && !q.core) return false;
    return info.version >= q.since || (q.extension && info.has(q.extension));
}

// GetShaderPrecisionFormat: ES 3.0 (es_spec_3.2 7.12, glspec46.core 7.14) and desktop 4.1 or
// ARB_ES2_compatibility.
void queryPrecisions(const Api& gl, Info& info) {
    const bool exposed =
        info.api == ClientApi::Gles3 || info.atLeast(4, 1) || info.has("GL_ARB_ES2_compatibility");
    if (!exposed || !gl.GetShaderPrecisionFormat) return;
    constexpr std::pair<GLenum, const char*> kStages[] = {{GL_VERTEX_SHADER, "vertex"},
                                                          {GL_FRAGMENT_SHADER, "fragment"}};
    constexpr std::pair<GLenum, const char*> kTypes[] = {
        {GL_LOW_FLOAT, "lowp_float"},   {GL_MEDIUM_FLOAT, "mediump_float"},
        {GL_HIGH_FLOAT, "highp_float"}, {GL_LOW_INT, "lowp_int"},
        {GL_MEDIUM_INT, "mediump_int"}, {GL_HIGH_INT, "highp_int"}};
    nlohmann::json all = nlohmann::json::object();
    for (const auto& [stage, stageName] : kStages)
        for (const auto& [type, typeName] : kTypes) {
            GLint range[2] = {0, 0};
            GLint precision = 0;
            gl.GetShaderPrecisionFormat(stage, type, range, &precision);
            const std::string key = std::string(stageName) + "." + typeName;
            info.precisions[key] = {range[0], range[1], precision};
            all[key] = {range[0], range[1], precision};
        }
    info.limits["SHADER_PRECISION_FORMAT"] = all;
}

}  // namespace

Version parseVersion(const std::string& s) {
    static const std::regex re(R"((\d+)\.(\d+))");
    std::smatch m;
    if (!std::regex_search(s, m, re)) return {};
    return {std::stoi(m[1]), std::stoi(m[2])};
}

Info queryInfo(const Api& gl) {
    Info info;
    info.api = gl.client;
    info.vendor = str(gl, GL_VENDOR);
    info.renderer = str(gl, GL_RENDERER);
    info.versionString = str(gl, GL_VERSION);
    info.version = parseVersion(info.versionString);
    if (info.api != ClientApi::Gles1 && info.version >= Version{2, 0})
        info.glslVersion = str(gl, GL_SHADING_LANGUAGE_VERSION);
    info.extensions = extensionsOf(gl, info.version);
    info.compatibilityProfile = info.api == ClientApi::Gl;
    if (!info.es() && info.version >= Version{3, 2}) {
        GLint mask = 0;
        gl.GetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
        info.compatibilityProfile = (mask & GL_CONTEXT_CORE_PROFILE_BIT) == 0;
    }
    for (const LimitQuery& q : kLimits) {
        if (!exposes(info, q)) continue;
        GLfloat f[4] = {};
        GLint i[4] = {};
        if (q.isFloat)
            gl.GetFloatv(q.pname, f);
        else
            gl.GetIntegerv(q.pname, i);
        auto value = [&](int k) -> nlohmann::json {
            if (q.isFloat) return f[k];
            return i[k];
        };
        if (q.count == 1) {
            info.limits[q.name] = value(0);
        } else {
            nlohmann::json arr = nlohmann::json::array();
            for (int k = 0; k < q.count; ++k) arr.push_back(value(k));
            info.limits[q.name] = arr;
        }
    }
    queryPrecisions(gl, info);
    // Bounded: a lost context may report an error on every call.
    for (int k = 0; k < 16 && gl.GetError() != GL_NO_ERROR; ++k) {
    }
    return info;
}

std::string errorName(GLenum e) {
    switch (e) {
        case GL_NO_ERROR:
            return "GL_NO_ERROR";
        case GL_INVALID_ENUM:
            return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE:
            return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION:
            return "GL_INVALID_OPERATION";
        case GL_STACK_OVERFLOW:
            return "GL_STACK_OVERFLOW";
        case GL_STACK_UNDERFLOW:
            return "GL_STACK_UNDERFLOW";
        case GL_OUT_OF_MEMORY:
            return "GL_OUT_OF_MEMORY";
        case GL_INVALID_FRAMEBUFFER_OPERATION:
            return "GL_INVALID_FRAMEBUFFER_OPERATION";
        default: {
            char buf[16];
            std::snprintf(buf, sizeof buf, "0x%04X", e);
            return buf;
        }
    }
}

}  // namespace glassay::gl
