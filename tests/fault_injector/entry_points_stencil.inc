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
GLASSAY_ENTRY_POINT(glStencilFunc, void, (GLenum func, GLint ref, GLuint mask), (func, ref, mask))
GLASSAY_ENTRY_POINT(glStencilFuncSeparate, void, (GLenum face, GLenum func, GLint ref, GLuint mask),
                    (face, func, ref, mask))
GLASSAY_ENTRY_POINT(glStencilFuncSeparateATI, void,
                    (GLenum frontfunc, GLenum backfunc, GLint ref, GLuint mask),
                    (frontfunc, backfunc, ref, mask))
GLASSAY_ENTRY_POINT(glStencilMaskSeparate, void, (GLenum face, GLuint mask), (face, mask))
GLASSAY_ENTRY_POINT(glDisable, void, (GLenum cap), (cap))
GLASSAY_ENTRY_POINT(glUseProgram, void, (GLuint program), (program))
GLASSAY_ENTRY_POINT(glClear, void, (GLbitfield mask), (mask))
GLASSAY_ENTRY_POINT(glClearStencil, void, (GLint s), (s))
