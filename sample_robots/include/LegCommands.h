// LegCommands: the twelve leg joints of the ERS-210 and the command vectors
// that move them, as the Crawl and Turn samples (and the Tumble test robot)
// send them: two vectors of ocommandMAX_FRAMES frames, used in turn, each
// filled with the next frames of a four-beat gait (FourBeatGait.h) when the
// virtual robot is ready for it. An object opens the legs in its DoInit,
// enables their gains in DoStart, and at each ready hands its subject the
// next vector.
#ifndef LegCommands_h_DEFINED
#define LegCommands_h_DEFINED

#include <OPENR/OPENRAPI.h>
#include <OPENR/OUnits.h>
#include <OPENR/ODataFormats.h>
#include <OPENR/RCRegion.h>
#include "FourBeatGait.h"
#include "FreeRegion.h"

const int LEG_VECTORS = 2;

class LegCommands {
public:
    LegCommands() : frame_(0)
    {
        for (int v = 0; v < LEG_VECTORS; v++) region_[v] = 0;
    }

    // The leg primitives, and the vectors set up for them.
    OStatus Open()
    {
        // Legs in the order r2 (left fore), r3 (left hind), r4 (right fore), r5 (right hind).
        static const char* const LOCATORS[GAIT_JOINTS] = {
            "PRM:/r2/c1-Joint2:j1", "PRM:/r2/c1/c2-Joint2:j2", "PRM:/r2/c1/c2/c3-Joint2:j3",
            "PRM:/r3/c1-Joint2:j1", "PRM:/r3/c1/c2-Joint2:j2", "PRM:/r3/c1/c2/c3-Joint2:j3",
            "PRM:/r4/c1-Joint2:j1", "PRM:/r4/c1/c2-Joint2:j2", "PRM:/r4/c1/c2/c3-Joint2:j3",
            "PRM:/r5/c1-Joint2:j1", "PRM:/r5/c1/c2-Joint2:j2", "PRM:/r5/c1/c2/c3-Joint2:j3"
        };
        for (int j = 0; j < GAIT_JOINTS; j++) {
            if (OPENR::OpenPrimitive(LOCATORS[j], &joint_[j]) != oSUCCESS) return oFAIL;
        }
        for (int v = 0; v < LEG_VECTORS; v++) {
            MemoryRegionID id;
            OCommandVectorData* vec;
            if (OPENR::NewCommandVectorData(GAIT_JOINTS, &id, &vec) != oSUCCESS) return oFAIL;
            vec->SetNumData(GAIT_JOINTS);
            for (int j = 0; j < GAIT_JOINTS; j++) {
                vec->GetInfo(j)->Set(odataJOINT_COMMAND2, joint_[j], ocommandMAX_FRAMES);
            }
            region_[v] = new RCRegion(vec->vectorInfo.memRegionID, vec->vectorInfo.offset,
                                      (void*)vec, vec->vectorInfo.totalSize);
        }
        return oSUCCESS;
    }

    void EnableGains()
    {
        for (int j = 0; j < GAIT_JOINTS; j++) OPENR::EnableJointGain(joint_[j]);
        OPENR::SetDefaultJointGain(oprimitiveID_UNDEF);
    }

    // The next free vector, filled with the gait's next frames; 0 when both
    // are still with the virtual robot.
    RCRegion* Next(const FourBeatGait& gait) { return NextOf(GaitFrames(gait)); }

    // The same, with the frames from targets(frame, joints): any script of
    // joint angles (radians, in FourBeatGait's leg order) by 8 ms frame.
    template <class Targets>
    RCRegion* NextOf(Targets targets)
    {
        RCRegion* region = FreeRegion(region_, LEG_VECTORS);
        if (region == 0) return 0;
        OCommandVectorData* vec = (OCommandVectorData*)region->Base();
        for (int f = 0; f < ocommandMAX_FRAMES; f++) {
            double joints[GAIT_JOINTS];
            targets(frame_ + f, joints);
            for (int j = 0; j < GAIT_JOINTS; j++) {
                OJointCommandValue2* value = (OJointCommandValue2*)vec->GetData(j)->value;
                value[f].value = micro(joints[j]);
            }
        }
        frame_ += ocommandMAX_FRAMES;
        return region;
    }

    // Frames handed over so far.
    int Frames() const { return frame_; }

private:
    struct GaitFrames {
        explicit GaitFrames(const FourBeatGait& g) : gait(g) {}
        void operator()(int frame, double* joints) const { GaitTargets(gait, frame, joints); }
        const FourBeatGait& gait;
    };

    OPrimitiveID joint_[GAIT_JOINTS];
    RCRegion* region_[LEG_VECTORS];
    int frame_;
};

#endif
