// Tests the PNG writer: the file has PNG's signature and header, and its
// image data inflates back to the pixels written, row by row; the in-memory
// encoder gives the file's bytes.
#include <gtest/gtest.h>

#include <zlib.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "camera/png.h"

namespace {

std::uint32_t U32(const std::vector<std::uint8_t>& b, std::size_t at) {
    return (std::uint32_t(b[at]) << 24) | (std::uint32_t(b[at + 1]) << 16) |
           (std::uint32_t(b[at + 2]) << 8) | b[at + 3];
}

TEST(Png, WritesTheImageItWasGiven) {
    camera::RgbImage image(3, 2);
    for (std::size_t i = 0; i < image.rgb.size(); ++i)
        image.rgb[i] = static_cast<std::uint8_t>(i * 13);
    const std::string path = std::string(AIBO_BINARY_DIR) + "/png_test.png";
    camera::WritePng(path, image);

    std::ifstream in(path, std::ios::binary);
    const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)),
                                         std::istreambuf_iterator<char>());
    ASSERT_GT(file.size(), 8u + 25u + 12u + 12u);
    const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    EXPECT_TRUE(std::equal(signature, signature + 8, file.begin()));
    EXPECT_EQ(std::string(file.begin() + 12, file.begin() + 16), "IHDR");
    EXPECT_EQ(U32(file, 16), 3u);
    EXPECT_EQ(U32(file, 20), 2u);
    EXPECT_EQ(file[24], 8);  // bits per channel
    EXPECT_EQ(file[25], 2);  // RGB
    // The header chunk's CRC covers its type and data.
    EXPECT_EQ(U32(file, 29), crc32(0L, file.data() + 12, 17));

    const std::size_t idat = 33;
    ASSERT_EQ(std::string(file.begin() + idat + 4, file.begin() + idat + 8), "IDAT");
    const std::uint32_t length = U32(file, idat);
    std::vector<std::uint8_t> raw(2 * (1 + 3 * 3));
    uLongf raw_size = raw.size();
    ASSERT_EQ(uncompress(raw.data(), &raw_size, file.data() + idat + 8, length), Z_OK);
    ASSERT_EQ(raw_size, raw.size());
    for (int y = 0; y < 2; ++y) {
        EXPECT_EQ(raw[y * 10], 0);  // filter: none
        for (int x = 0; x < 9; ++x) EXPECT_EQ(raw[y * 10 + 1 + x], image.Row(y)[x]);
    }
}

TEST(Png, EncodeGivesTheBytesOfTheFile) {
    camera::RgbImage image(4, 3);
    for (std::size_t i = 0; i < image.rgb.size(); ++i)
        image.rgb[i] = static_cast<std::uint8_t>(i * 7 + 1);
    const std::string path = std::string(AIBO_BINARY_DIR) + "/png_encode_test.png";
    camera::WritePng(path, image);
    std::ifstream in(path, std::ios::binary);
    const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string encoded = camera::EncodePng(image);
    EXPECT_EQ(encoded, file);
    ASSERT_GT(encoded.size(), 8u);
    EXPECT_EQ(encoded.substr(1, 3), "PNG");
}

TEST(Png, EmptyImageIsAnError) {
    camera::RgbImage image(0, 0);
    EXPECT_THROW(camera::EncodePng(image), std::runtime_error);
}

TEST(Png, UnwritablePathIsAnError) {
    camera::RgbImage image(1, 1);
    EXPECT_THROW(camera::WritePng("/nonexistent-dir/x.png", image), std::runtime_error);
}

}  // namespace
