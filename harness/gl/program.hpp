#pragma once
// GLSL programs and the vertex buffers shader cases draw from (GL 2.0+, OpenGL ES 3.0).
// Compiling and linking never throws on a driver's refusal: a valid shader the driver cannot
// compile is a verdict, so the failure comes back with its stage and the info log.
#include <initializer_list>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>

#include "harness/gl/api.hpp"
#include "harness/gl/objects.hpp"

namespace glassay::gl {

using Buffer = Handle<&Api::GenBuffers, &Api::DeleteBuffers>;
using VertexArray = Handle<&Api::GenVertexArrays, &Api::DeleteVertexArrays>;

// A linked program object; deleted with the Api it came from.
class Program {
  public:
    Program(const Api& gl, GLuint id) : gl_(&gl), id_(id) {}
    ~Program() {
        if (id_) gl_->DeleteProgram(id_);
    }
    Program(Program&& o) noexcept : gl_(o.gl_), id_(std::exchange(o.id_, 0)) {}
    Program& operator=(Program&& o) noexcept {
        std::swap(gl_, o.gl_);
        std::swap(id_, o.id_);
        return *this;
    }
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;

    GLuint id() const { return id_; }
    void use() const { gl_->UseProgram(id_); }
    // -1 where the program has no active uniform of that name (GL 4.6 7.6).
    GLint uniform(const char* name) const { return gl_->GetUniformLocation(id_, name); }

  private:
    const Api* gl_;
    GLuint id_ = 0;
};

// What compiling and linking two shaders gave: a program, or the stage that failed and its log.
struct ProgramBuild {
    std::optional<Program> program;
    std::string failedStage;  // "vertex shader", "fragment shader", "program link"; "" on success
    std::string log;          // the info log of the stage that failed (may be empty)
    explicit operator bool() const { return program.has_value(); }
};

// A valid program of the harness's own (the stencil readback's) that the driver did not build:
// the driver's failure, so the runner makes it the case's failing verdict, not an internal error.
struct ProgramBuildError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Compiles both stages, binds the attribute names to locations 0, 1, ... in the order given,
// and links. GL errors raised on the way are left for the caller to check.
ProgramBuild buildProgram(const Api& gl, const std::string& vertexSource,
                          const std::string& fragmentSource,
                          std::initializer_list<const char*> attributes = {});

// One vertex attribute of an interleaved float array: its location and component count.
struct Attribute {
    GLuint location;
    GLint components;
};

// Float vertices in a buffer, laid out as `layout` interleaved, in a vertex array object (the
// core profile draws only from one, glspec46.core 10.3.1). Binds the VAO when made and at each
// draw; destroying it binds the vertex array and buffer that were bound when it was made.
class VertexData {
  public:
    VertexData(const Api& gl, std::span<const GLfloat> data,
               std::initializer_list<Attribute> layout);
    ~VertexData();
    VertexData(const VertexData&) = delete;
    VertexData& operator=(const VertexData&) = delete;
    GLsizei vertices() const { return vertices_; }
    void draw(GLenum mode) const;

  private:
    const Api& gl_;
    VertexArray vao_;
    Buffer buffer_;
    GLsizei vertices_ = 0;
    GLint previousVao_ = 0, previousBuffer_ = 0;
};

}  // namespace glassay::gl
