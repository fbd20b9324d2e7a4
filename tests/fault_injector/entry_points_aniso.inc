// Entry points that only the aniso faults wrap or call (same form as entry_points.inc). An entry
// point is listed once across entry_points*.inc: check the others first.
GLASSAY_ENTRY_POINT(glGetFloatv, void, (GLenum pname, GLfloat* data), (pname, data))
GLASSAY_ENTRY_POINT(glGetTexParameterfv, void, (GLenum target, GLenum pname, GLfloat* params),
                    (target, pname, params))
