// layout_test.cpp: pins the data layouts, constants and value classes of the
// OPEN-R SDK headers (ODataFormats.h, OFbkImage.h, OPrimitiveControl.h,
// OPower.h, OTime.h, OCalendarTime.h, OList.h) and what the OPENR:: calls that
// are not emulated yet return.
#include <OPENR/OCalendarTime.h>
#include <OPENR/ODataArchive.h>
#include <OPENR/ODataFormats.h>
#include <OPENR/OFbkImage.h>
#include <OPENR/OList.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OPower.h>
#include <OPENR/OPrimitiveControl.h>
#include <OPENR/OTime.h>

#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

namespace {

// ---------------------------------------------------------------------------
// Sizes and offsets
// ---------------------------------------------------------------------------

TEST(LayoutTest, ScalarTypesKeepTheirRobotSizes) {
    EXPECT_EQ(sizeof(byte), 1u);
    EXPECT_EQ(sizeof(word), 2u);
    EXPECT_EQ(sizeof(longword), 4u);
    EXPECT_EQ(sizeof(slongword), 4u);
    EXPECT_EQ(sizeof(ODataType), 4u);
    EXPECT_EQ(sizeof(OPrimitiveID), 4u);
    EXPECT_EQ(sizeof(MemoryRegionID), 4u);
}

TEST(LayoutTest, DataVectorInfoIs192Bytes) {
    EXPECT_EQ(sizeof(ODataVectorInfo), 192u);
    EXPECT_EQ(offsetof(ODataVectorInfo, memRegionID), 0u);
    EXPECT_EQ(offsetof(ODataVectorInfo, physAddr), 4u);
    EXPECT_EQ(offsetof(ODataVectorInfo, offset), 8u);
    EXPECT_EQ(offsetof(ODataVectorInfo, totalSize), 12u);
    EXPECT_EQ(offsetof(ODataVectorInfo, type), 16u);
    EXPECT_EQ(offsetof(ODataVectorInfo, infoOffset), 20u);
    EXPECT_EQ(offsetof(ODataVectorInfo, infoSize), 24u);
    EXPECT_EQ(offsetof(ODataVectorInfo, maxNumData), 28u);
    EXPECT_EQ(offsetof(ODataVectorInfo, numData), 32u);
    EXPECT_EQ(offsetof(ODataVectorInfo, syncKey), 36u);
    EXPECT_EQ(offsetof(ODataVectorInfo, wait), 40u);
    EXPECT_EQ(offsetof(ODataVectorInfo, optOffset), 44u);
    EXPECT_EQ(offsetof(ODataVectorInfo, optSize), 48u);
    EXPECT_EQ(offsetof(ODataVectorInfo, padding), 52u);
    EXPECT_EQ(offsetof(ODataVectorInfo, optional), 64u);
    EXPECT_EQ(odataOPTIONAL_MAX, 128u);
}

TEST(LayoutTest, CommandRecords) {
    EXPECT_EQ(sizeof(OCommandInfo), 32u);
    EXPECT_EQ(offsetof(OCommandInfo, type), 0u);
    EXPECT_EQ(offsetof(OCommandInfo, primitiveID), 4u);
    EXPECT_EQ(offsetof(OCommandInfo, frameNumber), 8u);
    EXPECT_EQ(offsetof(OCommandInfo, numFrames), 12u);
    EXPECT_EQ(offsetof(OCommandInfo, frameSize), 16u);
    EXPECT_EQ(offsetof(OCommandInfo, dataOffset), 20u);
    EXPECT_EQ(offsetof(OCommandInfo, dataSize), 24u);
    EXPECT_EQ(offsetof(OCommandInfo, padding), 28u);

    EXPECT_EQ(sizeof(OCommandValue), 8u);
    EXPECT_EQ(sizeof(OCommandData), 128u);
    EXPECT_EQ(offsetof(OCommandVectorData, vectorInfo), 0u);
    EXPECT_EQ(offsetof(OCommandVectorData, info), 192u);

    // Every per-frame value is one 8-byte frame.
    EXPECT_EQ(sizeof(OJointCommandValue), 8u);
    EXPECT_EQ(sizeof(OJointCommandValue2), 8u);
    EXPECT_EQ(sizeof(OJointCommandValue3), 8u);
    EXPECT_EQ(sizeof(OJointCommandValue4), 8u);
    EXPECT_EQ(sizeof(OCameraCommandValue), 8u);
    EXPECT_EQ(sizeof(OLEDCommandValue), 8u);
    EXPECT_EQ(sizeof(OLEDCommandValue2), 8u);
    EXPECT_EQ(sizeof(OLEDCommandValue3), 8u);
    EXPECT_EQ(sizeof(ORawJointCommandValue), 8u);
    EXPECT_EQ(sizeof(ORawJointCommandValue2), 8u);
    EXPECT_EQ(sizeof(ORawCameraCommandValue), 8u);
    EXPECT_EQ(sizeof(ORawLEDCommandValue), 8u);

    EXPECT_EQ(offsetof(OJointCommandValue, p), 4u);
    EXPECT_EQ(offsetof(OJointCommandValue2, value), 0u);
    EXPECT_EQ(offsetof(OJointCommandValue3, value), 0u);
    EXPECT_EQ(offsetof(OJointCommandValue3, reserved), 4u);
    EXPECT_EQ(offsetof(OJointCommandValue4, period), 4u);
    EXPECT_EQ(offsetof(OLEDCommandValue2, led), 0u);
    EXPECT_EQ(offsetof(OLEDCommandValue2, period), 4u);
    EXPECT_EQ(offsetof(OLEDCommandValue2, reserved), 6u);
    EXPECT_EQ(offsetof(OLEDCommandValue3, mode), 2u);
    EXPECT_EQ(offsetof(OLEDCommandValue3, period), 4u);
}

TEST(LayoutTest, SensorRecords) {
    EXPECT_EQ(sizeof(OSensorValue), 16u);
    EXPECT_EQ(offsetof(OSensorValue, value), 0u);
    EXPECT_EQ(offsetof(OSensorValue, signal), 4u);
    EXPECT_EQ(sizeof(OAcceleration), 16u);
    EXPECT_EQ(sizeof(OAngularVelocity), 16u);
    EXPECT_EQ(sizeof(OTemperature), 16u);
    EXPECT_EQ(sizeof(OForce), 16u);
    EXPECT_EQ(sizeof(OPressure), 16u);
    EXPECT_EQ(sizeof(OLength), 16u);
    EXPECT_EQ(sizeof(OSwitchStatus), 16u);

    EXPECT_EQ(sizeof(OJointValue), 16u);
    EXPECT_EQ(offsetof(OJointValue, value), 0u);
    EXPECT_EQ(offsetof(OJointValue, signal), 4u);
    EXPECT_EQ(offsetof(OJointValue, pwmDuty), 6u);
    EXPECT_EQ(offsetof(OJointValue, refValue), 8u);
    EXPECT_EQ(offsetof(OJointValue, refSignal), 12u);

    EXPECT_EQ(sizeof(OSensorFrameInfo), 32u);
    EXPECT_EQ(offsetof(OSensorFrameInfo, frameNumber), 8u);
    EXPECT_EQ(offsetof(OSensorFrameInfo, numFrames), 12u);
    EXPECT_EQ(offsetof(OSensorFrameInfo, frameSize), 16u);
    EXPECT_EQ(offsetof(OSensorFrameInfo, dataOffset), 20u);
    EXPECT_EQ(offsetof(OSensorFrameInfo, dataSize), 24u);
    EXPECT_EQ(sizeof(OSensorFrameData), 256u);
    EXPECT_EQ(offsetof(OSensorFrameVectorData, info), 192u);
}

TEST(LayoutTest, SoundRecords) {
    EXPECT_EQ(sizeof(OSoundInfo), 64u);
    EXPECT_EQ(offsetof(OSoundInfo, type), 0u);
    EXPECT_EQ(offsetof(OSoundInfo, primitiveID), 4u);
    EXPECT_EQ(offsetof(OSoundInfo, frameNumber), 8u);
    EXPECT_EQ(offsetof(OSoundInfo, frameSize), 12u);
    EXPECT_EQ(offsetof(OSoundInfo, dataOffset), 16u);
    EXPECT_EQ(offsetof(OSoundInfo, maxDataSize), 20u);
    EXPECT_EQ(offsetof(OSoundInfo, dataSize), 24u);
    EXPECT_EQ(offsetof(OSoundInfo, format), 28u);
    EXPECT_EQ(offsetof(OSoundInfo, channel), 30u);
    EXPECT_EQ(offsetof(OSoundInfo, samplingRate), 32u);
    EXPECT_EQ(offsetof(OSoundInfo, bitsPerSample), 34u);
    EXPECT_EQ(offsetof(OSoundInfo, actualDataSize), 36u);
    EXPECT_EQ(offsetof(OSoundInfo, padding), 40u);
    EXPECT_EQ(offsetof(OSoundVectorData, info), 192u);
    EXPECT_EQ(sizeof(OSoundSampleStereo16), 4u);
}

TEST(LayoutTest, ImageAndCdtRecords) {
    EXPECT_EQ(sizeof(OFbkImageInfo), 32u);
    EXPECT_EQ(offsetof(OFbkImageInfo, type), 0u);
    EXPECT_EQ(offsetof(OFbkImageInfo, primitiveID), 4u);
    EXPECT_EQ(offsetof(OFbkImageInfo, frameNumber), 8u);
    EXPECT_EQ(offsetof(OFbkImageInfo, dataOffset), 12u);
    EXPECT_EQ(offsetof(OFbkImageInfo, dataSize), 16u);
    EXPECT_EQ(offsetof(OFbkImageInfo, width), 20u);
    EXPECT_EQ(offsetof(OFbkImageInfo, height), 24u);
    EXPECT_EQ(offsetof(OFbkImageVectorData, info), 192u);

    EXPECT_EQ(sizeof(OCdtInfo), 144u);
    EXPECT_EQ(offsetof(OCdtInfo, type), 0u);
    EXPECT_EQ(offsetof(OCdtInfo, primitiveID), 4u);
    EXPECT_EQ(offsetof(OCdtInfo, channel), 8u);
    EXPECT_EQ(offsetof(OCdtInfo, table), 12u);
    EXPECT_EQ(offsetof(OCdtInfo, padding), 140u);
    EXPECT_EQ(offsetof(OCdtVectorData, info), 192u);
    EXPECT_EQ(sizeof(OCdtVectorData), 192u + 8u * 144u);
}

TEST(LayoutTest, SystemRecords) {
    EXPECT_EQ(sizeof(OPrimitiveInfo), 160u);
    EXPECT_EQ(offsetof(OPrimitiveInfo, locator), 32u);
    EXPECT_EQ(sizeof(OCPCInfo), 12u);
    EXPECT_EQ(sizeof(OPrimitiveControl_CameraParam), 4u);
    EXPECT_EQ(sizeof(OPrimitiveControl_SpeakerVolume), 4u);
    EXPECT_EQ(sizeof(OPrimitiveControl_SpeakerSoundType), 4u);
    EXPECT_EQ(sizeof(OPrimitiveControl_Cdt), 104u);
    EXPECT_EQ(sizeof(OPrimitiveControl_JointCommandValue2), 8u);
    EXPECT_EQ(sizeof(OPrimitiveControl_LEDCommandValue2), 8u);
    // Not documented, but the robot's layout: all members are at most 4 bytes.
    EXPECT_EQ(sizeof(OPowerStatus), 20u);
    EXPECT_EQ(offsetof(OPowerStatus, batteryStatus), 4u);
    EXPECT_EQ(offsetof(OPowerStatus, current), 14u);
    EXPECT_EQ(offsetof(OPowerStatus, timeDif), 16u);
    EXPECT_EQ(offsetof(OPowerStatus, volume), 17u);
}

// ---------------------------------------------------------------------------
// Constants
// ---------------------------------------------------------------------------

TEST(ConstantsTest, DataTypes) {
    EXPECT_EQ(odataFBK_YCrCb, 19u);
    EXPECT_EQ(odataFBK_CDT, 20u);
    EXPECT_EQ(odataCDT, 21u);
    EXPECT_EQ(odataFBK_YCrCb_HPF, 24u);
    EXPECT_EQ(odataJOINT_COMMAND2, 259u);
    EXPECT_EQ(odataLED_COMMAND2, 260u);
    EXPECT_EQ(odataJOINT_COMMAND3, 261u);
    EXPECT_EQ(odataJOINT_COMMAND4, 262u);
    EXPECT_EQ(odataLED_COMMAND3, 263u);
    EXPECT_EQ(odataCOMMAND_VECTOR, 1024u);
    EXPECT_EQ(odataSENSOR_FRAME_VECTOR, 1025u);
    EXPECT_EQ(odataSOUND_VECTOR, 1026u);
    EXPECT_EQ(odataFBKIMAGE_VECTOR, 1027u);
    EXPECT_EQ(odataCDT_VECTOR, 1028u);
    EXPECT_EQ(odataDONT_CARE, 0xffffffffu);
}

TEST(ConstantsTest, CommandsSensorsLedsJoints) {
    EXPECT_EQ(ocommandMAX_FRAMES, 16u);
    EXPECT_EQ(osensorframeMAX_FRAMES, 16u);
    EXPECT_EQ(osensorframeINVALID_SIGNAL, 0xffff);
    EXPECT_EQ(oledOFF, 0u);
    EXPECT_EQ(oledON, 1u);
    EXPECT_EQ(oswitchON, 1u);
    EXPECT_EQ(ojoint3_STATE0, 0u);
    EXPECT_EQ(ojoint3_STATE1, 1u);
    EXPECT_EQ(ojoint3_STATE_UNDEF, 0xffffffffu);
    EXPECT_EQ(oframeMAX_NUMBER, 0x0ffffff0u);
}

TEST(ConstantsTest, ImageAndCdt) {
    EXPECT_EQ(ofbkimageLAYER_H, 0);
    EXPECT_EQ(ofbkimageLAYER_M, 1);
    EXPECT_EQ(ofbkimageLAYER_L, 2);
    EXPECT_EQ(ofbkimageLAYER_C, 3);
    EXPECT_EQ(ofbkimageBAND_Y, 0u);
    EXPECT_EQ(ofbkimageBAND_Cr, 1u);
    EXPECT_EQ(ofbkimageBAND_Cb, 2u);
    EXPECT_EQ(ofbkimageBAND_CDT, 3u);
    EXPECT_EQ(ofbkimageBAND_Y_LH, 4u);
    EXPECT_EQ(ofbkimageBAND_Y_HL, 5u);
    EXPECT_EQ(ofbkimageBAND_Y_HH, 6u);
    EXPECT_EQ(ocdtNUM_CHANNELS, 8);
    EXPECT_EQ(ocdtMAX_Y_SEGMENT, 32);
    EXPECT_EQ(ocdtINIT, 0x80808080u);
    const OCdtChannel channels[8] = {ocdtCHANNEL0, ocdtCHANNEL1, ocdtCHANNEL2, ocdtCHANNEL3,
                                     ocdtCHANNEL4, ocdtCHANNEL5, ocdtCHANNEL6, ocdtCHANNEL7};
    for (int k = 0; k < 8; ++k) EXPECT_EQ(channels[k], 1u << k);
    EXPECT_EQ(ocdtCHANNEL_UNDEF, 0u);
}

TEST(ConstantsTest, PrimitiveRequestsAndParams) {
    EXPECT_EQ(oprmreqSPEAKER_MUTE_ON, 128u);
    EXPECT_EQ(oprmreqSPEAKER_MUTE_OFF, 129u);
    EXPECT_EQ(oprmreqSPEAKER_SET_VOLUME, 130u);
    EXPECT_EQ(oprmreqSPEAKER_SET_SOUND_TYPE, 131u);
    EXPECT_EQ(oprmreqSPEAKER_GET_SOUND_TYPE, 132u);
    EXPECT_EQ(oprmreqMIC_UNI, 256u);
    EXPECT_EQ(oprmreqMIC_OMNI, 257u);
    EXPECT_EQ(oprmreqMIC_ALC_ON, 258u);
    EXPECT_EQ(oprmreqMIC_ALC_OFF, 259u);
    EXPECT_EQ(oprmreqCAM_SET_WHITE_BALANCE, 384u);
    EXPECT_EQ(oprmreqCAM_SET_GAIN, 385u);
    EXPECT_EQ(oprmreqCAM_SET_SHUTTER_SPEED, 386u);
    EXPECT_EQ(oprmreqCAM_GET_CDT_TABLE, 387u);
    EXPECT_EQ(oprmreqCAM_AE_ON, 388u);
    EXPECT_EQ(oprmreqCAM_AE_OFF, 389u);
    EXPECT_EQ(oprmreqCAM_AWB_ON, 390u);
    EXPECT_EQ(oprmreqCAM_AWB_OFF, 391u);
    EXPECT_EQ(oprmreqJOINT2_SET_COMMAND, 640u);
    EXPECT_EQ(oprmreqLED2_SET_COMMAND, 768u);
    EXPECT_EQ(ocamparamWB_INDOOR_MODE, 1u);
    EXPECT_EQ(ocamparamWB_OUTDOOR_MODE, 2u);
    EXPECT_EQ(ocamparamWB_FL_MODE, 3u);
    EXPECT_EQ(ocamparamGAIN_LOW, 1u);
    EXPECT_EQ(ocamparamGAIN_HIGH, 3u);
    EXPECT_EQ(ocamparamSHUTTER_SLOW, 1u);
    EXPECT_EQ(ocamparamSHUTTER_FAST, 3u);
    EXPECT_EQ(ospksndMONO8K8B, 0u);
    EXPECT_EQ(ospksndMONO16K16B, 3u);
    EXPECT_EQ(ospkvol10dB, 0xf600u);
    EXPECT_EQ(ospkvol18dB, 0xee00u);
    EXPECT_EQ(ospkvol25dB, 0xe700u);
    EXPECT_EQ(ospkvolinfdB, 0x8000u);
}

TEST(ConstantsTest, Power) {
    EXPECT_TRUE(opowerON);
    EXPECT_FALSE(opowerOFF);
    EXPECT_EQ(orsbPAUSE, 0x1u);
    EXPECT_EQ(orsbMOTOR_POWER, 0x2u);
    EXPECT_EQ(orsbBATTERY_CAPACITY_LOW, 0x200u);
    EXPECT_EQ(orsbALL, 0x1FFFFFFFu);
    EXPECT_EQ(obcbPAUSE_SW, 0x4);
    EXPECT_EQ(obcbALL, 0x7F);
    EXPECT_EQ(obsbALL, 0xFFFF);
    EXPECT_EQ(opsoREMAINING_CAPACITY_NOT_NOTIFY, 0xFFFE);
    EXPECT_EQ(opsoTEMPERATURE_NOT_NOTIFY, 0xFFFE);
    EXPECT_EQ(opsoTIME_DIF_NOT_NOTIFY, 0x7E);
    EXPECT_EQ(opsoVOLUME_NOT_NOTIFY, 0xFE);
    EXPECT_EQ(obcbttABSOLUTE, 0x80000000u);
}

TEST(ConstantsTest, DataArchiveMagicsSpellTheirNames) {
    EXPECT_EQ(std::memcmp(&odamagicOSND, "OSND", 4), 0);
    EXPECT_EQ(std::memcmp(&odamagicODAR, "ODAR", 4), 0);
    EXPECT_EQ(std::memcmp(&odamagicWAVE, "WAVE", 4), 0);
    EXPECT_EQ(std::memcmp(&odamagicLED, "LED", 4), 0);
}

// ---------------------------------------------------------------------------
// Data vector accessors
// ---------------------------------------------------------------------------

TEST(DataVectorTest, CommandVectorFindsDataThroughOffsets) {
    const size_t n = 3;
    std::vector<longword> storage((192 + n * 32 + n * 128) / 4, 0);
    OCommandVectorData* vec = reinterpret_cast<OCommandVectorData*>(storage.data());
    vec->vectorInfo.maxNumData = n;
    for (size_t i = 0; i < n; ++i) {
        vec->info[i].dataOffset = (longword)(192 + n * 32 + i * 128);
    }
    vec->SetNumData(2);
    EXPECT_EQ(vec->vectorInfo.numData, 2u);
    EXPECT_EQ(static_cast<void*>(vec->GetInfo(1)),
              static_cast<void*>(reinterpret_cast<byte*>(storage.data()) + 192 + 32));
    EXPECT_EQ(static_cast<void*>(vec->GetData(2)),
              static_cast<void*>(reinterpret_cast<byte*>(storage.data()) + 192 + 96 + 256));

    vec->GetInfo(0)->Set(odataJOINT_COMMAND2, 42, ocommandMAX_FRAMES);
    EXPECT_EQ(vec->info[0].type, odataJOINT_COMMAND2);
    EXPECT_EQ(vec->info[0].primitiveID, 42u);
    EXPECT_EQ(vec->info[0].numFrames, 16u);

    OJointCommandValue2* jval = reinterpret_cast<OJointCommandValue2*>(vec->GetData(0)->value);
    jval[15].value = -1234567;
    EXPECT_EQ(vec->GetData(0)->value[15].value[0], -1234567);
}

TEST(DataVectorTest, SensorAndSoundVectorsFindDataThroughOffsets) {
    std::vector<longword> storage((192 + 2 * 32 + 2 * 256) / 4, 0);
    OSensorFrameVectorData* sensors = reinterpret_cast<OSensorFrameVectorData*>(storage.data());
    sensors->info[1].dataOffset = 192 + 64 + 256;
    EXPECT_EQ(static_cast<void*>(sensors->GetData(1)),
              static_cast<void*>(reinterpret_cast<byte*>(storage.data()) + 192 + 64 + 256));

    OSoundVectorData* sound = reinterpret_cast<OSoundVectorData*>(storage.data());
    sound->info[0].dataOffset = 256;
    sound->GetInfo(0)->Set(odataSOUND_VECTOR, 7, 1024);
    EXPECT_EQ(sound->GetData(0), reinterpret_cast<byte*>(storage.data()) + 256);
    EXPECT_EQ(sound->info[0].dataSize, 1024u);
}

TEST(DataVectorTest, FbkImageVectorSetsThePrimitiveOfEveryLayer) {
    std::vector<longword> storage((192 + 4 * 32) / 4, 0);
    OFbkImageVectorData* image = reinterpret_cast<OFbkImageVectorData*>(storage.data());
    image->vectorInfo.numData = 4;
    image->SetPrimitiveID(99);
    for (int layer = ofbkimageLAYER_H; layer <= ofbkimageLAYER_C; ++layer) {
        EXPECT_EQ(image->GetInfo(layer)->primitiveID, 99u);
    }
    image->info[ofbkimageLAYER_C].dataOffset = 320;
    EXPECT_EQ(image->GetData(ofbkimageLAYER_C), reinterpret_cast<byte*>(storage.data()) + 320);
}

TEST(DataVectorTest, CdtInfoInitAndSetPackTheTable) {
    OCdtVectorData cdt;
    std::memset(&cdt, 0, sizeof(cdt));
    cdt.SetNumData(1);
    EXPECT_EQ(cdt.vectorInfo.numData, 1u);
    OCdtInfo* info = cdt.GetInfo(0);
    info->Init(77, ocdtCHANNEL0);
    EXPECT_EQ(info->type, odataCDT);
    EXPECT_EQ(info->primitiveID, 77u);
    EXPECT_EQ(info->channel, ocdtCHANNEL0);
    for (int seg = 0; seg < ocdtMAX_Y_SEGMENT; ++seg) EXPECT_EQ(info->table[seg], ocdtINIT);

    info->Set(5, /*cr_max=*/0xC0, /*cr_min=*/0xA0, /*cb_max=*/0x70, /*cb_min=*/0x40);
    EXPECT_EQ(info->table[5], (0x70u << 24) | (0x40u << 16) | (0xC0u << 8) | 0xA0u);
    EXPECT_EQ(info->table[5], 0x7040C0A0u);
    EXPECT_EQ(info->table[4], ocdtINIT);
    EXPECT_EQ(info->table[5] & ocdtCb_MAX_MASK, 0x70000000u);
    EXPECT_EQ(info->table[5] & ocdtCb_MIN_MASK, 0x00400000u);
    EXPECT_EQ(info->table[5] & ocdtCr_MAX_MASK, 0x0000C000u);
    EXPECT_EQ(info->table[5] & ocdtCr_MIN_MASK, 0x000000A0u);
    EXPECT_EQ(static_cast<void*>(cdt.GetInfo(7)),
              static_cast<void*>(reinterpret_cast<byte*>(&cdt) + 192 + 7 * 144));
}

TEST(DataVectorTest, CommandValueSetters) {
    OJointCommandValue jv;
    jv.Set(-5, 1, 2, 3);
    EXPECT_EQ(jv.value, -5);
    EXPECT_EQ(jv.p, 1);
    EXPECT_EQ(jv.i, 2);
    EXPECT_EQ(jv.d, 3);
    ORawJointCommandValue raw;
    raw.Set(0x1234, 4, 5, 6);
    EXPECT_EQ(raw.signal, 0x1234);
    EXPECT_EQ(raw.d, 6);
    OPrimitiveControl_LEDCommandValue2 led(oledON);
    EXPECT_EQ(led.command.led, oledON);
    EXPECT_EQ(led.command.period, 0);
    OJointValue joint(1, 2, -3, 4, 5);
    EXPECT_EQ(joint.pwmDuty, -3);
    EXPECT_EQ(joint.refSignal, 5);
}

// ---------------------------------------------------------------------------
// OFbkImage
// ---------------------------------------------------------------------------

// A synthetic layer: every byte of band b, row y, column x holds Value(b,x,y).
byte Value(int band, int x, int y) { return (byte)(band * 37 + x * 3 + y * 7); }

std::vector<byte> MakeLayer(int width, int height, int bands) {
    std::vector<byte> data((size_t)width * height * bands);
    for (int y = 0; y < height; ++y) {
        for (int b = 0; b < bands; ++b) {
            for (int x = 0; x < width; ++x) {
                data[(size_t)y * width * bands + (size_t)b * width + x] = Value(b, x, y);
            }
        }
    }
    return data;
}

OFbkImageInfo MakeInfo(ODataType type, int width, int height, int bands) {
    OFbkImageInfo info;
    std::memset(&info, 0, sizeof(info));
    info.type = type;
    info.width = width;
    info.height = height;
    info.dataSize = (longword)(width * height * bands);
    return info;
}

struct LayerSize {
    int layer;
    int width;
    int height;
};
const LayerSize kYCrCbLayers[] = {
    {ofbkimageLAYER_H, 176, 144}, {ofbkimageLAYER_M, 88, 72}, {ofbkimageLAYER_L, 44, 36}};

TEST(FbkImageTest, HpfLayersHaveSixBandsPerRow) {
    const OFbkImageBand bands[6] = {ofbkimageBAND_Y,    ofbkimageBAND_Cr,   ofbkimageBAND_Cb,
                                    ofbkimageBAND_Y_LH, ofbkimageBAND_Y_HL, ofbkimageBAND_Y_HH};
    for (const LayerSize& size : kYCrCbLayers) {
        SCOPED_TRACE(size.layer);
        std::vector<byte> data = MakeLayer(size.width, size.height, 6);
        OFbkImageInfo info = MakeInfo(odataFBK_YCrCb_HPF, size.width, size.height, 6);
        for (int b = 0; b < 6; ++b) {
            SCOPED_TRACE(b);
            OFbkImage image(&info, data.data(), bands[b]);
            ASSERT_TRUE(image.IsValid());
            EXPECT_EQ(image.Width(), size.width);
            EXPECT_EQ(image.Height(), size.height);
            EXPECT_EQ(image.Skip(), 5 * size.width);
            EXPECT_EQ(image.Pointer(), data.data() + b * size.width);
            const int xs[3] = {0, 1, size.width - 1};
            const int ys[3] = {0, 1, size.height - 1};
            for (int x : xs) {
                for (int y : ys) EXPECT_EQ(image.Pixel(x, y), Value(b, x, y)) << x << "," << y;
            }
        }
        OFbkImage cdt(&info, data.data(), ofbkimageBAND_CDT);
        EXPECT_FALSE(cdt.IsValid());
    }
}

TEST(FbkImageTest, PlainYCrCbLayersHaveThreeBandsPerRow) {
    std::vector<byte> data = MakeLayer(88, 72, 3);
    OFbkImageInfo info = MakeInfo(odataFBK_YCrCb, 88, 72, 3);
    const OFbkImageBand bands[3] = {ofbkimageBAND_Y, ofbkimageBAND_Cr, ofbkimageBAND_Cb};
    for (int b = 0; b < 3; ++b) {
        OFbkImage image(&info, data.data(), bands[b]);
        ASSERT_TRUE(image.IsValid());
        EXPECT_EQ(image.Skip(), 2 * 88);
        EXPECT_EQ(image.Pixel(87, 71), Value(b, 87, 71));
        EXPECT_EQ(image.Pixel(3, 10), Value(b, 3, 10));
    }
    EXPECT_FALSE(OFbkImage(&info, data.data(), ofbkimageBAND_Y_LH).IsValid());
    EXPECT_FALSE(OFbkImage(&info, data.data(), ofbkimageBAND_Y_HH).IsValid());
}

TEST(FbkImageTest, LayerCHasOneBytePerPixel) {
    std::vector<byte> data = MakeLayer(88, 72, 1);
    OFbkImageInfo info = MakeInfo(odataFBK_CDT, 88, 72, 1);
    OFbkImage image(&info, data.data(), ofbkimageBAND_CDT);
    ASSERT_TRUE(image.IsValid());
    EXPECT_EQ(image.Width(), 88);
    EXPECT_EQ(image.Height(), 72);
    EXPECT_EQ(image.Skip(), 0);
    EXPECT_EQ(image.Pointer(), data.data());
    EXPECT_EQ(image.Pixel(0, 0), Value(0, 0, 0));
    EXPECT_EQ(image.Pixel(50, 40), Value(0, 50, 40));
    EXPECT_EQ(image.Pixel(87, 71), Value(0, 87, 71));
    EXPECT_FALSE(OFbkImage(&info, data.data(), ofbkimageBAND_Y).IsValid());
}

TEST(FbkImageTest, UnknownTypeIsJudgedBySize) {
    std::vector<byte> data = MakeLayer(44, 36, 6);
    OFbkImageInfo info = MakeInfo(odataUNDEF, 44, 36, 6);
    OFbkImage image(&info, data.data(), ofbkimageBAND_Y_HL);
    ASSERT_TRUE(image.IsValid());
    EXPECT_EQ(image.Skip(), 5 * 44);
    EXPECT_EQ(image.Pixel(10, 20), Value(4, 10, 20));
}

TEST(FbkImageTest, InvalidInputsGiveAnInvalidImage) {
    std::vector<byte> data = MakeLayer(44, 36, 6);
    OFbkImageInfo info = MakeInfo(odataFBK_YCrCb_HPF, 44, 36, 6);
    EXPECT_FALSE(OFbkImage(NULL, data.data(), ofbkimageBAND_Y).IsValid());
    EXPECT_FALSE(OFbkImage(&info, NULL, ofbkimageBAND_Y).IsValid());
    EXPECT_FALSE(OFbkImage(&info, data.data(), 99).IsValid());
    info.dataSize = 44 * 36 * 3;  // too small for six bands
    EXPECT_FALSE(OFbkImage(&info, data.data(), ofbkimageBAND_Y).IsValid());
    OFbkImage invalid(NULL, NULL, ofbkimageBAND_Y);
    EXPECT_EQ(invalid.Pointer(), static_cast<byte*>(NULL));
    EXPECT_EQ(invalid.GetTagInfo(), 0u);
}

TEST(FbkImageTest, AssignmentCopiesTheView) {
    std::vector<byte> data = MakeLayer(44, 36, 6);
    OFbkImageInfo info = MakeInfo(odataFBK_YCrCb_HPF, 44, 36, 6);
    OFbkImage a(&info, data.data(), ofbkimageBAND_Cb);
    OFbkImage b(NULL, NULL, ofbkimageBAND_Y);
    b = a;
    EXPECT_EQ(b.Pointer(), a.Pointer());
    EXPECT_EQ(b.Skip(), a.Skip());
    EXPECT_EQ(b.Pixel(5, 6), Value(2, 5, 6));
}

// Writes a tag into the first 16 bytes of the last row of band 0.
void WriteTag(std::vector<byte>& data, int width, int height, int bands) {
    byte* tag = data.data() + (size_t)(height - 1) * width * bands;
    for (int n = 0; n < 16; ++n) tag[n] = 0;
    tag[0] = 0x34;  // field counter 0x1234, little-endian
    tag[1] = 0x12;
    for (int k = 0; k < 4; ++k) tag[8 + k] = (byte)(10 + k);  // channels 0..3
    for (int k = 0; k < 4; ++k) tag[4 + k] = (byte)(20 + k);  // channels 4..7
    tag[2] = 0x56;
    tag[3] = 0x78;
}

void ExpectTag(const OFbkImage& image) {
    EXPECT_EQ(image.FieldCounter(), 0x1234);
    const OCdtChannel channels[8] = {ocdtCHANNEL0, ocdtCHANNEL1, ocdtCHANNEL2, ocdtCHANNEL3,
                                     ocdtCHANNEL4, ocdtCHANNEL5, ocdtCHANNEL6, ocdtCHANNEL7};
    for (int k = 0; k < 4; ++k) EXPECT_EQ(image.ColorFrequency(channels[k]), 10 + k) << k;
    for (int k = 4; k < 8; ++k) EXPECT_EQ(image.ColorFrequency(channels[k]), 20 + k - 4) << k;
    EXPECT_EQ(image.ColorFrequency(ocdtCHANNEL_UNDEF), 0);
    EXPECT_EQ(image.ColorFrequency(ocdtCHANNEL0 | ocdtCHANNEL1), 0);
}

TEST(FbkImageTest, TagOfTheYBandIsInItsLastRow) {
    std::vector<byte> data = MakeLayer(176, 144, 6);
    WriteTag(data, 176, 144, 6);
    OFbkImageInfo info = MakeInfo(odataFBK_YCrCb_HPF, 176, 144, 6);
    OFbkImage y(&info, data.data(), ofbkimageBAND_Y);
    ExpectTag(y);
    EXPECT_EQ(y.GetTagInfo(), 0x78561234u);
    // The Cr band's last row is not touched by the tag.
    OFbkImage cr(&info, data.data(), ofbkimageBAND_Cr);
    EXPECT_EQ(cr.Pixel(0, 143), Value(1, 0, 143));
}

TEST(FbkImageTest, TagOfLayerCIsInItsLastRow) {
    std::vector<byte> data = MakeLayer(88, 72, 1);
    WriteTag(data, 88, 72, 1);
    OFbkImageInfo info = MakeInfo(odataFBK_CDT, 88, 72, 1);
    OFbkImage cdt(&info, data.data(), ofbkimageBAND_CDT);
    ExpectTag(cdt);
    EXPECT_EQ(cdt.Pixel(16, 71), Value(0, 16, 71));  // the tag is 16 bytes
}

// ---------------------------------------------------------------------------
// Power, boot condition, time
// ---------------------------------------------------------------------------

TEST(PowerTest, StatusAndBootCondition) {
    OPowerStatus zero;
    EXPECT_EQ(zero.robotStatus, 0u);
    EXPECT_EQ(zero.volume, 0);
    OPowerStatus full(orsbPAUSE, obsbINITIALIZED, 80, 3000, 1500, 8000, (word)-200, 9, 2);
    EXPECT_EQ(full.current, -200);
    EXPECT_EQ(full.timeDif, 9);
    OPowerStatus watch(full);
    watch.Set(orsbALL, obsbALL, opsoREMAINING_CAPACITY_NOT_NOTIFY, opsoTEMPERATURE_NOT_NOTIFY,
              opsoTIME_DIF_NOT_NOTIFY, opsoVOLUME_NOT_NOTIFY);
    EXPECT_EQ(watch.robotStatus, orsbALL);
    EXPECT_EQ(watch.remainingCapacity, opsoREMAINING_CAPACITY_NOT_NOTIFY);
    EXPECT_EQ(watch.volume, opsoVOLUME_NOT_NOTIFY);
    EXPECT_EQ(watch.voltage, 8000);  // Set leaves it alone
    zero = watch;
    EXPECT_EQ(zero.batteryStatus, obsbALL);

    OBootCondition pause(obcbPAUSE_SW);
    EXPECT_EQ(pause.bitmap, obcbPAUSE_SW);
    EXPECT_EQ(pause.bootTimeType, obcbttRELATIVE);
    OBootCondition timer(obcbBOOT_TIMER, 60, obcbttABSOLUTE, 3);
    OBootCondition copy(timer);
    EXPECT_EQ(copy.bootTime, 60);
    EXPECT_EQ(copy.bootTimeType, obcbttABSOLUTE);
    EXPECT_EQ(copy.vibrationLevel, 3);
}

TEST(TimeTest, OTimeKeepsClockAndTimeDifference) {
    OTime t;
    EXPECT_EQ(t.GetClock(), 0);
    EXPECT_EQ(t.GetTimeDif(), otimeTIME_DIF_UNDEF);
    EXPECT_EQ(t.GetLocalTime(), 0);
    EXPECT_EQ(t.Set(1000, 9), oSUCCESS);
    EXPECT_EQ(t.GetLocalTime(), 1000 + 9 * 3600);
    EXPECT_EQ(t.Set(5, 13), oINVALID_ARG);
    EXPECT_EQ(t.GetClock(), 1000);
    EXPECT_EQ(t.SetLocalTime(9 * 3600 + 7), oSUCCESS);
    EXPECT_EQ(t.GetClock(), 7);
    EXPECT_TRUE(OTime(1, 0) < OTime(2, 0));
    EXPECT_TRUE(OTime(2, 0) == OTime(2, 5));
    EXPECT_TRUE(OTime(3, 0) >= OTime(2, 0));
}

TEST(TimeTest, CalendarTimeOfTheEpochIsASaturday) {
    OCalendarTime epoch(0, 0);
    EXPECT_EQ(epoch.year_, 0);
    EXPECT_EQ(epoch.month_, 1);
    EXPECT_EQ(epoch.day_, 1);
    EXPECT_EQ(epoch.dow_, ocldtdowSATURDAY);
    char text[32];
    epoch.Sprint(text);
    EXPECT_STREQ(text, "2000/01/01 00:00:00");
    epoch.RFC2822(text);
    EXPECT_STREQ(text, "Sat, 01 Jan 2000 00:00:00 +0000");
}

TEST(TimeTest, CalendarTimeAppliesTheTimeDifference) {
    // 2004-02-29 12:34:56 UTC.
    const time_t leap_day = 131373296;
    OCalendarTime tokyo(OTime(leap_day, 9));
    EXPECT_EQ(tokyo.year_, 4);
    EXPECT_EQ(tokyo.month_, 2);
    EXPECT_EQ(tokyo.day_, 29);
    EXPECT_EQ(tokyo.hour_, 21);
    EXPECT_EQ(tokyo.min_, 34);
    EXPECT_EQ(tokyo.sec_, 56);
    EXPECT_EQ(tokyo.dow_, ocldtdowSUNDAY);
    char text[32];
    tokyo.RFC2822(text);
    EXPECT_STREQ(text, "Sun, 29 Feb 2004 21:34:56 +0900");

    // 2023-12-31 23:30:00 UTC: already 2024 one hour east, still Sunday five west.
    const time_t new_year = 757380600;
    OCalendarTime east(new_year, 1);
    east.RFC2822(text);
    EXPECT_STREQ(text, "Mon, 01 Jan 2024 00:30:00 +0100");
    OCalendarTime west(new_year, -5);
    west.RFC2822(text);
    EXPECT_STREQ(text, "Sun, 31 Dec 2023 18:30:00 -0500");
    EXPECT_TRUE(east == west);

    time_t clock = 0;
    sbyte dif = 0;
    EXPECT_EQ(west.GetTime(&clock, &dif), oSUCCESS);
    EXPECT_EQ(clock, new_year);
    EXPECT_EQ(dif, -5);
    OTime back;
    EXPECT_EQ(tokyo.GetTime(&back), oSUCCESS);
    EXPECT_EQ(back.GetClock(), leap_day);
    EXPECT_EQ(back.GetTimeDif(), 9);
}

TEST(TimeTest, CalendarTimeChecksItsFields) {
    OCalendarTime t;
    EXPECT_TRUE(t.ProperDate());
    t.month_ = 2;
    t.day_ = 29;
    t.year_ = 1;  // 2001
    EXPECT_FALSE(t.ProperDate());
    EXPECT_EQ(t.CorrectDayOfTheWeek(), oFAIL);
    time_t clock = 0;
    sbyte dif = 0;
    EXPECT_EQ(t.GetTime(&clock, &dif), oFAIL);
    t.year_ = 4;  // 2004-02-29 was a Sunday
    EXPECT_TRUE(t.ProperDate());
    EXPECT_EQ(t.CorrectDayOfTheWeek(), oSUCCESS);
    EXPECT_EQ(t.dow_, ocldtdowSUNDAY);
    EXPECT_TRUE(LeapYear(2000));
    EXPECT_FALSE(LeapYear(2100));
    EXPECT_TRUE(LeapYear(4));
}

// ---------------------------------------------------------------------------
// OList
// ---------------------------------------------------------------------------

TEST(OListTest, FixedCapacityDoublyLinkedList) {
    OList<int, 3> list;
    EXPECT_EQ(list.GetSize(), 0);
    EXPECT_EQ(list.GetMaxSize(), 3);
    EXPECT_EQ(list.PopFront(), otlUNDERFLOW);
    EXPECT_EQ(list.PushBack(2), otlSUCCESS);
    EXPECT_EQ(list.PushFront(1), otlSUCCESS);
    EXPECT_EQ(list.PushBack(4), otlSUCCESS);
    EXPECT_EQ(list.PushBack(5), otlOVERFLOW);
    EXPECT_EQ(list.Front(), 1);
    EXPECT_EQ(list.Back(), 4);

    OList<int, 3>::Iterator it = list.Begin();
    ++it;
    ++it;
    EXPECT_EQ(list.Erase(list.Begin()), otlSUCCESS);  // 2 4
    EXPECT_EQ(list.Insert(it, 3), otlSUCCESS);        // 2 3 4
    std::vector<int> seen;
    OList<int, 3>::Iterator last = list.End();
    for (OList<int, 3>::Iterator i = list.Begin(); i != last; ++i) seen.push_back(*i);
    EXPECT_EQ(seen, (std::vector<int>{2, 3, 4}));

    OList<int, 3> copy(list);
    EXPECT_EQ(copy.PopBack(), otlSUCCESS);
    EXPECT_EQ(copy.Back(), 3);
    EXPECT_EQ(list.Back(), 4);
    OList<int, 3>::Iterator back = list.End();
    --back;
    EXPECT_EQ(*back, 4);
    list.Clear();
    EXPECT_EQ(list.GetSize(), 0);
    EXPECT_EQ(list.Front(), 0);  // a default T when empty
    EXPECT_TRUE(list.Begin() == list.End());
}

// ---------------------------------------------------------------------------
// OPENR:: calls
// ---------------------------------------------------------------------------

TEST(OpenrApiTest, RobotDesignIsErs210) {
    char design[orobotdesignNAME_MAX + 1];
    std::memset(design, 'x', sizeof(design));
    EXPECT_EQ(OPENR::GetRobotDesign(design), oSUCCESS);
    EXPECT_STREQ(design, "ERS-210");
    EXPECT_EQ(OPENR::GetRobotDesign(NULL), oINVALID_ARG);
}

TEST(OpenrApiTest, GetTimeIsTheHostClockSince2000) {
    OTime now;
    const time_t before = std::time(NULL);
    ASSERT_EQ(OPENR::GetTime(&now), oSUCCESS);
    const time_t after = std::time(NULL);
    EXPECT_GE(now.GetClock(), before - 946684800);
    EXPECT_LE(now.GetClock(), after - 946684800);
    EXPECT_GE(now.GetTimeDif(), -12);
    EXPECT_LE(now.GetTimeDif(), 12);
    sbyte dif = 100;
    EXPECT_EQ(OPENR::GetTimeDifference(&dif), oSUCCESS);
    EXPECT_EQ(dif, now.GetTimeDif());
}

TEST(OpenrApiTest, CallsOnAnUnopenedPrimitiveAreRefused) {
    // Opening is tested in primitives_test; ID 1 (the first primitive of the
    // table) is never opened here, so every call on it is refused.
    OPrimitiveID id = 5;
    EXPECT_EQ(OPENR::OpenPrimitive("PRM:/r1/c1-Joint2:j9", &id), oNOT_FOUND);
    EXPECT_EQ(id, oprimitiveID_UNDEF);
    id = 5;
    EXPECT_EQ(OPENR::OpenPrimitive(NULL, &id), oINVALID_ARG);
    EXPECT_EQ(id, oprimitiveID_UNDEF);
    EXPECT_EQ(OPENR::OpenPrimitive("PRM:/r1/c1-Joint2:j1", NULL), oINVALID_ARG);
    EXPECT_EQ(OPENR::OpenPrimitive("PRM:/r6/l1-LED2:l1", &id), oSUCCESS);
    EXPECT_NE(id, oprimitiveID_UNDEF);
    EXPECT_EQ(OPENR::ClosePrimitive(id), oSUCCESS);

    EXPECT_EQ(OPENR::ClosePrimitive(id), oINVALID_PRIMITIVE_ID);
    OPrimitiveControl_CameraParam wb(ocamparamWB_OUTDOOR_MODE);
    EXPECT_EQ(OPENR::ControlPrimitive(1, oprmreqCAM_SET_WHITE_BALANCE, &wb, sizeof(wb), 0, 0),
              oINVALID_PRIMITIVE_ID);
    OJointValue jv(1, 1, 1, 1, 1);
    EXPECT_EQ(OPENR::GetJointValue(1, &jv), oINVALID_PRIMITIVE_ID);
    EXPECT_EQ(jv.value, 0);
    OSensorValue sv;
    sv.value = 9;
    EXPECT_EQ(OPENR::GetSensorValue(1, &sv), oINVALID_PRIMITIVE_ID);
    EXPECT_EQ(sv.value, 0);
}

// The gain calls work on opened joints (joints_test); here nothing is open.
TEST(OpenrApiTest, JointGainsNeedAnOpenedJoint) {
    EXPECT_EQ(OPENR::EnableJointGain(1), oINVALID_PRIMITIVE_ID);
    EXPECT_EQ(OPENR::SetJointGain(1, 0x0A, 0x08, 0x0C, 0x0E, 0x02, 0x0F), oINVALID_PRIMITIVE_ID);
    EXPECT_EQ(OPENR::SetDefaultJointGain(2), oINVALID_PRIMITIVE_ID);
    word pg = 1, ig = 1, dg = 1, ps = 1, is = 1, ds = 1;
    EXPECT_EQ(OPENR::GetJointGain(1, &pg, &ig, &dg, &ps, &is, &ds), oINVALID_PRIMITIVE_ID);
    EXPECT_EQ(pg + ig + dg + ps + is + ds, 0);
    // The defaults are known for every joint, opened or not: head tilt's P is 0x0A.
    EXPECT_EQ(OPENR::GetDefaultJointGain(1, &pg, NULL, NULL, NULL, NULL, NULL), oSUCCESS);
    EXPECT_EQ(pg, 0x0A);
    EXPECT_EQ(OPENR::GetDefaultJointGain(9999, &pg, NULL, NULL, NULL, NULL, NULL), oFAIL);
}

TEST(OpenrApiTest, VectorsNeedAnActiveKernel) {
    // Command vectors are emulated (primitives_test); without an active
    // kernel there is no shared memory to put one in.
    MemoryRegionID mem = 7;
    OCommandVectorData* cmd = reinterpret_cast<OCommandVectorData*>(&mem);
    EXPECT_EQ(OPENR::NewCommandVectorData(16, &mem, &cmd), oNO_MEMORY);
    EXPECT_EQ(mem, 0u);
    EXPECT_EQ(cmd, static_cast<OCommandVectorData*>(NULL));
    EXPECT_EQ(OPENR::NewCommandVectorData(16, NULL, &cmd), oINVALID_ARG);
    EXPECT_EQ(OPENR::DeleteCommandVectorData(1), oFAIL);

    OSoundVectorData* sound = NULL;
    EXPECT_EQ(OPENR::NewSoundVectorData(1, 256, &mem, &sound), oNO_MEMORY);
    EXPECT_EQ(mem, 0u);
    EXPECT_EQ(OPENR::DeleteSoundVectorData(1), oINVALID_ARG);

    // CDT vectors likewise (cdt_api_test).
    OCdtVectorData* cdt = reinterpret_cast<OCdtVectorData*>(&mem);
    mem = 7;
    EXPECT_EQ(OPENR::NewCdtVectorData(&mem, &cdt), oNO_MEMORY);
    EXPECT_EQ(mem, 0u);
    EXPECT_EQ(cdt, static_cast<OCdtVectorData*>(NULL));
    EXPECT_EQ(OPENR::NewCdtVectorData(&mem, NULL), oINVALID_ARG);
    EXPECT_EQ(OPENR::SetCdtVectorData(1), oFAIL);
    EXPECT_EQ(OPENR::DeleteCdtVectorData(1), oFAIL);

    OSensorFrameVectorData* sensors = NULL;
    EXPECT_EQ(OPENR::NewSensorFrameVectorData(1, &mem, &sensors), oNOT_SUPPORTED);
    EXPECT_EQ(OPENR::DeleteSensorFrameVectorData(1), oNOT_SUPPORTED);
    OFbkImageVectorData* image = NULL;
    EXPECT_EQ(OPENR::NewFbkImageVectorData(&mem, &image), oNOT_SUPPORTED);
    EXPECT_EQ(OPENR::DeleteFbkImageVectorData(1), oNOT_SUPPORTED);
}

TEST(OpenrApiTest, SyncKeysAreNotEmulatedYet) {
    OVRSyncKey key = 3;
    EXPECT_EQ(OPENR::NewSyncKey(&key), oNOT_SUPPORTED);
    EXPECT_EQ(key, ovrsynckeyUNDEF);
    EXPECT_EQ(OPENR::NewSyncKey(NULL), oINVALID_ARG);
    EXPECT_EQ(OPENR::CancelSyncKey(key), oINVALID_SYNC_KEY);
    OVRSyncKey k1 = 1, k2 = 2;
    EXPECT_EQ(OPENR::DivideSyncKey(key, &k1, &k2), oNOT_SUPPORTED);
    EXPECT_EQ(k1, ovrsynckeyUNDEF);
    EXPECT_EQ(k2, ovrsynckeyUNDEF);
}

// Power is emulated (the PowerWatch integration test presses the pause
// switch); what is left is the boot condition, and argument errors.
TEST(OpenrApiTest, PowerCallsCheckTheirArguments) {
    EXPECT_EQ(OPENR::SetMotorPower(opowerON), oSUCCESS);
    OBootCondition boot(obcbBOOT_TIMER);
    EXPECT_EQ(OPENR::GetBootCondition(&boot), oNOT_SUPPORTED);
    EXPECT_EQ(boot.bitmap, 0);
    EXPECT_EQ(OPENR::GetBootCondition(NULL), oINVALID_ARG);
    OPowerStatus status;
    ASSERT_EQ(OPENR::GetPowerStatus(&status), oSUCCESS);
    EXPECT_TRUE(status.robotStatus & orsbMOTOR_POWER);
    EXPECT_EQ(status.remainingCapacity, 100);
    ASSERT_EQ(OPENR::SetMotorPower(opowerOFF), oSUCCESS);
    ASSERT_EQ(OPENR::GetPowerStatus(&status), oSUCCESS);
    EXPECT_FALSE(status.robotStatus & orsbMOTOR_POWER);
    OPENR::SetMotorPower(opowerON);
    EXPECT_EQ(OPENR::GetPowerStatus(NULL), oINVALID_ARG);
    OServiceEntry entry(OID(reinterpret_cast<void*>(0x80000043)), 5);
    EXPECT_EQ(OPENR::ObservePowerStatus(status, entry), oSUCCESS);
    EXPECT_EQ(OPENR::UnobservePowerStatus(entry), oSUCCESS);
    EXPECT_EQ(OPENR::UnobservePowerStatus(entry), oINVALID_ARG);  // not observing any more
    EXPECT_EQ(OPENR::UnobservePowerStatus(OServiceEntry()), oINVALID_ARG);
}

TEST(OpenrApiTest, TheVolumeSwitchKeepsItsLevel) {
    OVolumeSwitch vol = ovolumeSW0;
    EXPECT_EQ(OPENR::GetVolumeSwitch(&vol), oSUCCESS);
    EXPECT_EQ(vol, ovolumeSW2);  // the level at boot
    EXPECT_EQ(OPENR::SetVolumeSwitch(ovolumeSW3), oSUCCESS);
    EXPECT_EQ(OPENR::GetVolumeSwitch(&vol), oSUCCESS);
    EXPECT_EQ(vol, ovolumeSW3);
    EXPECT_EQ(OPENR::SetVolumeSwitch(4), oFAIL);
    EXPECT_EQ(OPENR::GetVolumeSwitch(NULL), oFAIL);
    EXPECT_EQ(OPENR::SetVolumeSwitch(ovolumeSW2), oSUCCESS);
}

TEST(OpenrApiTest, OtherCallsAreNotEmulatedYet) {
    OMemoryStickStatus ms = omemorystickWRITABLE;
    EXPECT_EQ(OPENR::GetMemoryStickStatus(&ms), oNOT_SUPPORTED);
    EXPECT_EQ(ms, omemorystickUNDEF);
    EXPECT_EQ(OPENR::Fatal(ofatalPAUSE_SW), oNOT_SUPPORTED);
    EXPECT_EQ(OPENR::SetTime(OTime(0, 0)), oNOT_SUPPORTED);
    EXPECT_EQ(OPENR::SetTimeDifference(9), oNOT_SUPPORTED);
    EXPECT_EQ(OPENR::RequireMWInfo(1), oNOT_SUPPORTED);
    EXPECT_EQ(OPENR::CancelMWInfo(1), oNOT_SUPPORTED);
    bool required = true;
    EXPECT_EQ(OPENR::IsMWInfoRequired(1, &required), oNOT_SUPPORTED);
    EXPECT_FALSE(required);

    ODataArchiveID oda = 0;
    EXPECT_EQ(ODataArchive::New(1, NULL, &oda), oNOT_SUPPORTED);
    EXPECT_EQ(oda, odaID_UNDEF);
    EXPECT_EQ(ODataArchive::GetNumFiles(oda), -1);
    EXPECT_EQ(ODataArchive::GetData(oda, 0), static_cast<byte*>(NULL));
}

}  // namespace
