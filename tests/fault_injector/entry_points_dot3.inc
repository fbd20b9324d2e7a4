// Entry points that only the dot3 faults wrap or call (same form as entry_points.inc). An entry
// point is listed once across entry_points*.inc: check the others first.
GLASSAY_ENTRY_POINT(glDrawArrays, void, (GLenum mode, GLint first, GLsizei count),
                    (mode, first, count))
GLASSAY_ENTRY_POINT(glDrawElements, void,
                    (GLenum mode, GLsizei count, GLenum type, const void* indices),
                    (mode, count, type, indices))
GLASSAY_ENTRY_POINT(glActiveTexture, void, (GLenum texture), (texture))
GLASSAY_ENTRY_POINT(glGetTexEnviv, void, (GLenum target, GLenum pname, GLint* params),
                    (target, pname, params))
GLASSAY_ENTRY_POINT(glGetTexEnvfv, void, (GLenum target, GLenum pname, GLfloat* params),
                    (target, pname, params))
GLASSAY_ENTRY_POINT(glTexEnvi, void, (GLenum target, GLenum pname, GLint param),
                    (target, pname, param))
GLASSAY_ENTRY_POINT(glTexEnvf, void, (GLenum target, GLenum pname, GLfloat param),
                    (target, pname, param))
GLASSAY_ENTRY_POINT(glTexEnvfv, void, (GLenum target, GLenum pname, const GLfloat* params),
                    (target, pname, params))
// OpenGL ES 1.1's fixed-point forms (es_full_spec_1.1 3.7.12), declared in gl_headers.hpp.
GLASSAY_ENTRY_POINT(glTexEnvx, void, (GLenum target, GLenum pname, GLfixed param),
                    (target, pname, param))
GLASSAY_ENTRY_POINT(glTexEnvxv, void, (GLenum target, GLenum pname, const GLfixed* params),
                    (target, pname, params))
GLASSAY_ENTRY_POINT(glShadeModel, void, (GLenum mode), (mode))
GLASSAY_ENTRY_POINT(glGetPointerv, void, (GLenum pname, void** params), (pname, params))
GLASSAY_ENTRY_POINT(glVertexPointer, void,
                    (GLint size, GLenum type, GLsizei stride, const void* pointer),
                    (size, type, stride, pointer))
GLASSAY_ENTRY_POINT(glTexCoordPointer, void,
                    (GLint size, GLenum type, GLsizei stride, const void* pointer),
                    (size, type, stride, pointer))
GLASSAY_ENTRY_POINT(glClientActiveTexture, void, (GLenum texture), (texture))
GLASSAY_ENTRY_POINT(glPushMatrix, void, (void), ())
GLASSAY_ENTRY_POINT(glPopMatrix, void, (void), ())
GLASSAY_ENTRY_POINT(glLoadIdentity, void, (void), ())
// The shader-only APIs (OpenGL ES 3, core profile); glShaderSource, which mediump-dot-6-bits
// rewrites, is in entry_points.inc.
GLASSAY_ENTRY_POINT(glGetShaderPrecisionFormat, void,
                    (GLenum shadertype, GLenum precisiontype, GLint* range, GLint* precision),
                    (shadertype, precisiontype, range, precision))
GLASSAY_ENTRY_POINT(glUniform3f, void, (GLint location, GLfloat v0, GLfloat v1, GLfloat v2),
                    (location, v0, v1, v2))
