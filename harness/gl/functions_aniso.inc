// Entry points that only aniso cases use. An entry point is listed once in all of
// functions*.inc: check functions.inc and the other features' files first.
// OpenGL ES 1.1: the vector form of TexParameterx (es_full_spec_1.1 3.7.5, table C.1)
GLASSAY_GLES_FUNCTION(TexParameterxv, TexParameterxvOES)
