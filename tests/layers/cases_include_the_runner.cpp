// Must not compile: cases/ see the case API of harness/, never its runner or backends.
#include "harness/runner/runner.hpp"
