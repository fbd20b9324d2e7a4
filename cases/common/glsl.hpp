#pragma once
// What shader cases share on OpenGL ES 3 and the core profile: the version line of their GLSL,
// and the verdict when a valid shader does not build. A driver that rejects a valid shader fails
// the case with the stage and the info log; nothing throws (es_spec_3.2 7.1, glspec46.core 7.1:
// COMPILE_STATUS and LINK_STATUS report it, the case does not crash on it).
#include <string>

#include <fmt/format.h>

#include "harness/case.hpp"
#include "harness/gl/program.hpp"

namespace glassay::cases {

// "#version 300 es" with a default float precision on ES 3 (GLSL ES 3.20 4.7.4: a fragment
// shader has none of its own), "#version 330 core" on the core profile. `esPrecision` is the
// default fragment float precision; desktop GLSL accepts and ignores the qualifier (4.60 4.7).
inline std::string glslHeader(const CaseContext& ctx, const char* esPrecision = "highp") {
    if (ctx.es()) return fmt::format("#version 300 es\nprecision {} float;\n", esPrecision);
    return "#version 330 core\n";
}

// The GLSL the header names, as messages cite it: "GLSL ES 3.00", "GLSL 3.30".
inline std::string glslName(const CaseContext& ctx) {
    return ctx.es() ? "GLSL ES 3.00" : "GLSL 3.30";
}

// The first line of a log, for the one-line message (the whole log goes to the case's info).
inline std::string firstLine(const std::string& log) {
    const std::string line = log.substr(0, log.find('\n'));
    return line.empty() ? "(empty info log)" : line;
}

// The failing verdict for a program that did not compile or link.
inline Verdict buildFailure(const CaseContext& ctx, const gl::ProgramBuild& build,
                            const std::string& what) {
    Verdict v = Verdict::fail(fmt::format(
        "the {} of {} ({}, valid) did not build: {}; a conforming compiler accepts it "
        "({} 7.1)",
        build.failedStage, what, glslName(ctx), firstLine(build.log),
        ctx.es() ? "es_spec_3.2" : "glspec46.core"));
    v.info["shader.stage"] = build.failedStage;
    v.info["shader.log"] = build.log.empty() ? "(empty)" : build.log;
    return v;
}

}  // namespace glassay::cases
