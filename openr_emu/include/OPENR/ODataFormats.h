// ODataFormats.h: the shared-memory data vectors that objects exchange with
// OVirtualRobotComm (commands, sensor frames, sound, camera images, color
// detection tables), their element types and the constants that go with them.
//
// Every vector starts with a 192-byte ODataVectorInfo, followed by an array of
// per-element info records and then the element data; GetData(i) finds an
// element through the byte offset info[i].dataOffset from the vector's start.
// The layouts are those of the robot's 32-bit MIPS: where the robot has size_t
// or a pointer inside one of these records, this header has a 32-bit longword,
// so that each record keeps its documented size on a 64-bit host.
#ifndef _ODataFormats_h_DEFINED
#define _ODataFormats_h_DEFINED

#include <Types.h>
#include <OPENR/OPENR.h>
#include <OPENR/OUnits.h>

// ---------------------------------------------------------------------------
// Data types (the "type" field of vectors and of their elements).
// ---------------------------------------------------------------------------
typedef longword ODataType;

const ODataType odataUNDEF = 0;
const ODataType odataNO_DIMENSION = 1;
const ODataType odataLENGTH = 2;           // micrometres
const ODataType odataMASS = 3;             // milligrams
const ODataType odataTIME = 4;             // microseconds
const ODataType odataDATE = 5;             // calendar time, GMT
const ODataType odataANGULAR = 6;          // microradians
const ODataType odataVELOCITY = 7;         // micrometres per second
const ODataType odataFORCE = 8;            // micronewtons
const ODataType odataACCELERATION = 9;     // micrometres per second squared
const ODataType odataANGULAR_VELOCITY = 10; // microradians per second
const ODataType odataTEMPERATURE = 11;     // millionths of a degree Celsius
const ODataType odataPRESSURE = 12;        // micropascals
const ODataType odataPERCENTAGE = 13;      // millionths of a percent
const ODataType odataSWITCH = 14;          // oswitchON / oswitchOFF
const ODataType odataLED = 15;             // oledON / oledOFF
const ODataType odataSOUND = 16;
const ODataType odataIMAGE = 17;
const ODataType odataJOINT_VALUE = 18;     // microradians (or micrometres)
const ODataType odataFBK_YCrCb = 19;       // camera layer, bands Y, Cr, Cb
const ODataType odataFBK_CDT = 20;         // camera layer C (color detection)
const ODataType odataCDT = 21;             // one color detection table
const ODataType odataPRIMITIVE_INFO = 22;
const ODataType odataCPC_INFO = 23;
const ODataType odataFBK_YCrCb_HPF = 24;   // camera layer, Y Cr Cb + Y_LH Y_HL Y_HH

const ODataType odataJOINT_COMMAND = 256;
const ODataType odataCAMERA_COMMAND = 257;
const ODataType odataLED_COMMAND = 258;
const ODataType odataJOINT_COMMAND2 = 259; // OJointCommandValue2 frames
const ODataType odataLED_COMMAND2 = 260;   // OLEDCommandValue2 frames
const ODataType odataJOINT_COMMAND3 = 261; // OJointCommandValue3 frames (ERS-210 ears)
const ODataType odataJOINT_COMMAND4 = 262; // OJointCommandValue4 frames (ERS-7)
const ODataType odataLED_COMMAND3 = 263;   // OLEDCommandValue3 frames (ERS-7)

const ODataType odataRAW_JOINT_COMMAND = 512;
const ODataType odataRAW_CAMERA_COMMAND = 513;
const ODataType odataRAW_LED_COMMAND = 514;
const ODataType odataRAW_JOINT_COMMAND2 = 515;

const ODataType odataCOMMAND_VECTOR = 1024;
const ODataType odataSENSOR_FRAME_VECTOR = 1025;
const ODataType odataSOUND_VECTOR = 1026;
const ODataType odataFBKIMAGE_VECTOR = 1027;
const ODataType odataCDT_VECTOR = 1028;
const ODataType odataPRIMITIVE_MAP = 1029;
const ODataType odataCPC_TREE = 1030;
const ODataType odataDONT_CARE = 0xffffffff;

// ---------------------------------------------------------------------------
// Values of switches, LEDs and two-state joints.
// ---------------------------------------------------------------------------
typedef longword OSwitchValue;
const OSwitchValue oswitchOFF = 0;
const OSwitchValue oswitchON = 1;

typedef longword OLEDValue;
const OLEDValue oledOFF = 0;
const OLEDValue oledON = 1;

