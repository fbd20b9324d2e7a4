// The PNG codec, through OpenImageIO, built as the module glassay-png.so: see png_codec.hpp for
// why it is loaded only when a process first needs it.
#include <OpenImageIO/imageio.h>

#include "reports/image_files.hpp"
#include "reports/png_codec.hpp"

namespace glassay::reports {
namespace {

using image_files::checkShape;
using image_files::failImage;
using image_files::rowsFlipped;

void write(const std::filesystem::path& path, const core::Image8& img) {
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

core::Image8 read(const std::filesystem::path& path) {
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
    core::Image8 topFirst(spec.width, spec.height, spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, topFirst.data.data()))
        failImage("read", path, in->geterror());
    in->close();
    core::Image8 img = topFirst;
    img.data = rowsFlipped(topFirst);
    return img;
}

const PngCodec kCodec{write, read};

}  // namespace
}  // namespace glassay::reports

extern "C" const glassay::reports::PngCodec* glassay_png_codec() {
    return &glassay::reports::kCodec;
}
