#include "reference/dot3/precision.hpp"

// roundToBytes and allowedBytes are inline in the header: they run for every channel of every
// stage of every pixel.
