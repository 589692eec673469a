// BallSight: what the Chaser and Goalie samples see of the ball. The ball's
// colour table goes into channel 0 of the colour detection engine (from a
// design data file); each image's layer C then marks the ball's pixels, and
// their centre gives the ball's angle from the optical axis by the pinhole
// model, as in the BallTrack sample.
#ifndef BallSight_h_DEFINED
#define BallSight_h_DEFINED

#include <math.h>
#include <stdio.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OUnits.h>
#include <OPENR/ODataFormats.h>
#include <OPENR/OFbkImage.h>

const double SIGHT_FOV_H_DEG = 57.6;
const double SIGHT_FOV_V_DEG = 47.8;
const int SIGHT_MIN_PIXELS = 8;  // in layer C; fewer are a red and yellow edge

struct BallSight {
    bool seen;
    int pixels;       // in layer C
    double rightDeg;  // the ball's angle right of the optical axis
    double downDeg;   // and below it
};

static inline BallSight FindBall(OFbkImageVectorData* fbk) {
    OFbkImageInfo* info = fbk->GetInfo(ofbkimageLAYER_C);
    OFbkImage cdt(info, fbk->GetData(ofbkimageLAYER_C), ofbkimageBAND_CDT);
    BallSight s;
    s.seen = false;
    s.pixels = 0;
    s.rightDeg = s.downDeg = 0.0;
    double sx = 0.0, sy = 0.0;
    // The last row of layer C is the tag, not image.
    for (int y = 0; y < cdt.Height() - 1; y++) {
        for (int x = 0; x < cdt.Width(); x++) {
            if (cdt.Pixel(x, y) & ocdtCHANNEL0) {
                s.pixels++;
                sx += x;
                sy += y;
            }
        }
    }
    if (s.pixels < SIGHT_MIN_PIXELS) return s;
    double cx = (cdt.Width() - 1) / 2.0, cy = (cdt.Height() - 1) / 2.0;
    double fx = (cdt.Width() / 2.0) / tan(radians(SIGHT_FOV_H_DEG / 2.0));
    double fy = (cdt.Height() / 2.0) / tan(radians(SIGHT_FOV_V_DEG / 2.0));
    s.rightDeg = degrees(atan((sx / s.pixels - cx) / fx));
    s.downDeg = degrees(atan((sy / s.pixels - cy) / fy));
    s.seen = true;
    return s;
}

// The design data file named by keyword has lines "y_min y_max cr_min
// cr_max cb_min cb_max"; every Y segment (Y/8) a line covers gets its Cr and
// Cb ranges in channel 0. False (and a log line naming who) on failure.
static inline bool LoadBallColours(const char* who, const char* keyword, OPrimitiveID camera) {
    ODesignDataID dataID;
    byte* addr;
    size_t size;
    if (OPENR::FindDesignData(keyword, &dataID, &addr, &size) != oSUCCESS) {
        OSYSLOG1((osyslogERROR, "%s: no %s in DESIGNDB.CFG", who, keyword));
        return false;
    }
    MemoryRegionID cdtID;
    OCdtVectorData* cdt;
    if (OPENR::NewCdtVectorData(&cdtID, &cdt) != oSUCCESS) {
        OSYSLOG1((osyslogERROR, "%s: NewCdtVectorData failed", who));
        OPENR::DeleteDesignData(dataID);
        return false;
    }
    cdt->SetNumData(1);
    OCdtInfo* info = cdt->GetInfo(0);
    info->Init(camera, ocdtCHANNEL0);
    // Init leaves every segment holding Cr = Cb = 128, which grey walls and
    // the white lines hit; the segments no line names hold nothing instead.
    for (int seg = 0; seg < ocdtMAX_Y_SEGMENT; seg++) info->Set(seg, 0, 255, 0, 255);
    char line[128];
    size_t pos = 0;
    int ranges = 0;
    while (pos < size) {
        size_t n = 0;
        while (pos < size && addr[pos] != '\n' && n + 1 < sizeof(line)) line[n++] = addr[pos++];
        while (pos < size && addr[pos] != '\n') pos++;
        pos++;
        line[n] = '\0';
        int y0, y1, cr0, cr1, cb0, cb1;
        if (line[0] == '#') continue;
        if (sscanf(line, "%d %d %d %d %d %d", &y0, &y1, &cr0, &cr1, &cb0, &cb1) != 6) continue;
        for (int seg = y0 / 8; seg <= y1 / 8 && seg < ocdtMAX_Y_SEGMENT; seg++) {
            info->Set(seg, cr1, cr0, cb1, cb0);
        }
        ranges++;
    }
    OPENR::DeleteDesignData(dataID);
    OStatus result = OPENR::SetCdtVectorData(cdtID);
    OPENR::DeleteCdtVectorData(cdtID);
    if (ranges == 0 || result != oSUCCESS) {
        OSYSLOG1(
            (osyslogERROR, "%s: colour table not set (%d ranges, status %d)", who, ranges, result));
        return false;
    }
    return true;
}

#endif
