// Entry points that only the cubemap faults wrap or call (same form as entry_points.inc). An entry
// point is listed once across entry_points*.inc: check the others first.
GLASSAY_ENTRY_POINT(glTexCoord3f, void, (GLfloat s, GLfloat t, GLfloat r), (s, t, r))
GLASSAY_ENTRY_POINT(glNormal3f, void, (GLfloat nx, GLfloat ny, GLfloat nz), (nx, ny, nz))
GLASSAY_ENTRY_POINT(glBegin, void, (GLenum mode), (mode))
GLASSAY_ENTRY_POINT(glEnd, void, (void), ())
GLASSAY_ENTRY_POINT(glTexGeni, void, (GLenum coord, GLenum pname, GLint param),
                    (coord, pname, param))
GLASSAY_ENTRY_POINT(glTexGenfv, void, (GLenum coord, GLenum pname, const GLfloat* params),
                    (coord, pname, params))
GLASSAY_ENTRY_POINT(glGetTexGeniv, void, (GLenum coord, GLenum pname, GLint* params),
                    (coord, pname, params))
GLASSAY_ENTRY_POINT(glIsEnabled, GLboolean, (GLenum cap), (cap))
GLASSAY_ENTRY_POINT(glMatrixMode, void, (GLenum mode), (mode))
GLASSAY_ENTRY_POINT(glLoadMatrixf, void, (const GLfloat* m), (m))
GLASSAY_ENTRY_POINT(glEnable, void, (GLenum cap), (cap))
GLASSAY_ENTRY_POINT(glVertex3f, void, (GLfloat x, GLfloat y, GLfloat z), (x, y, z))
GLASSAY_ENTRY_POINT(glTexCoord4f, void, (GLfloat s, GLfloat t, GLfloat r, GLfloat q), (s, t, r, q))
GLASSAY_ENTRY_POINT(glGetTexLevelParameteriv, void, (GLenum target, GLint level, GLenum pname, GLint* params), (target, level, pname, params))
// The ES 1.1 path of the cubemap faults: client arrays and OES_texture_cube_map's texgen query.
GLASSAY_ENTRY_POINT(glNormalPointer, void, (GLenum type, GLsizei stride, const void* pointer),
                    (type, stride, pointer))
GLASSAY_ENTRY_POINT(glGetTexGenivOES, void, (GLenum coord, GLenum pname, GLint* params),
                    (coord, pname, params))
