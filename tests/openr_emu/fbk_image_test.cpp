// Tests one camera frame as OFbkImageVectorData (src/camera/fbk_image_vector.h)
// read the way Sony's samples read it: the header and the four layer records,
// OFbkImage's Pixel(x, y) per band giving back the camera_model planes of
// layers H, M, L and C, Skip() and dataSize, and FieldCounter and
// ColorFrequency from each layer's tag.
#include <OPENR/ODataFormats.h>
#include <OPENR/OFbkImage.h>

#include <camera/cdt.h>
#include <camera/multires.h>

#include <gtest/gtest.h>

#include <cstddef>
#include <random>
#include <stdexcept>
#include <vector>

#include "camera/fbk_image_vector.h"

namespace {

using openr::image::FbkFrame;
using openr::image::FbkImageVectorBytes;
using openr::image::WriteFbkImageVector;

camera::YCrCbImage RandomImage(unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> level(0, 255);
    camera::YCrCbImage image(camera::SENSOR_WIDTH, camera::SENSOR_HEIGHT);
    for (camera::Plane8* plane : {&image.y, &image.cr, &image.cb}) {
        for (auto& v : plane->data) v = static_cast<std::uint8_t>(level(random));
    }
    return image;
}

class FbkImageTest : public ::testing::Test {
protected:
    void SetUp() override {
        image = RandomImage(11);
        // Channel 0 takes pinkish pixels, channel 5 every pixel, channel 6
        // nothing; the others are empty.
        for (int seg = 0; seg < camera::CDT_Y_SEGMENTS; ++seg) {
            table.entry[0][seg] = camera::CdtEntry(230, 150, 190, 120);
            table.entry[5][seg] = camera::CdtEntry(255, 0, 255, 0);
        }
        bytes.assign(FbkImageVectorBytes() + 16, 0xcd);
        vec = reinterpret_cast<OFbkImageVectorData*>(bytes.data());
        FbkFrame frame;
        frame.primitive_id = 42;
        frame.frame_number = 1234;
        frame.field_counter = 0xbeef;
        WriteFbkImageVector(image, camera::CdtEngine(table), frame, 77, vec);

        // What the vector should hold, from camera_model alone.
        h.resize(camera::MultiresLayerBytes(176, 144));
        m.resize(camera::MultiresLayerBytes(88, 72));
        l.resize(camera::MultiresLayerBytes(44, 36));
        camera::MultiresFilter(image, h.data(), m.data(), l.data());
        c.resize(88 * 72);
        camera::CdtEngine(table).Detect(m.data(), 88, 72, 6, c.data(), counts);
    }

