// Every GL entry point the injector can wrap, as
//   GLASSAY_ENTRY_POINT(name, return type, (parameters), (arguments))
// The parameters must match <GL/gl.h>/<GL/glext.h>: the exported wrapper is compiled against the
// real prototype. Add a line here before a fault hooks (or calls) a new entry point.
GLASSAY_ENTRY_POINT(glGetString, const GLubyte*, (GLenum name), (name))
GLASSAY_ENTRY_POINT(glFinish, void, (void), ())
GLASSAY_ENTRY_POINT(glReadPixels, void,
                    (GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type,
                     void* pixels),
                    (x, y, width, height, format, type, pixels))
GLASSAY_ENTRY_POINT(glTexImage2D, void,
                    (GLenum target, GLint level, GLint internalformat, GLsizei width,
                     GLsizei height, GLint border, GLenum format, GLenum type, const void* pixels),
                    (target, level, internalformat, width, height, border, format, type, pixels))
GLASSAY_ENTRY_POINT(glTexParameterf, void, (GLenum target, GLenum pname, GLfloat param),
                    (target, pname, param))
GLASSAY_ENTRY_POINT(glTexParameteri, void, (GLenum target, GLenum pname, GLint param),
                    (target, pname, param))
GLASSAY_ENTRY_POINT(glTexParameterfv, void, (GLenum target, GLenum pname, const GLfloat* params),
                    (target, pname, params))
GLASSAY_ENTRY_POINT(glTexParameteriv, void, (GLenum target, GLenum pname, const GLint* params),
                    (target, pname, params))
GLASSAY_ENTRY_POINT(glSamplerParameterf, void, (GLuint sampler, GLenum pname, GLfloat param),
                    (sampler, pname, param))
GLASSAY_ENTRY_POINT(glSamplerParameteri, void, (GLuint sampler, GLenum pname, GLint param),
                    (sampler, pname, param))
GLASSAY_ENTRY_POINT(glSamplerParameterfv, void,
                    (GLuint sampler, GLenum pname, const GLfloat* param), (sampler, pname, param))
GLASSAY_ENTRY_POINT(glSamplerParameteriv, void, (GLuint sampler, GLenum pname, const GLint* param),
                    (sampler, pname, param))
GLASSAY_ENTRY_POINT(glGetIntegerv, void, (GLenum pname, GLint* data), (pname, data))
// Per feature
#include "entry_points_cubemap.inc"
#include "entry_points_aniso.inc"
#include "entry_points_dot3.inc"
#include "entry_points_stencil.inc"
// The GLSL a case hands the driver (the shader APIs; the harness's and several families' faults).
GLASSAY_ENTRY_POINT(glShaderSource, void,
                    (GLuint shader, GLsizei count, const GLchar* const* string,
                     const GLint* length),
                    (shader, count, string, length))
