// Entry points that only stencil cases use. An entry point is listed once in all of
// functions*.inc: check functions.inc and the other features' files first.
GLASSAY_GL_FUNCTION(DrawPixels)
GLASSAY_GL_FUNCTION(RasterPos2f)
