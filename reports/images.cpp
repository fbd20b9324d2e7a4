// Image artifacts: EXR through OpenEXR here; PNG through the codec module, loaded on first use
// (png_codec.hpp).
#include <dlfcn.h>

#include <algorithm>
#include <mutex>
#include <system_error>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <fmt/format.h>

#include "reports/image_files.hpp"
#include "reports/png_codec.hpp"
#include "reports/writers.hpp"

namespace glassay::reports {
namespace {

using image_files::checkShape;
using image_files::failImage;
using image_files::rowsFlipped;

// OpenEXR's conventional names: luminance for one channel, colour (and alpha) for three or four.
std::vector<const char*> exrChannelNames(int channels) {
    switch (channels) {
        case 1:
            return {"Y"};
        case 2:
            return {"R", "G"};
        case 3:
            return {"R", "G", "B"};
        default:
            return {"R", "G", "B", "A"};
    }
}

// Where the module is: a program of this build tree takes the one the build made; an installed
// glassay the one installed beside it (its libdir, relative to the binary's directory), never
// another build's.
std::filesystem::path pngCodecPath() {
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    const std::filesystem::path built(GLASSAY_PNG_CODEC_BUILT_AT);
    const std::filesystem::path tree = built.parent_path();
    if (ec) return built;
    const auto [end, _] = std::mismatch(tree.begin(), tree.end(), self.begin(), self.end());
    if (end == tree.end()) return built;
    return (self.parent_path() / GLASSAY_PNG_CODEC_FROM_BINDIR).lexically_normal();
}

const PngCodec& loadedPngCodec() {
    static std::once_flag once;
    static const PngCodec* codec = nullptr;
    static std::string error;
    std::call_once(once, [] {
        const std::filesystem::path path = pngCodecPath();
        // Never unloaded: the codec's pointers are used until the process exits.
        void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        const char* why = module ? nullptr : dlerror();
        if (module)
            if (auto entry =
                    reinterpret_cast<const PngCodec* (*)()>(dlsym(module, kPngCodecSymbol)))
                codec = entry();
        if (!codec)
            error =
                why ? fmt::format("cannot load the PNG module: {}", why)
                    : fmt::format("cannot load the PNG module {}: it has no codec", path.string());
    });
    if (!codec) throw std::runtime_error(error);
    return *codec;
}

}  // namespace

void loadPngCodec() {
    loadedPngCodec();
}

void writePng(const std::filesystem::path& path, const core::Image8& img) {
    loadedPngCodec().write(path, img);
}

core::Image8 readPng(const std::filesystem::path& path) {
    return loadedPngCodec().read(path);
}

void writeExr(const std::filesystem::path& path, const core::ImageF& img) {
    checkShape("write", path, img);
    try {
        Imf::Header header(img.width, img.height);
        const std::vector<const char*> names = exrChannelNames(img.channels);
        for (const char* name : names) header.channels().insert(name, Imf::Channel(Imf::FLOAT));

        const std::vector<float> topFirst = rowsFlipped(img);
        const std::size_t pixelStride = sizeof(float) * img.channels;
        const std::size_t rowStride = pixelStride * img.width;
        Imf::FrameBuffer frame;
        for (int c = 0; c < img.channels; ++c) {
            // OpenEXR only reads through the slice; its API takes a non-const pointer.
            char* base = reinterpret_cast<char*>(const_cast<float*>(topFirst.data() + c));
            frame.insert(names[c], Imf::Slice(Imf::FLOAT, base, pixelStride, rowStride));
        }
        Imf::OutputFile file(path.c_str(), header);
        file.setFrameBuffer(frame);
        file.writePixels(img.height);
    } catch (const std::exception& e) {
        failImage("write", path, e.what());
    }
}

}  // namespace glassay::reports
