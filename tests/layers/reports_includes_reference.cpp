// Must not compile: reports/ depends on core/ alone.
#include "reference/spec_minimums.hpp"
