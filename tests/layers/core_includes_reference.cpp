// Must not compile: core/ is the base and depends on no other layer.
#include "reference/spec_minimums.hpp"
