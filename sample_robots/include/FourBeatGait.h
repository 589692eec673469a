// FourBeatGait: the key poses of a slow four-beat crawl, shared by the Crawl
// and Turn sample robots (and by the tests that predict how far they go
// from these same poses). Plain functions of the gait's numbers: no OPEN-R.
//
// Legs in the order r2 (left fore), r3 (left hind), r4 (right fore), r5
// (right hind); joints J1 J2 J3 per leg, radians. The legs swing in the
// order the gait names (Crawl: left hind, left fore, right hind, right
// fore). In each beat one leg
// lifts (knee bent to liftKneeDeg), swings by 4 steps in the air and is put
// down; then all four push back by one step. A step is j1StepDeg of J1 in
// the leg's "forward" sense (towards the head) and j2StepDeg of J2 (away
// from the midline): a leg at phase p steps has J1 p j1StepDeg forward and
// J2 j2BaseDeg + p j2StepDeg, and a push lowers p by one. Each key
// pose is held for keyFrames frames; the joints move between key poses in
// straight lines.
//
// The knee stays bent by stanceKneeDeg while a leg stands, so the lower leg
// leans forward on a fore leg and back on a hind leg at every J1 the stance
// sweeps. Then bending the knee to lift the paw, or straightening it to put
// the paw down, swings the paw up and away from the ground at once; with a
// straight stance knee the lower leg passes through the vertical while the
// knee moves, and the paw, pressed into the ground with half the body's
// weight on it, scuffs forward (or back) by 10 to 20 mm and pushes the body
// the other way.
#ifndef FourBeatGait_h_DEFINED
#define FourBeatGait_h_DEFINED

#include <math.h>

const int GAIT_LEGS = 4;
const int GAIT_JOINTS = 12;
const int GAIT_KEYS_PER_BEAT = 6;  // lift, in the air, swung, down, two pushes
const int GAIT_PUSH_KEYS = 2;
const int GAIT_BEATS = 4;
const int GAIT_KEYS_PER_CYCLE = GAIT_KEYS_PER_BEAT * GAIT_BEATS;

struct FourBeatGait {
    // The swing order; before the first beat the legs stand at -2, -1, 0
    // and 1 steps in that order, so each swings from furthest back.
    int order[GAIT_LEGS];
    double j1StepDeg[GAIT_LEGS];  // J1 per step, in the leg's forward sense
    double j2StepDeg[GAIT_LEGS];  // J2 per step, outward
    double j2BaseDeg;             // J2 at phase 0
    double stanceKneeDeg;
    double liftKneeDeg;
    int keyFrames;    // frames (8 ms) per key pose
    int startFrames;  // frames to ease from all joints zero into key pose 0
};

static inline bool GaitIsFore(int leg) { return leg == 0 || leg == 2; }

// Key pose number key (0, 1, ...): within a beat, 0 lifted, 1 halfway in the
// air, 2 swung, 3 down, 4 and 5 the push.
static inline void GaitKeyPose(const FourBeatGait& g, int key, double* joints)
{
    const int* ORDER = g.order;
    const double DEG = 3.14159265358979323846 / 180.0;
    double phase[GAIT_LEGS];
    for (int k = 0; k < GAIT_LEGS; k++) phase[ORDER[k]] = k - 2.0;
    int beats = key / GAIT_KEYS_PER_BEAT;
    int within = key % GAIT_KEYS_PER_BEAT;
    // Every beat before this one: its leg swung by 4 steps, all pushed back 1.
    // One cycle returns every leg to its phase, so only the beats of this
    // cycle matter.
    for (int b = 0; b < beats % GAIT_BEATS; b++) {
        phase[ORDER[b]] += 4.0;
        for (int leg = 0; leg < GAIT_LEGS; leg++) phase[leg] -= 1.0;
    }
    int swinging = ORDER[beats % GAIT_BEATS];
    int lifted = -1;
    if (within <= 2) lifted = swinging;
    if (within == 1) phase[swinging] += 2.0;
    if (within >= 2) phase[swinging] += 4.0;
    if (within > 3) {
        double pushed = (double)(within - 3) / GAIT_PUSH_KEYS;
        for (int leg = 0; leg < GAIT_LEGS; leg++) phase[leg] -= pushed;
    }
    for (int leg = 0; leg < GAIT_LEGS; leg++) {
        double forward = phase[leg] * g.j1StepDeg[leg] * DEG;
        joints[leg * 3 + 0] = GaitIsFore(leg) ? forward : -forward;
        joints[leg * 3 + 1] = (g.j2BaseDeg + phase[leg] * g.j2StepDeg[leg]) * DEG;
        joints[leg * 3 + 2] = (leg == lifted ? g.liftKneeDeg : g.stanceKneeDeg) * DEG;
    }
}