typedef word OLED3Mode;
const OLED3Mode oled3_MODE_UNDEF = 0xffff;
const OLED3Mode oled3_MODE_A = 0;
const OLED3Mode oled3_MODE_B = 1;

// A Joint3 primitive (the ERS-210 ears) has two positions.
typedef longword OJointValue3;
const OJointValue3 ojoint3_STATE_UNDEF = 0xffffffff;
const OJointValue3 ojoint3_STATE0 = 0;
const OJointValue3 ojoint3_STATE1 = 1;

typedef longword OJointValue4;
const OJointValue4 ojoint4_STATE_UNDEF = 0xffffffff;
const OJointValue4 ojoint4_STATE0 = 0;
const OJointValue4 ojoint4_STATE1 = 1;

// ---------------------------------------------------------------------------
// Legacy camera commands (odataCAMERA_COMMAND). AE_ON/AE_OFF take the AGC
// gain maximum and minimum in param[0..1]; SET_AWB_MODE takes an
// ocamparamAWB_* mode in param[0]; DRAW_BOX takes box, x0, y0, width, height.
// ---------------------------------------------------------------------------
typedef word OCameraRequest;
const OCameraRequest ocamreqAE_OFF = 0;
const OCameraRequest ocamreqAE_ON = 1;
const OCameraRequest ocamreqSET_AWB_MODE = 2;
const OCameraRequest ocamreqDRAW_BOX = 3;

const byte ocamparamAWB_AUTO_MODE = 0;
const byte ocamparamAWB_INDOOR_MODE = 1;
const byte ocamparamAWB_OUTDOOR_MODE = 2;
const byte ocamparamAWB_USER_MODE = 3;
const byte ocamparamAWB_FL_MODE = 4; // fluorescent lamp

const byte ocamparamBOX1 = 1;
const byte ocamparamBOX2 = 2;

// ---------------------------------------------------------------------------
// ODataVectorInfo: the header of every data vector.
// ---------------------------------------------------------------------------
const size_t odataOPTIONAL_MAX = 128;

// 192 bytes. infoOffset is 192 (the info array follows the header); wait is
// counted in 8 ms frames. optional[] travels from a command or sound vector
// into the sensor vectors recorded while it plays.
struct ODataVectorInfo {
    MemoryRegionID memRegionID; // shared memory region holding the vector
    longword physAddr;          // the robot's physical address: a pointer there, 32 bits
    longword offset;            // offset of the vector within its region
    longword totalSize;         // bytes, header included
    ODataType type;             // odata*_VECTOR
    longword infoOffset;
    longword infoSize;
    longword maxNumData;
    longword numData;
    OVRSyncKey syncKey;
    longword wait;
    longword optOffset;
    longword optSize;
    longword padding[3];
    byte optional[odataOPTIONAL_MAX];
};

// ---------------------------------------------------------------------------
// OCommandVectorData: joint and LED commands to OVirtualRobotComm.Effector.
// One frame is 8 ms; an element carries up to ocommandMAX_FRAMES frames.
// ---------------------------------------------------------------------------
const size_t ocommandMAX_FRAMES = 16;

// One frame of a command, 8 bytes; cast it to the value type of the element.
struct OCommandValue {
    slongword value[2];
};

struct OJointCommandValue {
    slongword value; // microradians
    byte p;
    byte i;
    byte d;
    byte padding;

    void Set(slongword val, byte kp, byte ki, byte kd);
};

// A Joint2 target, microradians.
struct OJointCommandValue2 {
    slongword value;
    slongword padding;
};

// A Joint3 target (ERS-210 ears): ojoint3_STATE0 or ojoint3_STATE1.
struct OJointCommandValue3 {
    OJointValue3 value;
    word reserved; // used by OVirtualRobotComm
    word padding;
};

struct OJointCommandValue4 {
    OJointValue4 value;
    word period;   // in 8 ms frames
    word reserved; // used by OVirtualRobotComm
};

struct OCameraCommandValue {
    OCameraRequest request;
    byte param[6];
};

// Legacy LED command: period counts 128 ms units (16 frames).
struct OLEDCommandValue {
    OLEDValue led;
    word period;
    word padding;
};

// An LED2 command: led is oledON or oledOFF, period counts 8 ms frames.
struct OLEDCommandValue2 {
    OLEDValue led;
    word period;
    word reserved; // used by OVirtualRobotComm
};

struct OLEDCommandValue3 {
    sword intensity; // 0..255
    OLED3Mode mode;
    word period;     // in 8 ms frames
    word reserved;   // used by OVirtualRobotComm
};

struct ORawJointCommandValue {
    word signal;
    byte p;
    byte i;
    byte d;
    byte padding[3];

