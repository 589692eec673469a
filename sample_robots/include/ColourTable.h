// ColourTable: loads a colour detection table for the camera from a design
// data file, as the samples that see colours do (BallTrack, Chaser, Goalie,
// BallDist, Localise). The file has one line per Y range: "Y_MIN Y_MAX CR_MIN CR_MAX
// CB_MIN CB_MAX" for channel 0, or the same with the channel first, "CHANNEL
// Y_MIN ..."; '#' starts a comment line. Every Y segment (Y/8) a line covers
// gets its Cr and Cb ranges in that channel; the segments no line names hold
// nothing.
#ifndef ColourTable_h_DEFINED
#define ColourTable_h_DEFINED

#include <stdio.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OSyslog.h>
#include <OPENR/ODataFormats.h>

// Loads channels 0 .. channels-1 of the table named by keyword into the
// engine of camera. False, with a line naming who (and the file's line for a
// bad one), on failure.
static inline bool LoadColourTable(const char* who, const char* keyword, OPrimitiveID camera,
                                   int channels) {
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
    cdt->SetNumData(channels);
    for (int c = 0; c < channels; c++) {
        OCdtInfo* info = cdt->GetInfo(c);
        info->Init(camera, (OCdtChannel)(1 << c));
        // Init leaves every segment holding Cr = Cb = 128, which grey walls
        // and the white lines hit; the segments no line names hold nothing.
        for (int seg = 0; seg < ocdtMAX_Y_SEGMENT; seg++) info->Set(seg, 0, 255, 0, 255);
    }
    char line[128];
    size_t pos = 0;
    int ranges = 0, number = 0;
    bool bad = false;
    while (pos < size) {
        size_t n = 0;
        while (pos < size && addr[pos] != '\n' && n + 1 < sizeof(line)) line[n++] = addr[pos++];
        while (pos < size && addr[pos] != '\n') pos++;
        pos++;
        line[n] = '\0';
        number++;
        const char* first = line;
        while (*first == ' ' || *first == '\t') first++;
        if (*first == '#' || *first == '\0' || *first == '\r') continue;
        int v[7];
        int got = sscanf(line, "%d %d %d %d %d %d %d", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5],
                         &v[6]);
        int ch = got == 7 ? v[0] : 0;
        const int* r = got == 7 ? v + 1 : v;  // y_min y_max cr_min cr_max cb_min cb_max
        if ((got != 6 && got != 7) || ch < 0 || ch >= channels || r[0] < 0 || r[1] > 255 ||
            r[0] > r[1]) {
            OSYSPRINT(("%s: %s line %d: expected [CHANNEL (0..%d)] Y_MIN Y_MAX CR_MIN CR_MAX "
                       "CB_MIN CB_MAX (0..255): %s\n",
                       who, keyword, number, channels - 1, line));
            bad = true;
            continue;
        }
        for (int seg = r[0] / 8; seg <= r[1] / 8 && seg < ocdtMAX_Y_SEGMENT; seg++) {
            cdt->GetInfo(ch)->Set(seg, r[3], r[2], r[5], r[4]);
        }
        ranges++;
    }
    OPENR::DeleteDesignData(dataID);
    OStatus result = bad ? oFAIL : OPENR::SetCdtVectorData(cdtID);
    OPENR::DeleteCdtVectorData(cdtID);
    if (ranges == 0 || result != oSUCCESS) {
        OSYSLOG1(
            (osyslogERROR, "%s: colour table not set (%d ranges, status %d)", who, ranges, result));
        return false;
    }
    return true;
}

#endif
