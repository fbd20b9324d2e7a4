// Must not compile: analysis/ comes before cases/ in the layer order.
#include "cases/common/rules.hpp"