    camera::YCrCbImage image;
    camera::CdtTable table;
    std::vector<std::uint8_t> bytes;
    OFbkImageVectorData* vec = nullptr;
    std::vector<std::uint8_t> h, m, l, c;
    std::uint32_t counts[camera::CDT_CHANNELS];
};

TEST_F(FbkImageTest, HeaderAndLayerRecords) {
    const ODataVectorInfo& header = vec->vectorInfo;
    EXPECT_EQ(header.memRegionID, 77u);
    EXPECT_EQ(header.type, odataFBKIMAGE_VECTOR);
    EXPECT_EQ(header.numData, 4u);
    EXPECT_EQ(header.maxNumData, 4u);
    EXPECT_EQ(header.infoOffset, 192u);
    EXPECT_EQ(header.infoSize, 32u);
    EXPECT_EQ(header.totalSize, FbkImageVectorBytes());
    const size_t sizes[4] = {6u * 176 * 144, 6u * 88 * 72, 6u * 44 * 36, 88u * 72};
    const size_t widths[4] = {176, 88, 44, 88}, heights[4] = {144, 72, 36, 72};
    const ODataType types[4] = {odataFBK_YCrCb_HPF, odataFBK_YCrCb_HPF, odataFBK_YCrCb_HPF,
                                odataFBK_CDT};
    size_t offset = 192 + 4 * 32;
    for (int layer = 0; layer < 4; ++layer) {
        const OFbkImageInfo* info = vec->GetInfo(layer);
        EXPECT_EQ(info->type, types[layer]) << layer;
        EXPECT_EQ(info->primitiveID, 42u);
        EXPECT_EQ(info->frameNumber, 1234u);
        EXPECT_EQ(info->dataOffset, offset) << layer;
        EXPECT_EQ(info->dataSize, sizes[layer]) << layer;
        EXPECT_EQ(info->width, widths[layer]);
        EXPECT_EQ(info->height, heights[layer]);
        offset += sizes[layer];
    }
    EXPECT_EQ(offset, FbkImageVectorBytes());
    EXPECT_EQ(bytes[offset], 0xcd);  // nothing written past the vector
}

// Every band of H, M, L through OFbkImage equals the filter's plane, except
// the tag at the start of the Y band's last row.
TEST_F(FbkImageTest, OFbkImagePixelsAreTheFiltersPlanes) {
    struct Layer {
        OFbkImageLayer index;
        const std::vector<std::uint8_t>* expected;
        int w, h;
    };
    const OFbkImageBand bands[6] = {ofbkimageBAND_Y,    ofbkimageBAND_Cr,   ofbkimageBAND_Cb,
                                    ofbkimageBAND_Y_LH, ofbkimageBAND_Y_HL, ofbkimageBAND_Y_HH};
    for (const Layer& layer :
         {Layer{ofbkimageLAYER_H, &h, 176, 144}, Layer{ofbkimageLAYER_M, &m, 88, 72},
          Layer{ofbkimageLAYER_L, &l, 44, 36}}) {
        for (int band = 0; band < 6; ++band) {
            OFbkImage fbk(vec->GetInfo(layer.index), vec->GetData(layer.index), bands[band]);
            ASSERT_TRUE(fbk.IsValid());
            EXPECT_EQ(fbk.Width(), layer.w);
            EXPECT_EQ(fbk.Height(), layer.h);
            EXPECT_EQ(fbk.Skip(), 5 * layer.w);
            for (int y = 0; y < layer.h; ++y) {
                for (int x = 0; x < layer.w; ++x) {
                    if (band == 0 && y == layer.h - 1 && x < camera::TAG_BYTES) continue;
                    const std::uint8_t want =
                        (*layer.expected)[static_cast<std::size_t>(y) * 6 * layer.w +
                                          band * layer.w + x];
                    ASSERT_EQ(fbk.Pixel(x, y), want)
                        << "layer " << layer.index << " band " << band << " at " << x << "," << y;
                }
            }
        }
    }
    OFbkImage cdt(vec->GetInfo(ofbkimageLAYER_C), vec->GetData(ofbkimageLAYER_C),
                  ofbkimageBAND_CDT);
    ASSERT_TRUE(cdt.IsValid());
    EXPECT_EQ(cdt.Skip(), 0);
    for (int y = 0; y < 71; ++y)  // Sony's samples stop before the tag row
        for (int x = 0; x < 88; ++x)
            ASSERT_EQ(cdt.Pixel(x, y), c[static_cast<std::size_t>(y) * 88 + x]);
    // Layer C has no YCrCb bands, and H no CDT band.
    EXPECT_FALSE(
        OFbkImage(vec->GetInfo(ofbkimageLAYER_C), vec->GetData(ofbkimageLAYER_C), ofbkimageBAND_Y)
            .IsValid());
    EXPECT_FALSE(
        OFbkImage(vec->GetInfo(ofbkimageLAYER_H), vec->GetData(ofbkimageLAYER_H), ofbkimageBAND_CDT)
            .IsValid());
}

TEST_F(FbkImageTest, EveryLayersTagHasFieldCounterAndColorFrequency) {
    const OCdtChannel channels[8] = {ocdtCHANNEL0, ocdtCHANNEL1, ocdtCHANNEL2, ocdtCHANNEL3,
                                     ocdtCHANNEL4, ocdtCHANNEL5, ocdtCHANNEL6, ocdtCHANNEL7};
    ASSERT_GT(counts[0], 16u);  // the random image has pink pixels
    ASSERT_LT(counts[0], 16u * 255);
    for (OFbkImageLayer layer :
         {ofbkimageLAYER_H, ofbkimageLAYER_M, ofbkimageLAYER_L, ofbkimageLAYER_C}) {
        const OFbkImageBand band = layer == ofbkimageLAYER_C ? ofbkimageBAND_CDT : ofbkimageBAND_Y;
        OFbkImage fbk(vec->GetInfo(layer), vec->GetData(layer), band);
        EXPECT_EQ(fbk.FieldCounter(), 0xbeef) << layer;
        EXPECT_EQ(fbk.ColorFrequency(ocdtCHANNEL0), counts[0] / 16) << layer;
        EXPECT_EQ(fbk.ColorFrequency(ocdtCHANNEL5), 255) << layer;  // 6336 pixels, saturated
        for (int k : {1, 2, 3, 4, 6, 7}) EXPECT_EQ(fbk.ColorFrequency(channels[k]), 0) << k;
        EXPECT_EQ(fbk.GetTagInfo(), 0xbeefu);
    }
}

TEST_F(FbkImageTest, RejectsAnotherSensorSize) {
    EXPECT_THROW(
        WriteFbkImageVector(camera::YCrCbImage(176, 144), camera::CdtEngine(), FbkFrame(), 1, vec),
        std::invalid_argument);
    EXPECT_THROW(WriteFbkImageVector(image, camera::CdtEngine(), FbkFrame(), 1, nullptr),
                 std::invalid_argument);
}

}  // namespace
