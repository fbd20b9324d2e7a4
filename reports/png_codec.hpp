#pragma once
// PNG goes through OpenImageIO, which brings about 260 shared libraries: a process that merely
// links it spends about 0.36 s loading and relocating them before main. So the codec is a module
// of its own (glassay-png.so, png_module.cpp), loaded the first time a process writes or reads a
// PNG; `glassay --help`, list, compare, report, merge, a run with --images none and the test
// programs that write no PNG never pay for it. This is the interface between the two.
#include <filesystem>

#include "core/image.hpp"

namespace glassay::reports {

struct PngCodec {
    void (*write)(const std::filesystem::path& path, const core::Image8& img);
    core::Image8 (*read)(const std::filesystem::path& path);
};

inline constexpr const char* kPngCodecSymbol = "glassay_png_codec";

}  // namespace glassay::reports

extern "C" const glassay::reports::PngCodec* glassay_png_codec();
