#pragma once
// An axis-aligned rectangle of whole pixels, as glScissor and glViewport take it.

namespace glassay::core {

struct Rect {
    int x, y, width, height;
    bool contains(int px, int py) const {
        return px >= x && py >= y && px < x + width && py < y + height;
    }
};

}  // namespace glassay::core
