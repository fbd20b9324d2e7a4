#include "harness/gl/program.hpp"

#include <algorithm>
#include <string>

namespace glassay::gl {

namespace {

// The info log of a shader or a program: the same two queries under the object's own names.
template <auto GetParameter, auto GetLog>
std::string infoLog(const Api& gl, GLuint object) {
    GLint length = 0;
    (gl.*GetParameter)(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    GLsizei written = 0;
    (gl.*GetLog)(object, length, &written, log.data());
    log.resize(static_cast<std::size_t>(std::max(written, 0)));
    return log;
}

std::string shaderLog(const Api& gl, GLuint shader) {
    return infoLog<&Api::GetShaderiv, &Api::GetShaderInfoLog>(gl, shader);
}

std::string programLog(const Api& gl, GLuint program) {
    return infoLog<&Api::GetProgramiv, &Api::GetProgramInfoLog>(gl, program);
}

// A compiled shader object, or 0 with the log in `log`.
GLuint compile(const Api& gl, GLenum stage, const std::string& source, std::string& log) {
    const GLuint shader = gl.CreateShader(stage);
    if (!shader) {
        log = "glCreateShader returned 0";
        return 0;
    }
    const GLchar* text = source.c_str();
    gl.ShaderSource(shader, 1, &text, nullptr);
    gl.CompileShader(shader);
    GLint ok = GL_FALSE;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE) return shader;
    log = shaderLog(gl, shader);
    gl.DeleteShader(shader);
    return 0;
}

}  // namespace

ProgramBuild buildProgram(const Api& gl, const std::string& vertexSource,
                          const std::string& fragmentSource,
                          std::initializer_list<const char*> attributes) {
    ProgramBuild out;
    const GLuint vs = compile(gl, GL_VERTEX_SHADER, vertexSource, out.log);
    if (!vs) {
        out.failedStage = "vertex shader";
        return out;
    }
    const GLuint fs = compile(gl, GL_FRAGMENT_SHADER, fragmentSource, out.log);
    if (!fs) {
        gl.DeleteShader(vs);
        out.failedStage = "fragment shader";
        return out;
    }
    const GLuint program = gl.CreateProgram();
    gl.AttachShader(program, vs);
    gl.AttachShader(program, fs);
    GLuint location = 0;
    for (const char* name : attributes) gl.BindAttribLocation(program, location++, name);
    gl.LinkProgram(program);
    // Attached shaders are flagged for deletion and go with the program (GL 4.6 7.1).
    gl.DeleteShader(vs);
    gl.DeleteShader(fs);
    GLint ok = GL_FALSE;
    gl.GetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        out.failedStage = "program link";
        out.log = programLog(gl, program);
        gl.DeleteProgram(program);
        return out;
    }
    out.program.emplace(gl, program);
    return out;
}

VertexData::VertexData(const Api& gl, std::span<const GLfloat> data,
                       std::initializer_list<Attribute> layout)
    : gl_(gl), vao_(gl), buffer_(gl) {
    gl.GetIntegerv(GL_VERTEX_ARRAY_BINDING, &previousVao_);
    gl.GetIntegerv(GL_ARRAY_BUFFER_BINDING, &previousBuffer_);
    GLint stride = 0;
    for (const Attribute& a : layout) stride += a.components;
    vertices_ = stride ? static_cast<GLsizei>(data.size() / static_cast<std::size_t>(stride)) : 0;
    gl.BindVertexArray(vao_.id());
    gl.BindBuffer(GL_ARRAY_BUFFER, buffer_.id());
    gl.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size_bytes()), data.data(),
                  GL_STATIC_DRAW);
    std::size_t offset = 0;
    for (const Attribute& a : layout) {
        gl.EnableVertexAttribArray(a.location);
        gl.VertexAttribPointer(a.location, a.components, GL_FLOAT, GL_FALSE,
                               stride * static_cast<GLsizei>(sizeof(GLfloat)),
                               reinterpret_cast<const void*>(offset * sizeof(GLfloat)));
        offset += static_cast<std::size_t>(a.components);
    }
}

VertexData::~VertexData() {
    gl_.BindVertexArray(static_cast<GLuint>(previousVao_));
    gl_.BindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(previousBuffer_));
}

void VertexData::draw(GLenum mode) const {
    gl_.BindVertexArray(vao_.id());  // another VertexData may have been made since
    gl_.DrawArrays(mode, 0, vertices_);
}

}  // namespace glassay::gl
