// Entry points that only the stencil faults wrap or call (same form as entry_points.inc). An entry
// point is listed once across entry_points*.inc: check the others first.
GLASSAY_ENTRY_POINT(glStencilOp, void, (GLenum fail, GLenum zfail, GLenum zpass),
                    (fail, zfail, zpass))
GLASSAY_ENTRY_POINT(glStencilOpSeparate, void,
                    (GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass),
                    (face, sfail, dpfail, dppass))
GLASSAY_ENTRY_POINT(glStencilOpSeparateATI, void,
                    (GLenum face, GLenum sfail, GLenum dpfail, GLenum dppass),
                    (face, sfail, dpfail, dppass))
GLASSAY_ENTRY_POINT(glActiveStencilFaceEXT, void, (GLenum face), (face))
GLASSAY_ENTRY_POINT(glFrontFace, void, (GLenum mode), (mode))
GLASSAY_ENTRY_POINT(glStencilMask, void, (GLuint mask), (mask))
