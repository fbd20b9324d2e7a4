# The base library: images, rectangles, intervals and byte bounds, hashing, the feature list.
# Header-only, and it depends on nothing of glassay's.
add_library(glassay_core INTERFACE)
glassay_layer(TARGET glassay_core SCOPE INTERFACE PATHS core)
