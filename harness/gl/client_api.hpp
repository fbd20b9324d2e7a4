#pragma once
// The APIs a GL implementation exposes that glassay runs its effects on. A case belongs to one
// API; its id carries the API as a prefix ("gles1.cubemap.explicit.faces_16"), except on desktop
// compatibility GL, whose ids have no prefix: they are the ids baselines named before there was
// more than one API, and stay so.
#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace glassay {

enum class ClientApi {
    Gl,      // desktop OpenGL, compatibility profile: fixed function and the ARB extensions
    Gles1,   // OpenGL ES 1.1 (ES-CM): fixed function with the OES extensions, fixed-point calls
    Gles3,   // OpenGL ES 3.0 or later: GLSL ES shaders only, no fixed function
    GlCore,  // desktop OpenGL, core profile 3.3 or later: GLSL shaders only, no fixed function
};

inline constexpr std::array kClientApis = {ClientApi::Gl, ClientApi::Gles1, ClientApi::Gles3,
                                           ClientApi::GlCore};

// Its name on the command line, in results.json and as an id prefix: "gl", "gles1".
constexpr std::string_view toString(ClientApi a) {
    switch (a) {
        case ClientApi::Gl:
            return "gl";
        case ClientApi::Gles1:
            return "gles1";
        case ClientApi::Gles3:
            return "gles3";
        case ClientApi::GlCore:
            return "glcore";
    }
    return "?";
}

// OpenGL ES of any version.
constexpr bool isEs(ClientApi a) {
    return a == ClientApi::Gles1 || a == ClientApi::Gles3;
}

// Draws only through shaders: no fixed function, no client arrays, no immediate mode
// (es_spec_3.2 and glspec46.core have neither texgen nor texture environments).
constexpr bool shaderOnly(ClientApi a) {
    return a == ClientApi::Gles3 || a == ClientApi::GlCore;
}

// How a message names it: "OpenGL", "OpenGL ES" (a version follows: "OpenGL ES 1.1").
constexpr std::string_view specName(ClientApi a) {
    return isEs(a) ? "OpenGL ES" : "OpenGL";
}

inline std::optional<ClientApi> clientApiFromString(std::string_view s) {
    for (ClientApi a : kClientApis)
        if (toString(a) == s) return a;
    return std::nullopt;
}

// "gl, gles1": what an unknown --api name is told.
inline std::string knownClientApis() {
    std::string out;
    for (ClientApi a : kClientApis) out += (out.empty() ? "" : ", ") + std::string(toString(a));
    return out;
}

// What a case id starts with on this API: "" for desktop GL, else the name and a dot.
inline std::string idPrefix(ClientApi a) {
    return a == ClientApi::Gl ? std::string() : std::string(toString(a)) + ".";
}

// The API an id belongs to, from its prefix.
inline ClientApi clientApiOfId(std::string_view id) {
    for (ClientApi a : kClientApis)
        if (a != ClientApi::Gl && id.starts_with(idPrefix(a))) return a;
    return ClientApi::Gl;
}

// The id without its API prefix: "cubemap.explicit.faces_16" for both APIs.
inline std::string_view idWithoutApi(std::string_view id) {
    return id.substr(idPrefix(clientApiOfId(id)).size());
}

}  // namespace glassay
