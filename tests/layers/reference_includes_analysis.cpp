// Must not compile: reference/ comes before analysis/ in the layer order.
#include "analysis/compare.hpp"
