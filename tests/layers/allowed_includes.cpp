// Must compile: each layer's own headers and those of the layers before it, so that the probes
// beside this file fail for their include alone.
#include "analysis/compare.hpp"
#include "core/image.hpp"
#include "reference/spec_minimums.hpp"
