// GaitRunner: the Chaser and Goalie samples' legs. It plays one of a few
// four-beat gaits (FourBeatGait.h) a cycle at a time: Crawl's walk, the walk
// steered to either side (shorter steps on the inner side), Turn's turn on
// the spot and its mirror image, or standing still. A new gait asked for
// starts when the cycle under way ends: the lifted leg is put down, the
// standing legs move to the new gait's first pose, and its first leg lifts,
// a key pose each. A kick asked for while walking replaces the next swing of
// the fore leg on that side by a fast, long swing forward with the knee
// stretched, so the paw hits what is in front of it at speed; the other
// three legs stand as they do in that beat of the walk. Plain C++, no
// OPEN-R: joints in radians, in FourBeatGait's leg order.
#ifndef GaitRunner_h_DEFINED
#define GaitRunner_h_DEFINED

#include "FourBeatGait.h"
#include "CrawlGait.h"
#include "TurnGait.h"

enum GaitMode {
    GAIT_STAND,
    GAIT_WALK,
    GAIT_ARC_LEFT,
    GAIT_ARC_RIGHT,
    GAIT_TURN_LEFT,
    GAIT_TURN_RIGHT,
    GAIT_BACK
};

const double GAIT_ARC_STEER = 0.6;  // share of the inner legs' steps taken off
const int GAIT_CHANGE_FRAMES = 8;   // per key pose of a change of gait
const int GAIT_KICK_OUT = 3;        // frames of the swing out: 24 ms
const int GAIT_KICK_HOLD = 6;
const int GAIT_KICK_BACK = 12;
const double GAIT_KICK_J1_DEG = 65.0;
const double GAIT_KICK_KNEE_DEG = 15.0;
const int GAIT_LEFT_FORE = 0;
const int GAIT_RIGHT_FORE = 2;

static inline FourBeatGait GaitFor(int mode) {
    switch (mode) {
        case GAIT_ARC_LEFT:
            return GaitSteer(CRAWL_GAIT, GAIT_ARC_STEER);
        case GAIT_ARC_RIGHT:
            return GaitSteer(CRAWL_GAIT, -GAIT_ARC_STEER);
        case GAIT_TURN_LEFT:
            return TURN_GAIT;
        case GAIT_TURN_RIGHT:
            return GaitMirror(TURN_GAIT);
        case GAIT_BACK:
            return GaitBackward(CRAWL_GAIT);
        default:
            return CRAWL_GAIT;
    }
}

// All four legs standing at phase 0 of the walk.
static inline void GaitStandPose(double* joints) {
    const double DEG = 3.14159265358979323846 / 180.0;
    for (int leg = 0; leg < GAIT_LEGS; leg++) {
        joints[leg * 3 + 0] = 0.0;
        joints[leg * 3 + 1] = CRAWL_GAIT.j2BaseDeg * DEG;
        joints[leg * 3 + 2] = CRAWL_GAIT.stanceKneeDeg * DEG;
    }
}

struct GaitRunner {
    int mode;       // the gait being played
    int requested;  // the gait to play from the next cycle
    FourBeatGait gait;
    int frame;  // within the cycle
    // A change of gait (or the start): straight lines through up to four poses.
    double keys[4][GAIT_JOINTS];
    int numKeys;
    int changeFrame;  // -1 when no change is under way
    int kickLeg;      // requested kick, -1 none
    int kickFrame;    // frame of the kick under way, -1 none
    int kicks;        // kicks made
    int walkCycles;   // cycles walked forward (straight or curved) less those walked back
    double last[GAIT_JOINTS];

    // Eases from the joints the legs have now to standing, over frames.
    void Start(const double* now, int frames) {
        mode = requested = GAIT_STAND;
        gait = CRAWL_GAIT;
        frame = 0;
        kickLeg = kickFrame = -1;
        kicks = 0;
        walkCycles = 0;
        for (int j = 0; j < GAIT_JOINTS; j++) keys[0][j] = last[j] = now[j];
        GaitStandPose(keys[1]);
        numKeys = 2;
        changeFrame = 0;
        startFrames = frames;
    }

    void Request(int m) { requested = m; }
    void RequestKick(int foreLeg) { kickLeg = foreLeg; }
    bool Walking() const {
        return mode == GAIT_WALK || mode == GAIT_ARC_LEFT || mode == GAIT_ARC_RIGHT;
    }

