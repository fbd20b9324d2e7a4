// Image artifacts. Image rows run bottom to top (as glReadPixels returns them); PNG and EXR store
// the top row first, so every writer and reader flips.
#include <algorithm>
#include <memory>
#include <stdexcept>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "reports/writers.hpp"

namespace glassay::reports {
namespace {

[[noreturn]] void failImage(std::string_view action, const std::filesystem::path& path,
                            std::string_view why) {
    throw std::runtime_error(fmt::format("cannot {} '{}': {}", action, path.string(), why));
}

template <typename T>
std::vector<T> rowsFlipped(const analysis::Image<T>& img) {
    const std::size_t rowLength = static_cast<std::size_t>(img.width) * img.channels;
    std::vector<T> out(img.data.size());
    for (int y = 0; y < img.height; ++y) {
        const auto source = img.data.begin() + static_cast<std::ptrdiff_t>(y * rowLength);
        std::copy_n(source, rowLength,
                    out.begin() + static_cast<std::ptrdiff_t>((img.height - 1 - y) * rowLength));
    }
    return out;
}

template <typename T>
void checkShape(std::string_view action, const std::filesystem::path& path,
                const analysis::Image<T>& img) {
    if (img.width <= 0 || img.height <= 0)
        failImage(action, path, fmt::format("empty image {}x{}", img.width, img.height));
    if (img.channels < 1 || img.channels > 4)
        failImage(action, path, fmt::format("{} channels (1 to 4 supported)", img.channels));
    if (img.data.size() != img.pixelCount() * img.channels)
        failImage(action, path, "pixel data does not match width, height and channels");
}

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

}  // namespace

void writePng(const std::filesystem::path& path, const analysis::Image8& img) {
    checkShape("write", path, img);
    // By format name, so that the file is a PNG whatever its extension.
    auto out = OIIO::ImageOutput::create("png");
    if (!out) failImage("write", path, OIIO::geterror());
    OIIO::ImageSpec spec(img.width, img.height, img.channels, OIIO::TypeDesc::UINT8);
    // Pixels are stored exactly as read back from GL. Without this OpenImageIO assumes associated
    // alpha and divides colour by alpha on the way to PNG (whose alpha is unassociated).
    spec.attribute("oiio:UnassociatedAlpha", 1);
    // zlib level 1: every case writes its images, passing or not, and at the default level 6
    // compression was most of the time a case spends outside GL (docs/benchmark.md); the files
    // are lossless either way and only somewhat larger.
    spec.attribute("png:compressionLevel", 1);
    // One row filter, "Up" (0x20, PNG_FILTER_UP), instead of libpng's per-row trial of all five:
    // on the suite's images that trial cost more than the compression, and with Up the files
    // are about 5 % larger (docs/benchmark.md).
    spec.attribute("png:filter", 0x20);
    const std::vector<std::uint8_t> topFirst = rowsFlipped(img);
    if (!out->open(path.string(), spec) ||
        !out->write_image(OIIO::TypeDesc::UINT8, topFirst.data()))
        failImage("write", path, out->geterror());
    if (!out->close()) failImage("write", path, out->geterror());
}

analysis::Image8 readPng(const std::filesystem::path& path) {
    // Keep the file's unassociated alpha as is, instead of multiplying colour by alpha.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path.string(), &config);
    if (!in) failImage("read", path, OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.nchannels < 1 || spec.nchannels > 4 || spec.width <= 0 || spec.height <= 0 ||
        spec.depth != 1)
        failImage("read", path,
                  fmt::format("unsupported image {}x{} with {} channels", spec.width, spec.height,
                              spec.nchannels));
    analysis::Image8 topFirst(spec.width, spec.height, spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, topFirst.data.data()))
        failImage("read", path, in->geterror());
    in->close();
    analysis::Image8 img = topFirst;
    img.data = rowsFlipped(topFirst);
    return img;
}

void writeExr(const std::filesystem::path& path, const analysis::ImageF& img) {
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