    void Set(word sig, byte kp, byte ki, byte kd);
};

struct ORawJointCommandValue2 {
    word signal;
    word padding[3];
};

struct ORawCameraCommandValue {
    word signal;
    word padding[3];

    void Set(word sig) { signal = sig; }
};

struct ORawLEDCommandValue {
    word signal;
    word padding[3];

    void Set(word sig) { signal = sig; }
};

// 32 bytes: what one element of a command vector drives. frameSize is 8 and
// dataSize 128 (ocommandMAX_FRAMES frames).
struct OCommandInfo {
    ODataType type;           // odataJOINT_COMMAND2, odataLED_COMMAND2, ...
    OPrimitiveID primitiveID; // from OPENR::OpenPrimitive
    longword frameNumber;
    longword numFrames;       // valid frames in the element's data
    longword frameSize;
    longword dataOffset;      // from the start of the vector
    longword dataSize;
    longword padding[1];

    void Set(ODataType t, OPrimitiveID id, size_t nframes) {
        type = t;
        primitiveID = id;
        numFrames = (longword)nframes;
    }
};

// 128 bytes: the frames of one command element.
struct OCommandData {
    OCommandValue value[ocommandMAX_FRAMES];
};

// In memory: ODataVectorInfo, OCommandInfo info[maxNumData], then
// OCommandData data[maxNumData].
struct OCommandVectorData {
    ODataVectorInfo vectorInfo;
    OCommandInfo info[1];

    void SetNumData(size_t ndata) { vectorInfo.numData = (longword)ndata; }
    OCommandInfo* GetInfo(int index) { return &info[index]; }
    OCommandData* GetData(int index) {
        return (OCommandData*)((byte*)&vectorInfo + info[index].dataOffset);
    }
};

// ---------------------------------------------------------------------------
// OSensorFrameVectorData: joint and sensor readings from
// OVirtualRobotComm.Sensor, up to osensorframeMAX_FRAMES frames of 8 ms.
// ---------------------------------------------------------------------------
const size_t osensorframeMAX_FRAMES = 16;
const word osensorframeINVALID_SIGNAL = 0xffff;
const slongword opsdINVALID_VALUE = 0;

// One frame of a sensor, 16 bytes; cast it to the type the sensor reports.
struct OSensorValue {
    slongword value;
    word signal;
    word padding[5];
};

struct OAcceleration {
    slongword value;
    word signal;
    word padding[5];
};

struct OAngularVelocity {
    slongword value;
    word signal;
    word padding[5];
};

struct OTemperature {
    slongword value;
    word signal;
    word padding[5];
};

struct OForce {
    slongword value;
    word signal;
    word padding[5];
};

struct OPressure {
    slongword value;
    word signal;
    word padding[5];
};

struct OLength {
    slongword value;
    word signal;
    word padding[5];
};

struct OSwitchStatus {
    OSwitchValue value;
    word signal;
    word padding[5];
};

// One frame of a joint, 16 bytes: the measured angle, and the commanded one.
struct OJointValue {
    slongword value;     // microradians
    word signal;
    sword pwmDuty;
    slongword refValue;  // commanded angle, microradians
    word refSignal;
    word padding[1];

    OJointValue() {}
    OJointValue(slongword val, word sig, sword pwm, slongword rv, word rs)
        : value(val), signal(sig), pwmDuty(pwm), refValue(rv), refSignal(rs) {}
};

// 32 bytes: one sensor of a sensor vector. frameNumber is that of the first
// frame; frameSize is 16 and dataSize 256.
struct OSensorFrameInfo {
    ODataType type;
    OPrimitiveID primitiveID;
    longword frameNumber;
    longword numFrames;
    longword frameSize;
    longword dataOffset;
    longword dataSize;
    longword padding[1];

    void Set(ODataType t, OPrimitiveID id, size_t nframes) {
        type = t;
        primitiveID = id;
        numFrames = (longword)nframes;
    }
};

// 256 bytes: the frames of one sensor.
struct OSensorFrameData {
    OSensorValue frame[osensorframeMAX_FRAMES];
};

// In memory: ODataVectorInfo, OSensorFrameInfo info[maxNumData], then
// OSensorFrameData data[maxNumData].
struct OSensorFrameVectorData {
    ODataVectorInfo vectorInfo;
    OSensorFrameInfo info[1];

    void SetNumData(size_t ndata) { vectorInfo.numData = (longword)ndata; }
    OSensorFrameInfo* GetInfo(int index) { return &info[index]; }
    OSensorFrameData* GetData(int index) {
        return (OSensorFrameData*)((byte*)&vectorInfo + info[index].dataOffset);
    }
};

