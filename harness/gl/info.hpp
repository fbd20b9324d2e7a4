#pragma once
// What a context says about itself: strings, version, extensions, and the limits glassay's
// effects depend on.
#include <map>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "harness/gl/api.hpp"

namespace glassay::gl {

struct Version {
    int major = 0, minor = 0;
    auto operator<=>(const Version&) const = default;
};

// What GetShaderPrecisionFormat returns for one stage and type: log2 of the range's magnitudes
// and the bits of precision (es_spec_3.2 7.12; GLSL ES 3.20 4.7.1).
struct PrecisionFormat {
    int rangeMin = 0, rangeMax = 0, precision = 0;
};

struct Info {
    ClientApi api = ClientApi::Gl;
    std::string vendor, renderer, versionString, glslVersion;
    Version version;
    bool compatibilityProfile = true;
    std::set<std::string> extensions;
    nlohmann::json limits = nlohmann::json::object();
    // "fragment.mediump_float", "vertex.highp_int", ...: where the context can be asked.
    std::map<std::string, PrecisionFormat> precisions;

    bool has(const std::string& extension) const { return extensions.count(extension) > 0; }
    bool es() const { return isEs(api); }
    bool atLeast(int major, int minor) const { return version >= Version{major, minor}; }
    // "GL 2.1", "OpenGL ES 1.1", "GL 4.5 core": the context's version as messages name it.
    std::string versionText() const {
        return std::string(es() ? specName(api) : "GL") + " " + std::to_string(version.major) +
               "." + std::to_string(version.minor) + (api == ClientApi::GlCore ? " core" : "");
    }
};

// Parses "4.5 (Compatibility Profile) Mesa 22.3.6" or "OpenGL ES 3.2 ..." into 4.5.
Version parseVersion(const std::string& s);

// Queries the current context. Limits are read only where the version or extension exposes them.
Info queryInfo(const Api& gl);

// A GL error enum as its name ("GL_INVALID_ENUM"), or hex when unknown.
std::string errorName(GLenum e);

}  // namespace glassay::gl
