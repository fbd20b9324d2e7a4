// Entry points that only cubemap cases use. An entry point is listed once in all of
// functions*.inc: check functions.inc and the other features' files first.
// OES_texture_cube_map 3.8.2: CopyTexImage2D onto a face must be square (ES 1.1 and desktop).
GLASSAY_GL_FUNCTION(CopyTexImage2D)
