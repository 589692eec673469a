// fbk_image_vector.h: one camera frame as the ERS-210's FbkImageSensor
// delivers it, an OFbkImageVectorData.
//
// The vector is the 192-byte header, four OFbkImageInfo records (layers H,
// M, L, C, indexed by ofbkimageLAYER_*), then the layers' data in that
// order. H, M and L are odataFBK_YCrCb_HPF (six bands per row, see
// camera/multires.h), C is odataFBK_CDT (one byte per pixel, camera/cdt.h).
// Each layer's last row starts with the frame's tag: the field counter and
// the colour frequencies of layer C (OFbkImage::FieldCounter,
// ColorFrequency). Read it back through OFbkImage as Sony's samples do.
#pragma once

#include <OPENR/ODataFormats.h>
#include <camera/cdt.h>
#include <camera/image.h>

#include <cstddef>

namespace openr {
namespace image {

// What the image sensor knows of a frame besides its pixels.
struct FbkFrame {
    OPrimitiveID primitive_id = oprimitiveID_UNDEF;  // the FbkImageSensor's ID
    longword frame_number = 0;                       // on the 8 ms counter the sensor frames share
    word field_counter = 0;                          // one more every image (tag bytes 0..1)
};

// The bytes of the OFbkImageVectorData of one ERS-210 frame (352 x 288
// sensor): what the shared region for a frame must hold.
size_t FbkImageVectorBytes();

// Runs the multiresolution filter on sensor (352 x 288) and the colour
// detection engine on its layer M, and writes the whole vector into vec,
// which must be FbkImageVectorBytes() long: header (memRegionID mem_id,
// type odataFBKIMAGE_VECTOR, numData 4), the four layer records and the
// data with their tags. Throws std::invalid_argument if sensor is not
// 352 x 288 or vec is null.
void WriteFbkImageVector(const ::camera::YCrCbImage& sensor, const ::camera::CdtEngine& cdt,
                         const FbkFrame& frame, MemoryRegionID mem_id, OFbkImageVectorData* vec);

// For an image brought in from elsewhere (aibo-import-images): runs the colour
// detection engine again on layer M of a vector WriteFbkImageVector wrote, with
// the tables set now, and renumbers it: frame number and primitive ID in the
// four records, field counter and colour frequencies in the tags. Layer M's
// last row starts with its tag, so layer C's last row is not the camera's (it
// is not meant to be read: Sony's samples stop at height - 1). Throws
// std::invalid_argument if vec is null.
void RedetectFbkImageVector(const ::camera::CdtEngine& cdt, const FbkFrame& frame,
                            OFbkImageVectorData* vec);

}  // namespace image
}  // namespace openr