// ---------------------------------------------------------------------------
// OSoundVectorData: sound to a Speaker primitive, or from a Mic.
// ---------------------------------------------------------------------------
typedef word OSoundFormat;
const OSoundFormat osoundformatUNDEF = 0;
const OSoundFormat osoundformatPCM = 1;
const OSoundFormat osoundformatUSB_MIDI = 2;
const OSoundFormat osoundformatSMF = 3; // standard MIDI file

typedef word OSoundChannel;
const OSoundChannel osoundchannelUNDEF = 0;
const OSoundChannel osoundchannelMONO = 1;
const OSoundChannel osoundchannelSTEREO = 2;

// 64 bytes: one sound buffer of a sound vector.
struct OSoundInfo {
    ODataType type;
    OPrimitiveID primitiveID;
    longword frameNumber;
    longword frameSize;
    longword dataOffset;     // from the start of the vector
    longword maxDataSize;    // capacity of the buffer
    longword dataSize;       // bytes to play
    OSoundFormat format;
    OSoundChannel channel;
    word samplingRate;       // Hz
    word bitsPerSample;
    longword actualDataSize;
    longword padding[6];

    void Set(ODataType t, OPrimitiveID id, size_t dsize) {
        type = t;
        primitiveID = id;
        dataSize = (longword)dsize;
    }
};

struct OSoundSampleStereo16 {
    sword L;
    sword R;
};

// In memory: ODataVectorInfo, OSoundInfo info[maxNumData], then the buffers.
struct OSoundVectorData {
    ODataVectorInfo vectorInfo;
    OSoundInfo info[1];

    void SetNumData(size_t ndata) { vectorInfo.numData = (longword)ndata; }
    OSoundInfo* GetInfo(int index) { return &info[index]; }
    byte* GetData(int index) { return (byte*)&vectorInfo + info[index].dataOffset; }
};

// ---------------------------------------------------------------------------
// OFbkImageVectorData: one camera frame, four layers indexed by
// ofbkimageLAYER_*; read a band of a layer through OFbkImage (OFbkImage.h).
// ---------------------------------------------------------------------------

// 32 bytes: one layer of a camera frame.
struct OFbkImageInfo {
    ODataType type;           // odataFBK_YCrCb, odataFBK_YCrCb_HPF or odataFBK_CDT
    OPrimitiveID primitiveID; // the FbkImageSensor
    longword frameNumber;     // 8 ms frame counter, shared with the sensors
    longword dataOffset;      // from the start of the vector
    longword dataSize;
    longword width;           // pixels
    longword height;
    longword padding[1];
};

struct OFbkImageVectorData {
    ODataVectorInfo vectorInfo;
    OFbkImageInfo info[1];

    void SetPrimitiveID(OPrimitiveID primitiveID) {
        for (longword i = 0; i < vectorInfo.numData; i++) info[i].primitiveID = primitiveID;
    }
    OFbkImageInfo* GetInfo(int index) { return &info[index]; }
    byte* GetData(int index) { return (byte*)&vectorInfo + info[index].dataOffset; }
};

typedef int OFbkImageLayer;
const OFbkImageLayer ofbkimageLAYER_H = 0; // high resolution
const OFbkImageLayer ofbkimageLAYER_M = 1; // middle
const OFbkImageLayer ofbkimageLAYER_L = 2; // low
const OFbkImageLayer ofbkimageLAYER_C = 3; // color detection result

// ---------------------------------------------------------------------------
// OCdtVectorData: color detection tables for the FbkImageSensor. Each of
// ocdtNUM_CHANNELS channels has one Cr/Cb box per Y segment (Y / 8); a pixel
// of layer C has bit k set when it lies in channel k's box (ocdtCHANNELk).
// ---------------------------------------------------------------------------
const int ocdtNUM_CHANNELS = 8;

typedef longword OCdtChannel;
const OCdtChannel ocdtCHANNEL_UNDEF = 0x00;
const OCdtChannel ocdtCHANNEL0 = 0x01;
const OCdtChannel ocdtCHANNEL1 = 0x02;
const OCdtChannel ocdtCHANNEL2 = 0x04;
const OCdtChannel ocdtCHANNEL3 = 0x08;
const OCdtChannel ocdtCHANNEL4 = 0x10;
const OCdtChannel ocdtCHANNEL5 = 0x20;
const OCdtChannel ocdtCHANNEL6 = 0x40;
const OCdtChannel ocdtCHANNEL7 = 0x80;

