#pragma once
// GL prototypes and enums for the injector. GL_GLEXT_PROTOTYPES makes <GL/glext.h> declare the
// extension entry points (glSamplerParameterf...), so every exported wrapper is checked against
// its real prototype. Headers only: the injector links no GL library.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
