#pragma once
// What a case needs from the GL, written as the spec states it:
//   anyOf(glVersion(1, 3), extension("GL_ARB_texture_cube_map"))
//   anyOf(glVersion(1, 4), allOf(glVersion(1, 3), extension("GL_ARB_texture_env_crossbar")))
// Requirements are kept as alternatives (any one suffices), each a GL version with extensions;
// the runner skips a case none of whose alternatives holds and names them all in the reason.
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "harness/gl/info.hpp"

namespace glassay {

// One way to satisfy a case: at least this GL version and all of these extensions.
struct Requirement {
    gl::Version version{1, 0};
    std::vector<std::string> extensions;
    bool operator==(const Requirement&) const = default;
};

// Any one alternative suffices; none at all means GL 1.0.
using Requirements = std::vector<Requirement>;

inline Requirements glVersion(int major, int minor) {
    return {Requirement{{major, minor}, {}}};
}
inline Requirements extension(std::string name) {
    return {Requirement{{1, 0}, {std::move(name)}}};
}

// Every part at once: each combination of the parts' alternatives, with the highest version and
// the extensions of all, in the order written.
template <typename... Parts>
Requirements allOf(const Requirements& first, const Parts&... rest) {
    Requirements out = first;
    auto both = [&out](const Requirements& next) {
        Requirements combined;
        for (const Requirement& a : out)
            for (const Requirement& b : next) {
                Requirement r{std::max(a.version, b.version), a.extensions};
                r.extensions.insert(r.extensions.end(), b.extensions.begin(), b.extensions.end());
                combined.push_back(std::move(r));
            }
        out = std::move(combined);
    };
    (both(rest), ...);
    return out;
}

// Any part: the alternatives of all of them, in the order written.
template <typename... Parts>
Requirements anyOf(const Parts&... parts) {
    Requirements out;
    (out.insert(out.end(), parts.begin(), parts.end()), ...);
    return out;
}

}  // namespace glassay
