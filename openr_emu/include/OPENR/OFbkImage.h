// OFbkImage.h: a view of one band of one camera layer (OFbkImageVectorData).
//
// A layer stores its bands row by row: each row of a YCrCb layer holds the
// bands back to back, width bytes each, [Y][Cr][Cb] (odataFBK_YCrCb) or
// [Y][Cr][Cb][Y_LH][Y_HL][Y_HH] (odataFBK_YCrCb_HPF, what the ERS-210 camera
// delivers on layers H, M and L). Layer C (odataFBK_CDT) has one byte per
// pixel, bit k set when the pixel matches color channel k. The view points at
// the band's first pixel; Skip() is the number of bytes of the other bands
// between the end of one row of the band and the start of the next.
//
// The first 16 bytes of the last row of the Y and CDT bands are a tag, not
// pixels: bytes 0..1 the field counter (little-endian), bytes 8..11 the color
// frequencies of channels 0..3 and bytes 4..7 those of channels 4..7.
#ifndef _OFbkImage_h_DEFINED
#define _OFbkImage_h_DEFINED

#include <Types.h>
#include <OPENR/ODataFormats.h>

typedef longword OFbkImageBand;
const OFbkImageBand ofbkimageBAND_Y = 0; // Y_LL: the low-pass luminance
const OFbkImageBand ofbkimageBAND_Cr = 1;
const OFbkImageBand ofbkimageBAND_Cb = 2;
const OFbkImageBand ofbkimageBAND_CDT = 3; // layer C only
const OFbkImageBand ofbkimageBAND_Y_LH = 4; // high-pass bands, offset binary (-128)
const OFbkImageBand ofbkimageBAND_Y_HL = 5;
const OFbkImageBand ofbkimageBAND_Y_HH = 6;

class OFbkImage {
public:
    // A view of band of the layer described by info, whose data starts at
    // data. It is invalid (IsValid() false) if info or data is null or the
    // layer has no such band.
    OFbkImage(OFbkImageInfo* info, byte* data, OFbkImageBand band);
    ~OFbkImage();

    OFbkImage& operator=(const OFbkImage& fbk_image);

    bool IsValid() const { return image_ != 0; }
    byte* Pointer() const { return image_; }
    int Width() const { return width_; }
    int Height() const { return height_; }
    int Skip() const { return skip_; }

    inline byte Pixel(int x, int y) const;

    inline word FieldCounter() const;
    inline byte ColorFrequency(OCdtChannel chan) const;

    // Obsolete: the first four bytes of the tag, little-endian.
    longword GetTagInfo();

private:
    byte* image_;
    int width_;
    int height_;
    int skip_;
};

inline byte OFbkImage::Pixel(int x, int y) const {
    return image_[(width_ + skip_) * y + x];
}

inline word OFbkImage::FieldCounter() const {
    const byte* tag = image_ + (width_ + skip_) * (height_ - 1);
    return (word)(((word)tag[1] << 8) | (word)tag[0]);
}

inline byte OFbkImage::ColorFrequency(OCdtChannel chan) const {
    const byte* tag = image_ + (width_ + skip_) * (height_ - 1);
    switch (chan) {
    case ocdtCHANNEL0: return tag[8];
    case ocdtCHANNEL1: return tag[9];
    case ocdtCHANNEL2: return tag[10];
    case ocdtCHANNEL3: return tag[11];
    case ocdtCHANNEL4: return tag[4];
    case ocdtCHANNEL5: return tag[5];
    case ocdtCHANNEL6: return tag[6];
    case ocdtCHANNEL7: return tag[7];
    default: return 0;
    }
}

#endif /* _OFbkImage_h_DEFINED */