const int ocdtMAX_Y_SEGMENT = 32;
const longword ocdtINIT = 0x80808080; // every bound 0x80: the box holds only Cr = Cb = 0x80
const longword ocdtCr_MAX_MASK = 0x0000ff00;
const longword ocdtCr_MIN_MASK = 0x000000ff;
const longword ocdtCb_MAX_MASK = 0xff000000;
const longword ocdtCb_MIN_MASK = 0x00ff0000;

// 144 bytes: the table of one channel. A table entry packs
// Cb_max << 24 | Cb_min << 16 | Cr_max << 8 | Cr_min (offset binary 0..255).
struct OCdtInfo {
    ODataType type;           // odataCDT
    OPrimitiveID primitiveID; // the FbkImageSensor
    OCdtChannel channel;      // one ocdtCHANNELk
    longword table[ocdtMAX_Y_SEGMENT];
    longword padding;

    void Init(OPrimitiveID prmID, OCdtChannel chan) {
        type = odataCDT;
        primitiveID = prmID;
        channel = chan;
        for (int n = 0; n < ocdtMAX_Y_SEGMENT; n++) table[n] = ocdtINIT;
    }
    void Set(int y_segment, byte cr_max, byte cr_min, byte cb_max, byte cb_min) {
        table[y_segment] = (((longword)cb_max << 24) & ocdtCb_MAX_MASK) |
                           (((longword)cb_min << 16) & ocdtCb_MIN_MASK) |
                           (((longword)cr_max << 8) & ocdtCr_MAX_MASK) |
                           ((longword)cr_min & ocdtCr_MIN_MASK);
    }
};

struct OCdtVectorData {
    ODataVectorInfo vectorInfo;
    OCdtInfo info[ocdtNUM_CHANNELS];

    void SetNumData(size_t ndata) { vectorInfo.numData = (longword)ndata; }
    OCdtInfo* GetInfo(int index) { return &info[index]; }
};

// ---------------------------------------------------------------------------
// Primitive maps and CPC trees (system data vectors).
// ---------------------------------------------------------------------------

// 160 bytes: one primitive of the robot.
struct OPrimitiveInfo {
    ODataType type;
    OPrimitiveID primitiveID;
    OPrimitiveType primitiveType;
    OSensorType sensorType;
    OStatus primitiveStatus;
    longword padding[3];
    char locator[ovrPATH_MAX + 1];
};

struct OPrimitiveMapData {
    ODataVectorInfo vectorInfo;
    OPrimitiveInfo info[1];

    OPrimitiveInfo* GetInfo(int index) { return &info[index]; }
};

// 12 bytes: one CPC (configurable physical component) of the robot.
struct OCPCInfo {
    ODataType type;
    word cpcClass;
    word cpcSubClass;
    word cpcType;
    word numReceptors;
};

struct OCPCTreeData {
    ODataVectorInfo vectorInfo;
    OCPCInfo info[1];

    OCPCInfo* GetInfo(int index) { return &info[index]; }
};

#if defined(__cplusplus) && __cplusplus >= 201103L
static_assert(sizeof(ODataVectorInfo) == 192, "ODataVectorInfo is 192 bytes");
static_assert(sizeof(OCommandValue) == 8, "a command frame is 8 bytes");
static_assert(sizeof(OJointCommandValue2) == 8 && sizeof(OJointCommandValue3) == 8 &&
                  sizeof(OLEDCommandValue2) == 8 && sizeof(OLEDCommandValue3) == 8,
              "command values fit one 8-byte frame");
static_assert(sizeof(OCommandInfo) == 32, "OCommandInfo is 32 bytes");
static_assert(sizeof(OCommandData) == 128, "OCommandData is 128 bytes");
static_assert(sizeof(OSensorValue) == 16 && sizeof(OJointValue) == 16,
              "a sensor frame is 16 bytes");
static_assert(sizeof(OSensorFrameInfo) == 32, "OSensorFrameInfo is 32 bytes");
static_assert(sizeof(OSensorFrameData) == 256, "OSensorFrameData is 256 bytes");
static_assert(sizeof(OSoundInfo) == 64, "OSoundInfo is 64 bytes");
static_assert(sizeof(OFbkImageInfo) == 32, "OFbkImageInfo is 32 bytes");
static_assert(sizeof(OCdtInfo) == 144, "OCdtInfo is 144 bytes");
static_assert(sizeof(OPrimitiveInfo) == 160, "OPrimitiveInfo is 160 bytes");
static_assert(sizeof(OCPCInfo) == 12, "OCPCInfo is 12 bytes");
#endif

#endif /* _ODataFormats_h_DEFINED */