    // The joints for the next 8 ms frame.
    void Next(double* joints) {
        if (changeFrame >= 0) {
            StepChange(joints);
        } else if (mode == GAIT_STAND) {
            GaitStandPose(joints);
            if (requested != GAIT_STAND) BeginChange(requested);
        } else if (kickFrame >= 0) {
            StepKick(joints);
        } else {
            if (Walking() && kickLeg >= 0 && frame % (GAIT_KEYS_PER_BEAT * gait.keyFrames) == 0 &&
                gait.order[frame / (GAIT_KEYS_PER_BEAT * gait.keyFrames)] == kickLeg) {
                kickFrame = 0;
                StepKick(joints);
            } else {
                CycleTargets(frame, joints);
                frame++;
                if (frame == GaitCycleFrames(gait)) {
                    frame = 0;
                    if (Walking()) walkCycles++;
                    if (mode == GAIT_BACK) walkCycles--;
                    if (requested != mode) BeginChange(requested);
                }
            }
        }
        for (int j = 0; j < GAIT_JOINTS; j++) last[j] = joints[j];
    }

private:
    int startFrames;

    void CycleTargets(int f, double* joints) const {
        double from[GAIT_JOINTS], to[GAIT_JOINTS];
        int key = f / gait.keyFrames;
        GaitKeyPose(gait, key, from);
        GaitKeyPose(gait, key + 1, to);
        double t = (double)(f % gait.keyFrames) / gait.keyFrames;
        for (int j = 0; j < GAIT_JOINTS; j++) joints[j] = from[j] + (to[j] - from[j]) * t;
    }

    static void KneesDown(double* joints, double kneeDeg) {
        const double DEG = 3.14159265358979323846 / 180.0;
        for (int leg = 0; leg < GAIT_LEGS; leg++) joints[leg * 3 + 2] = kneeDeg * DEG;
    }

    void BeginChange(int m) {
        for (int j = 0; j < GAIT_JOINTS; j++) keys[0][j] = last[j];
        for (int j = 0; j < GAIT_JOINTS; j++) keys[1][j] = last[j];
        KneesDown(keys[1], gait.stanceKneeDeg);
        if (m == GAIT_STAND) {
            GaitStandPose(keys[2]);
            numKeys = 3;
        } else {
            FourBeatGait next = GaitFor(m);
            GaitKeyPose(next, 0, keys[3]);
            for (int j = 0; j < GAIT_JOINTS; j++) keys[2][j] = keys[3][j];
            KneesDown(keys[2], next.stanceKneeDeg);
            numKeys = 4;
        }
        startFrames = GAIT_CHANGE_FRAMES;
        changeFrame = 0;
        mode = m;
    }

    void StepChange(double* joints) {
        int segment = changeFrame / startFrames;
        double t = (double)(changeFrame % startFrames + 1) / startFrames;
        for (int j = 0; j < GAIT_JOINTS; j++)
            joints[j] = keys[segment][j] + (keys[segment + 1][j] - keys[segment][j]) * t;
        changeFrame++;
        if (changeFrame >= (numKeys - 1) * startFrames) {
            changeFrame = -1;
            if (mode != GAIT_STAND) {
                gait = GaitFor(mode);
                frame = 0;
            }
        }
    }

    // Out fast, hold, back to the lifted pose of the beat; then the walk
    // goes on with that leg's swing.
    void StepKick(double* joints) {
        const double DEG = 3.14159265358979323846 / 180.0;
        double base[GAIT_JOINTS], out[GAIT_JOINTS];
        GaitKeyPose(gait, frame / gait.keyFrames, base);
        for (int j = 0; j < GAIT_JOINTS; j++) out[j] = base[j];
        out[kickLeg * 3 + 0] = GAIT_KICK_J1_DEG * DEG;
        out[kickLeg * 3 + 2] = GAIT_KICK_KNEE_DEG * DEG;
        double t;
        if (kickFrame < GAIT_KICK_OUT)
            t = (double)(kickFrame + 1) / GAIT_KICK_OUT;
        else if (kickFrame < GAIT_KICK_OUT + GAIT_KICK_HOLD)
            t = 1.0;
        else
            t = 1.0 - (double)(kickFrame - GAIT_KICK_OUT - GAIT_KICK_HOLD + 1) / GAIT_KICK_BACK;
        for (int j = 0; j < GAIT_JOINTS; j++) joints[j] = base[j] + (out[j] - base[j]) * t;
        kickFrame++;
        if (kickFrame >= GAIT_KICK_OUT + GAIT_KICK_HOLD + GAIT_KICK_BACK) {
            kickFrame = -1;
            kickLeg = -1;
            kicks++;
            // The beat goes on from its lifted pose.
            CycleTargets(frame, joints);
            frame++;
        }
    }
};

#endif
