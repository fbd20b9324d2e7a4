// Entry points that only the aniso faults wrap or call (same form as entry_points.inc). An entry
// point is listed once across entry_points*.inc: check the others first.
GLASSAY_ENTRY_POINT(glGetFloatv, void, (GLenum pname, GLfloat* data), (pname, data))
GLASSAY_ENTRY_POINT(glGetTexParameterfv, void, (GLenum target, GLenum pname, GLfloat* params),
                    (target, pname, params))
// OpenGL ES 1.1's fixed-point forms (es_full_spec_1.1 table C.1)
GLASSAY_ENTRY_POINT(glTexParameterx, void, (GLenum target, GLenum pname, GLfixed param),
                    (target, pname, param))
GLASSAY_ENTRY_POINT(glTexParameterxv, void, (GLenum target, GLenum pname, const GLfixed* params),
                    (target, pname, params))
GLASSAY_ENTRY_POINT(glGetFixedv, void, (GLenum pname, GLfixed* params), (pname, params))
// Sampler objects (GL 3.3, OpenGL ES 3.0): their creation and queries
GLASSAY_ENTRY_POINT(glGenSamplers, void, (GLsizei count, GLuint* samplers), (count, samplers))
GLASSAY_ENTRY_POINT(glGetSamplerParameterfv, void,
                    (GLuint sampler, GLenum pname, GLfloat* params), (sampler, pname, params))
GLASSAY_ENTRY_POINT(glGetSamplerParameteriv, void, (GLuint sampler, GLenum pname, GLint* params),
                    (sampler, pname, params))
