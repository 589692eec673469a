// PlayerBody: the Chaser and Goalie samples' joints: the head's tilt and pan
// and the twelve leg joints, commanded together in vectors of 4 frames (32
// ms, about an image's time). The head goes towards its target no faster
// than it can follow; the legs play a GaitRunner.
#ifndef PlayerBody_h_DEFINED
#define PlayerBody_h_DEFINED

#include <OPENR/OPENRAPI.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OUnits.h>
#include <OPENR/OSubject.h>
#include <OPENR/ODataFormats.h>
#include "GaitRunner.h"
#include "FreeRegion.h"

const int PLAYER_HEAD_JOINTS = 2;  // tilt, pan
const int PLAYER_JOINTS = PLAYER_HEAD_JOINTS + GAIT_JOINTS;
const int PLAYER_VECTORS = 2;
const int PLAYER_FRAMES = 4;
const int PLAYER_TILT = 0;
const int PLAYER_PAN = 1;
const double PLAYER_HEAD_SPEED_DEG = 1.5;  // per 8 ms frame
const double PLAYER_TILT_MIN = -80.0, PLAYER_TILT_MAX = 0.0, PLAYER_PAN_LIMIT = 88.0;

static const char* const PLAYER_LOCATORS[PLAYER_JOINTS] = {
    "PRM:/r1/c1-Joint2:j1",    "PRM:/r1/c1/c2-Joint2:j2",    "PRM:/r2/c1-Joint2:j1",
    "PRM:/r2/c1/c2-Joint2:j2", "PRM:/r2/c1/c2/c3-Joint2:j3", "PRM:/r3/c1-Joint2:j1",
    "PRM:/r3/c1/c2-Joint2:j2", "PRM:/r3/c1/c2/c3-Joint2:j3", "PRM:/r4/c1-Joint2:j1",
    "PRM:/r4/c1/c2-Joint2:j2", "PRM:/r4/c1/c2/c3-Joint2:j3", "PRM:/r5/c1-Joint2:j1",
    "PRM:/r5/c1/c2-Joint2:j2", "PRM:/r5/c1/c2/c3-Joint2:j3"};

struct PlayerBody {
    OPrimitiveID joint[PLAYER_JOINTS];
    RCRegion* region[PLAYER_VECTORS];
    double headTarget[PLAYER_HEAD_JOINTS];     // degrees
    double headCommanded[PLAYER_HEAD_JOINTS];  // degrees, the last frame sent
    GaitRunner legs;

    // Opens the joints and makes the command vectors; false (logged) on failure.
    bool Open(const char* who) {
        for (int j = 0; j < PLAYER_JOINTS; j++) {
            if (OPENR::OpenPrimitive(PLAYER_LOCATORS[j], &joint[j]) != oSUCCESS) {
                OSYSLOG1((osyslogERROR, "%s: cannot open %s", who, PLAYER_LOCATORS[j]));
                return false;
            }
        }
        for (int v = 0; v < PLAYER_VECTORS; v++) {
            MemoryRegionID id;
            OCommandVectorData* vec;
            if (OPENR::NewCommandVectorData(PLAYER_JOINTS, &id, &vec) != oSUCCESS) return false;
            vec->SetNumData(PLAYER_JOINTS);
            for (int j = 0; j < PLAYER_JOINTS; j++)
                vec->GetInfo(j)->Set(odataJOINT_COMMAND2, joint[j], PLAYER_FRAMES);
            region[v] = new RCRegion(vec->vectorInfo.memRegionID, vec->vectorInfo.offset,
                                     (void*)vec, vec->vectorInfo.totalSize);
        }
        return true;
    }

    // From where the joints are now: the head stays, the legs ease into
    // standing over half a second.
    void Start() {
        double now[GAIT_JOINTS];
        for (int j = 0; j < PLAYER_JOINTS; j++) {
            OJointValue current;
            OPENR::GetJointValue(joint[j], &current);
            double rad = current.value / 1000000.0;
            if (j < PLAYER_HEAD_JOINTS)
                headCommanded[j] = headTarget[j] = degrees(rad);
            else
                now[j - PLAYER_HEAD_JOINTS] = rad;
            OPENR::EnableJointGain(joint[j]);
        }
        OPENR::SetDefaultJointGain(oprimitiveID_UNDEF);
        legs.Start(now, 64);
    }

    // The measured head angle, degrees.
    double Head(int j) const {
        OJointValue v;
        OPENR::GetJointValue(joint[j], &v);
        return degrees(v.value / 1000000.0);
    }

    void AimHead(double tilt, double pan) {
        if (tilt < PLAYER_TILT_MIN) tilt = PLAYER_TILT_MIN;
        if (tilt > PLAYER_TILT_MAX) tilt = PLAYER_TILT_MAX;
        if (pan < -PLAYER_PAN_LIMIT) pan = -PLAYER_PAN_LIMIT;
        if (pan > PLAYER_PAN_LIMIT) pan = PLAYER_PAN_LIMIT;
        headTarget[PLAYER_TILT] = tilt;
        headTarget[PLAYER_PAN] = pan;
    }

    // Fills a free vector with the next 32 ms and sets it as the subject's data.
    void SendNext(OSubject* move) {
        RCRegion* free = FreeRegion(region, PLAYER_VECTORS);
        if (free == 0) return;
        OCommandVectorData* vec = (OCommandVectorData*)free->Base();
        for (int f = 0; f < PLAYER_FRAMES; f++) {
            for (int j = 0; j < PLAYER_HEAD_JOINTS; j++) {
                double step = headTarget[j] - headCommanded[j];
                if (step > PLAYER_HEAD_SPEED_DEG) step = PLAYER_HEAD_SPEED_DEG;
                if (step < -PLAYER_HEAD_SPEED_DEG) step = -PLAYER_HEAD_SPEED_DEG;
                headCommanded[j] += step;
                ((OJointCommandValue2*)vec->GetData(j)->value)[f].value =
                    oradians(headCommanded[j]);
            }
            double leg[GAIT_JOINTS];
            legs.Next(leg);
            for (int j = 0; j < GAIT_JOINTS; j++)
                ((OJointCommandValue2*)vec->GetData(PLAYER_HEAD_JOINTS + j)->value)[f].value =
                    micro(leg[j]);
        }
        move->SetData(free);
    }
};

#endif
