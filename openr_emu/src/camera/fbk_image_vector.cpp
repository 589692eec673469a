// fbk_image_vector.cpp: laying out one camera frame (fbk_image_vector.h).
#include "fbk_image_vector.h"

#include <camera/multires.h>

#include <cstddef>
#include <cstring>
#include <stdexcept>

namespace openr {
namespace image {
namespace {

const int NUM_LAYERS = 4;

struct LayerShape {
    ODataType type;
    int width;
    int height;
    int bands;
};

const LayerShape LAYERS[NUM_LAYERS] = {
    {odataFBK_YCrCb_HPF, ::camera::LAYER_H_WIDTH, ::camera::LAYER_H_HEIGHT,
     ::camera::MULTIRES_BANDS},
    {odataFBK_YCrCb_HPF, ::camera::LAYER_M_WIDTH, ::camera::LAYER_M_HEIGHT,
     ::camera::MULTIRES_BANDS},
    {odataFBK_YCrCb_HPF, ::camera::LAYER_L_WIDTH, ::camera::LAYER_L_HEIGHT,
     ::camera::MULTIRES_BANDS},
    {odataFBK_CDT, ::camera::LAYER_M_WIDTH, ::camera::LAYER_M_HEIGHT, 1},
};

size_t LayerBytes(const LayerShape& shape) {
    return (size_t)shape.width * shape.height * shape.bands;
}

// Where the data start: after the header and the four records.
size_t DataOffset() {
    return offsetof(OFbkImageVectorData, info) + NUM_LAYERS * sizeof(OFbkImageInfo);
}

// Layer C from layer M, then the tags of all four layers.
void DetectAndTag(const ::camera::CdtEngine& cdt, const FbkFrame& frame, OFbkImageVectorData* vec) {
    byte* layer_h = vec->GetData(ofbkimageLAYER_H);
    byte* layer_m = vec->GetData(ofbkimageLAYER_M);
    byte* layer_l = vec->GetData(ofbkimageLAYER_L);
    byte* layer_c = vec->GetData(ofbkimageLAYER_C);
    // The engine reads layer M before the tags overwrite its last row's
    // first pixels: on the robot it works on the pixel stream, the tag is
    // put in on the way out.
    std::uint32_t counts[::camera::CDT_CHANNELS];
    cdt.Detect(layer_m, ::camera::LAYER_M_WIDTH, ::camera::LAYER_M_HEIGHT, ::camera::MULTIRES_BANDS,
               layer_c, counts);

    ::camera::FrameTag tag;
    tag.field_counter = frame.field_counter;
    for (int channel = 0; channel < ::camera::CDT_CHANNELS; ++channel) {
        tag.color_frequency[channel] = ::camera::ColorFrequencyOf(counts[channel]);
    }
    byte* data[NUM_LAYERS] = {layer_h, layer_m, layer_l, layer_c};
    for (int layer = 0; layer < NUM_LAYERS; ++layer) {
        ::camera::WriteLayerTag(data[layer], LAYERS[layer].width, LAYERS[layer].height,
                                LAYERS[layer].bands, tag);
    }
}

}  // namespace

size_t FbkImageVectorBytes() {
    size_t total = DataOffset();
    for (const LayerShape& shape : LAYERS) total += LayerBytes(shape);
    return total;
}

void WriteFbkImageVector(const ::camera::YCrCbImage& sensor, const ::camera::CdtEngine& cdt,
                         const FbkFrame& frame, MemoryRegionID mem_id, OFbkImageVectorData* vec) {
    if (vec == NULL) throw std::invalid_argument("openr::image::WriteFbkImageVector: null vector");
    if (sensor.Width() != ::camera::SENSOR_WIDTH || sensor.Height() != ::camera::SENSOR_HEIGHT) {
        throw std::invalid_argument(
            "openr::image::WriteFbkImageVector: the sensor image is not 352 x 288");
    }
    const size_t total = FbkImageVectorBytes();
    ODataVectorInfo& header = vec->vectorInfo;
    std::memset(&header, 0, sizeof(header));
    header.memRegionID = mem_id;
    header.physAddr = 0;  // no physical address to speak of on a PC
    header.offset = 0;
    header.totalSize = (longword)total;
    header.type = odataFBKIMAGE_VECTOR;
    header.infoOffset = (longword)offsetof(OFbkImageVectorData, info);
    header.infoSize = (longword)sizeof(OFbkImageInfo);
    header.maxNumData = NUM_LAYERS;
    header.numData = NUM_LAYERS;
    header.syncKey = ovrsynckeyUNDEF;

    size_t offset = DataOffset();
    for (int layer = 0; layer < NUM_LAYERS; ++layer) {
        OFbkImageInfo* info = vec->GetInfo(layer);
        std::memset(info, 0, sizeof(*info));
        info->type = LAYERS[layer].type;
        info->primitiveID = frame.primitive_id;
        info->frameNumber = frame.frame_number;
        info->dataOffset = (longword)offset;
        info->dataSize = (longword)LayerBytes(LAYERS[layer]);
        info->width = (longword)LAYERS[layer].width;
        info->height = (longword)LAYERS[layer].height;
        offset += LayerBytes(LAYERS[layer]);
    }

    ::camera::MultiresFilter(sensor, vec->GetData(ofbkimageLAYER_H), vec->GetData(ofbkimageLAYER_M),
                             vec->GetData(ofbkimageLAYER_L));
    DetectAndTag(cdt, frame, vec);
}

void RedetectFbkImageVector(const ::camera::CdtEngine& cdt, const FbkFrame& frame,
                            OFbkImageVectorData* vec) {
    if (vec == NULL) {
        throw std::invalid_argument("openr::image::RedetectFbkImageVector: null vector");
    }
    for (int layer = 0; layer < NUM_LAYERS; ++layer) {
        OFbkImageInfo* info = vec->GetInfo(layer);
        info->primitiveID = frame.primitive_id;
        info->frameNumber = frame.frame_number;
    }
    DetectAndTag(cdt, frame, vec);
}

}  // namespace image
}  // namespace openr
