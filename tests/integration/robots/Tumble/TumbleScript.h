// The Tumble test robot's script: stand, swing every leg far back so that
// all four paws are behind the centre of mass (the body falls), stand up,
// and fall again, each in a second of straight-line joint motion.
#ifndef TumbleScript_h_DEFINED
#define TumbleScript_h_DEFINED

const int TUMBLE_JOINTS = 12;

struct TumbleKey {
    int frame;       // 8 ms frames from the start
    double fore[3];  // J1 J2 J3, degrees, both fore legs
    double hind[3];  // both hind legs
};

static const TumbleKey TUMBLE_SCRIPT[] = {
    {0, {0, 0, 0}, {0, 0, 0}},      // power on
    {125, {0, 0, 0}, {0, 0, 0}},    // standing to 1 s
    {250, {-80, 0, 0}, {60, 0, 0}}, // all paws back by 2 s: down
    {375, {-80, 0, 0}, {60, 0, 0}}, // held to 3 s
    {500, {0, 0, 0}, {0, 0, 0}},    // up again by 4 s
    {625, {0, 0, 0}, {0, 0, 0}},    // held to 5 s
    {750, {-80, 0, 0}, {60, 0, 0}}, // and down again by 6 s
};
const int TUMBLE_KEYS = sizeof(TUMBLE_SCRIPT) / sizeof(TUMBLE_SCRIPT[0]);

// The joints at a frame (radians, J1 J2 J3 per leg in the order r2 left
// fore, r3 left hind, r4 right fore, r5 right hind).
static inline void TumbleTargets(int frame, double* joints)
{
    const double DEG = 3.14159265358979323846 / 180.0;
    int k = 0;
    while (k + 1 < TUMBLE_KEYS && TUMBLE_SCRIPT[k + 1].frame <= frame) k++;
    const TumbleKey& a = TUMBLE_SCRIPT[k];
    const TumbleKey& b = TUMBLE_SCRIPT[k + 1 < TUMBLE_KEYS ? k + 1 : k];
    double t = b.frame > a.frame ? (double)(frame - a.frame) / (b.frame - a.frame) : 0.0;
    if (t > 1.0) t = 1.0;
    for (int leg = 0; leg < 4; leg++) {
        bool fore = leg == 0 || leg == 2;
        const double* from = fore ? a.fore : a.hind;
        const double* to = fore ? b.fore : b.hind;
        for (int j = 0; j < 3; j++) joints[leg * 3 + j] = (from[j] + (to[j] - from[j]) * t) * DEG;
    }
}

#endif