// The joints at a frame: a straight line from one key pose to the next,
// after easing in from all joints zero.
static inline void GaitTargets(const FourBeatGait& g, int frame, double* joints)
{
    double from[GAIT_JOINTS], to[GAIT_JOINTS];
    if (frame < g.startFrames) {
        GaitKeyPose(g, 0, to);
        double t = (double)frame / g.startFrames;
        for (int j = 0; j < GAIT_JOINTS; j++) joints[j] = to[j] * t;
        return;
    }
    int f = frame - g.startFrames;
    int key = f / g.keyFrames;
    GaitKeyPose(g, key, from);
    GaitKeyPose(g, key + 1, to);
    double t = (double)(f % g.keyFrames) / g.keyFrames;
    for (int j = 0; j < GAIT_JOINTS; j++) joints[j] = from[j] + (to[j] - from[j]) * t;
}

// The frames of one cycle.
static inline int GaitCycleFrames(const FourBeatGait& g) { return GAIT_KEYS_PER_CYCLE * g.keyFrames; }

// The gait mirrored left for right: each leg takes the steps of the leg
// opposite it and swings in its place, so a turn to the left becomes the
// same turn to the right.
static inline FourBeatGait GaitMirror(const FourBeatGait& g)
{
    static const int OPPOSITE[GAIT_LEGS] = {2, 3, 0, 1};
    FourBeatGait m = g;
    for (int k = 0; k < GAIT_LEGS; k++) m.order[k] = OPPOSITE[g.order[k]];
    for (int leg = 0; leg < GAIT_LEGS; leg++) {
        m.j1StepDeg[leg] = g.j1StepDeg[OPPOSITE[leg]];
        m.j2StepDeg[leg] = g.j2StepDeg[OPPOSITE[leg]];
    }
    return m;
}

// A walk that curves: the legs of one side take shorter steps than the
// other's. steer from -1 to 1, positive to the left (counter-clockwise):
// the left legs' steps shrink by that share, negative shrinks the right's.
// steer 0 is the walk itself.
static inline FourBeatGait GaitSteer(const FourBeatGait& walk, double steer)
{
    FourBeatGait s = walk;
    if (steer > 1.0) steer = 1.0;
    if (steer < -1.0) steer = -1.0;
    for (int leg = 0; leg < GAIT_LEGS; leg++) {
        bool left = leg == 0 || leg == 1;
        if (left && steer > 0.0) s.j1StepDeg[leg] *= 1.0 - steer;
        if (!left && steer < 0.0) s.j1StepDeg[leg] *= 1.0 + steer;
    }
    return s;
}

// The walk played backwards: the legs swing back and push forward, fore
// and hind swapped in the swing order (each fore leg swings before the hind
// leg on its side, as each hind leg does before the fore leg going forward).
static inline FourBeatGait GaitBackward(const FourBeatGait& g)
{
    static const int FORE_HIND[GAIT_LEGS] = {1, 0, 3, 2};
    FourBeatGait b = g;
    for (int k = 0; k < GAIT_LEGS; k++) b.order[k] = FORE_HIND[g.order[k]];
    for (int leg = 0; leg < GAIT_LEGS; leg++) b.j1StepDeg[leg] = -g.j1StepDeg[leg];
    return b;
}

#endif
