// PNG and EXR artifacts: round trips, orientation (Image row 0 is the bottom row, files store the
// top row first) and channel names.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "reports/writers.hpp"
#include "temp_dir.hpp"

namespace glassay::reports {
namespace {

using core::Image8;
using core::ImageF;
using testing::TempDir;

// Every sample differs, so any flip or channel swap shows.
Image8 gradient8(int w, int h, int channels) {
    Image8 img(w, h, channels);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < channels; ++c) img.at(x, y, c) = std::uint8_t(y * 60 + x * 10 + c);
    return img;
}

TEST(Png, RoundTripKeepsPixelsForEveryChannelCount) {
    TempDir dir;
    for (int channels = 1; channels <= 4; ++channels) {
        const Image8 img = gradient8(5, 3, channels);
        const auto path = dir.path() / ("img" + std::to_string(channels) + ".png");
        writePng(path, img);
        const Image8 back = readPng(path);
        EXPECT_TRUE(back.sameShape(img)) << channels;
        EXPECT_EQ(back.data, img.data) << channels;
    }
}

TEST(Png, FileStoresTheTopRowFirst) {
    TempDir dir;
    Image8 img(2, 2, 3, 0);
    img.at(0, 0, 0) = 255;  // bottom-left red
    img.at(1, 1, 2) = 255;  // top-right blue
    const auto path = dir.path() / "orientation.png";
    writePng(path, img);

    // Read with OpenImageIO directly: the first scanline in the file is the top of the picture.
    auto in = OIIO::ImageInput::open(path.string());
    ASSERT_TRUE(in);
    std::vector<std::uint8_t> fileOrder(12);
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, fileOrder.data()));
    const std::vector<std::uint8_t> expected = {0,   0, 0, 0, 0, 255,  // top row: blue on the right
                                                255, 0, 0, 0, 0, 0};  // bottom row: red on the left
    EXPECT_EQ(fileOrder, expected);
    EXPECT_EQ(in->format_name(), std::string("png"));
}

TEST(Png, ErrorsNameThePath) {
    TempDir dir;
    const auto missingDir = dir.path() / "missing" / "a.png";
    try {
        writePng(missingDir, gradient8(2, 2, 3));
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(missingDir.string()), std::string::npos) << e.what();
    }
    EXPECT_THROW(writePng(dir.path() / "five.png", Image8(2, 2, 5)), std::runtime_error);
    EXPECT_THROW(writePng(dir.path() / "empty.png", Image8()), std::runtime_error);
    try {
        readPng(dir.path() / "absent.png");
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("absent.png"), std::string::npos) << e.what();
    }
}

struct ExrContents {
    std::vector<std::string> channels;
    std::vector<float> topFirst;  // interleaved in the order of `channels`
    int width = 0, height = 0;
};

ExrContents readExr(const std::filesystem::path& path) {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    ExrContents out;
    out.width = window.max.x - window.min.x + 1;
    out.height = window.max.y - window.min.y + 1;
    for (auto it = file.header().channels().begin(); it != file.header().channels().end(); ++it)
        out.channels.push_back(it.name());
    const std::size_t n = out.channels.size();
    out.topFirst.resize(std::size_t(out.width) * out.height * n);
    Imf::FrameBuffer frame;
    for (std::size_t c = 0; c < n; ++c)
        frame.insert(out.channels[c],
                     Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(out.topFirst.data() + c),
                                sizeof(float) * n, sizeof(float) * n * out.width));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    return out;
}

ImageF gradientF(int w, int h, int channels) {
    ImageF img(w, h, channels);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < channels; ++c) img.at(x, y, c) = y + x * 0.125f + c * 0.01f - 0.5f;
    return img;
}

TEST(Exr, ChannelNamesFollowTheChannelCount) {
    TempDir dir;
    // OpenEXR lists channels alphabetically.
    const std::vector<std::vector<std::string>> expected = {
        {"Y"}, {"G", "R"}, {"B", "G", "R"}, {"A", "B", "G", "R"}};
    for (int channels = 1; channels <= 4; ++channels) {
        const auto path = dir.path() / ("img" + std::to_string(channels) + ".exr");
        writeExr(path, gradientF(3, 2, channels));
        EXPECT_EQ(readExr(path).channels, expected[channels - 1]);
    }
}

TEST(Exr, FloatValuesSurviveAndTheTopRowComesFirst) {
    TempDir dir;
    const ImageF img = gradientF(4, 3, 4);
    const auto path = dir.path() / "rgba.exr";
    writeExr(path, img);
    const ExrContents exr = readExr(path);
    ASSERT_EQ(exr.width, 4);
    ASSERT_EQ(exr.height, 3);
    // exr.channels is A, B, G, R: map back to the image's R, G, B, A.
    const int fileIndexOf[4] = {3, 2, 1, 0};
    for (int fileRow = 0; fileRow < 3; ++fileRow)
        for (int x = 0; x < 4; ++x)
            for (int c = 0; c < 4; ++c)
                EXPECT_FLOAT_EQ(exr.topFirst[(std::size_t(fileRow) * 4 + x) * 4 + fileIndexOf[c]],
                                img.at(x, 2 - fileRow, c))
                    << x << "," << fileRow << "," << c;
}

TEST(Exr, ErrorsNameThePath) {
    TempDir dir;
    const auto path = dir.path() / "missing" / "a.exr";
    try {
        writeExr(path, gradientF(2, 2, 3));
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    }
    EXPECT_THROW(writeExr(dir.path() / "bad.exr", ImageF(2, 2, 7)), std::runtime_error);
}

}  // namespace
}  // namespace glassay::reports
