#pragma once
// GL prototypes and enums for the injector. GL_GLEXT_PROTOTYPES makes <GL/glext.h> declare the
// extension entry points (glSamplerParameterf...), so every exported wrapper is checked against
// its real prototype. Headers only: the injector links no GL library.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

// OpenGL ES 1.1 entry points that desktop headers do not declare (es_full_spec_1.1 and
// OES_texture_cube_map), declared here so that the exported wrappers of ES names are checked
// against a prototype too. Mixing in <GLES/gl.h> would redefine every desktop one.
extern "C" {
GLAPI void APIENTRY glTexGeniOES(GLenum coord, GLenum pname, GLint param);
GLAPI void APIENTRY glTexGenfOES(GLenum coord, GLenum pname, GLfloat param);
GLAPI void APIENTRY glTexGenfvOES(GLenum coord, GLenum pname, const GLfloat* params);
GLAPI void APIENTRY glTexGenivOES(GLenum coord, GLenum pname, const GLint* params);
GLAPI void APIENTRY glGetTexGenivOES(GLenum coord, GLenum pname, GLint* params);
GLAPI void APIENTRY glGetTexGenfvOES(GLenum coord, GLenum pname, GLfloat* params);
GLAPI void APIENTRY glTexEnvx(GLenum target, GLenum pname, GLfixed param);
GLAPI void APIENTRY glTexEnvxv(GLenum target, GLenum pname, const GLfixed* params);
GLAPI void APIENTRY glGetTexEnvxv(GLenum target, GLenum pname, GLfixed* params);
GLAPI void APIENTRY glTexParameterx(GLenum target, GLenum pname, GLfixed param);
GLAPI void APIENTRY glTexParameterxv(GLenum target, GLenum pname, const GLfixed* params);
GLAPI void APIENTRY glGetTexParameterxv(GLenum target, GLenum pname, GLfixed* params);
GLAPI void APIENTRY glOrthof(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f);
GLAPI void APIENTRY glFrustumf(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f);
GLAPI void APIENTRY glClearDepthf(GLfloat depth);
GLAPI void APIENTRY glColor4x(GLfixed red, GLfixed green, GLfixed blue, GLfixed alpha);
GLAPI void APIENTRY glGetFixedv(GLenum pname, GLfixed* params);
GLAPI void APIENTRY glLoadMatrixx(const GLfixed* m);
}
