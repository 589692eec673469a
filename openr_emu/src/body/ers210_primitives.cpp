// ers210_primitives.cpp: the ERS-210 primitive table (Sony's Model
// Information for ERS-210, chapters 2-4) and the open-primitive registry.
#include "ers210_primitives.h"

#include <cstring>

namespace openr {
namespace body {
namespace {

// Degrees to microradians, truncated toward zero the way the SDK's
// oradians() (OUnits.h) does it, so a program that clamps its own commands
// with oradians(117) lands on exactly the limit stored here.
constexpr slongword Urad(double deg) {
    return (slongword)(3.14159265358979323846 * deg / 180.0 * 1000000.0);
}

// The shifts every ERS-210 joint uses (§2.3).
constexpr word P_SHIFT = 0x0E;
constexpr word I_SHIFT = 0x02;
constexpr word D_SHIFT = 0x0F;

// Any primitive but a Joint2: no joint range, no gains.
constexpr PrimitiveSpec Other(const char* locator, OPrimitiveType type, const char* part,
                              int sensor_index) {
    PrimitiveSpec spec{};
    spec.locator = locator;
    spec.type = type;
    spec.part = part;
    spec.sensor_index = sensor_index;
    return spec;
}

// A Joint2 primitive: software limits min..max and mechanical stops
// mech_min..mech_max in degrees (§2.2.1), standard gains p, i, d (§2.3).
constexpr PrimitiveSpec Joint2(const char* locator, const char* part, int sensor_index, double min,
                               double max, double mech_min, double mech_max, word p, word i,
                               word d) {
    PrimitiveSpec spec = Other(locator, oprimitiveJOINT2, part, sensor_index);
    spec.has_limits = true;
    spec.limits = JointLimits{Urad(min), Urad(max), Urad(mech_min), Urad(mech_max)};
    spec.has_gains = true;
    spec.gains = JointGains{p, i, d, P_SHIFT, I_SHIFT, D_SHIFT};
    return spec;
}

// Model Information §2.1 in its order; sensor indices from p.15.
//
// Quirk: the manual prints the tail LEDs as "RPM:/r6/l1-LED2:l1" and
// "RPM:/r6/l2-LED2:l2". Every other locator, and the programs written for the
// robot (Tekkotsu's ERS210Info.h among them), use "PRM:", so the table does
// too; the misprinted form is not a locator.
constexpr PrimitiveSpec ERS210_PRIMITIVES[] = {
    // Head
    Joint2("PRM:/r1/c1-Joint2:j1", "Neck tilt", 0, -82, 43, -85, 46, 0x0A, 0x08, 0x0C),
    Joint2("PRM:/r1/c1/c2-Joint2:j2", "Neck pan", 1, -89.6, 89.6, -92.6, 92.6, 0x0D, 0x08, 0x0B),
    Joint2("PRM:/r1/c1/c2/c3-Joint2:j3", "Neck roll", 2, -29, 29, -32, 32, 0x0A, 0x08, 0x0C),
    Joint2("PRM:/r1/c1/c2/c3/c4-Joint2:j4", "Mouth", 6, -47, -3, -50, 0, 0x0E, 0x08, 0x10),
    Other("PRM:/r1/c1/c2/c3/f1-Sensor:f1", oprimitiveSENSOR, "Head sensor (back)", 3),
    Other("PRM:/r1/c1/c2/c3/f2-Sensor:f2", oprimitiveSENSOR, "Head sensor (front)", 4),
    Other("PRM:/r1/c1/c2/c3/c4/s5-Sensor:s5", oprimitiveSENSOR, "Chin switch", 7),
    Other("PRM:/r1/c1/c2/c3/p1-Sensor:p1", oprimitiveSENSOR, "PSD (distance sensor)", 5),
    Other("PRM:/r1/c1/c2/c3/m1-Mic:M1", oprimitiveMIC, "Microphone", -1),
    Other("PRM:/r1/c1/c2/c3/s1-Speaker:S1", oprimitiveSPEAKER, "Speaker", -1),
    Other("PRM:/r1/c1/c2/c3/i1-FbkImageSensor:F1", oprimitiveFBKIMAGESENSOR, "Color camera", -1),
    Other("PRM:/r1/c1/c2/c3/e1-Joint3:j5", oprimitiveJOINT3, "Left ear", -1),
    Other("PRM:/r1/c1/c2/c3/e2-Joint3:j6", oprimitiveJOINT3, "Right ear", -1),
    Other("PRM:/r1/c1/c2/c3/l1-LED2:l1", oprimitiveLED2, "Eye light (lower left)", -1),
    Other("PRM:/r1/c1/c2/c3/l2-LED2:l2", oprimitiveLED2, "Eye light (middle left)", -1),
    Other("PRM:/r1/c1/c2/c3/l3-LED2:l3", oprimitiveLED2, "Eye light (upper left)", -1),
    Other("PRM:/r1/c1/c2/c3/l4-LED2:l4", oprimitiveLED2, "Eye light (lower right)", -1),
    Other("PRM:/r1/c1/c2/c3/l5-LED2:l5", oprimitiveLED2, "Eye light (middle right)", -1),
    Other("PRM:/r1/c1/c2/c3/l6-LED2:l6", oprimitiveLED2, "Eye light (upper right)", -1),
    Other("PRM:/r1/c1/c2/c3/l7-LED2:l7", oprimitiveLED2, "Mode indicator", -1),
    // Left fore leg
    Joint2("PRM:/r2/c1-Joint2:j1", "Left fore leg J1", 8, -117, 117, -120, 120, 0x16, 0x04, 0x08),
    Joint2("PRM:/r2/c1/c2-Joint2:j2", "Left fore leg J2", 9, -11, 89, -14, 92, 0x14, 0x04, 0x06),
    Joint2("PRM:/r2/c1/c2/c3-Joint2:j3", "Left fore leg J3", 10, -27, 147, -30, 150, 0x23, 0x04,
           0x05),
    Other("PRM:/r2/c1/c2/c3/c4-Sensor:s4", oprimitiveSENSOR, "Left fore paw sensor", 11),
    // Left hind leg
    Joint2("PRM:/r3/c1-Joint2:j1", "Left hind leg J1", 12, -117, 117, -120, 120, 0x16, 0x04, 0x08),
    Joint2("PRM:/r3/c1/c2-Joint2:j2", "Left hind leg J2", 13, -11, 89, -14, 92, 0x14, 0x04, 0x06),
    Joint2("PRM:/r3/c1/c2/c3-Joint2:j3", "Left hind leg J3", 14, -27, 147, -30, 150, 0x23, 0x04,
           0x05),
    Other("PRM:/r3/c1/c2/c3/c4-Sensor:s4", oprimitiveSENSOR, "Left hind paw sensor", 15),
    // Right fore leg
    Joint2("PRM:/r4/c1-Joint2:j1", "Right fore leg J1", 16, -117, 117, -120, 120, 0x16, 0x04, 0x08),
    Joint2("PRM:/r4/c1/c2-Joint2:j2", "Right fore leg J2", 17, -11, 89, -14, 92, 0x14, 0x04, 0x06),
    Joint2("PRM:/r4/c1/c2/c3-Joint2:j3", "Right fore leg J3", 18, -27, 147, -30, 150, 0x23, 0x04,
           0x05),
    Other("PRM:/r4/c1/c2/c3/c4-Sensor:s4", oprimitiveSENSOR, "Right fore paw sensor", 19),
    // Right hind leg
    Joint2("PRM:/r5/c1-Joint2:j1", "Right hind leg J1", 20, -117, 117, -120, 120, 0x16, 0x04, 0x08),
    Joint2("PRM:/r5/c1/c2-Joint2:j2", "Right hind leg J2", 21, -11, 89, -14, 92, 0x14, 0x04, 0x06),
    Joint2("PRM:/r5/c1/c2/c3-Joint2:j3", "Right hind leg J3", 22, -27, 147, -30, 150, 0x23, 0x04,
           0x05),
    Other("PRM:/r5/c1/c2/c3/c4-Sensor:s4", oprimitiveSENSOR, "Right hind paw sensor", 23),
    // Tail
    Joint2("PRM:/r6/c1-Joint2:j1", "Tail pan", 24, -22, 22, -25, 25, 0x0A, 0x00, 0x18),
    Joint2("PRM:/r6/c2-Joint2:j2", "Tail tilt", 25, -22, 22, -25, 25, 0x07, 0x00, 0x11),
    Other("PRM:/r6/l1-LED2:l1", oprimitiveLED2, "Tail light (blue)", -1),
    Other("PRM:/r6/l2-LED2:l2", oprimitiveLED2, "Tail light (orange)", -1),
    Other("PRM:/r6/t1-Sensor:t1", oprimitiveSENSOR, "Thermo sensor", 26),
    Other("PRM:/r6/s1-Sensor:s1", oprimitiveSENSOR, "Back sensor", 27),
    // Acceleration sensor
    Other("PRM:/a1-Sensor:a1", oprimitiveSENSOR, "Acceleration y (front positive)", 28),
    Other("PRM:/a2-Sensor:a2", oprimitiveSENSOR, "Acceleration x (right positive)", 29),
    Other("PRM:/a3-Sensor:a3", oprimitiveSENSOR, "Acceleration z (up positive)", 30),
};

constexpr size_t ERS210_NUM_PRIMITIVES = sizeof(ERS210_PRIMITIVES) / sizeof(ERS210_PRIMITIVES[0]);

}  // namespace

PrimitiveTable Ers210Primitives() {
    return PrimitiveTable{ERS210_PRIMITIVES, ERS210_NUM_PRIMITIVES};
}

int FindPrimitive(const PrimitiveTable& table, const char* locator) {
    if (locator == NULL) return -1;
    for (size_t n = 0; n < table.size; ++n) {
        if (std::strcmp(table[n].locator, locator) == 0) return (int)n;
    }
    return -1;
}

OPrimitiveID PrimitiveIDOfIndex(size_t index) { return (OPrimitiveID)(index + 1); }

int IndexOfPrimitiveID(const PrimitiveTable& table, OPrimitiveID id) {
    if (id == 0 || id == oprimitiveID_UNDEF || id > table.size) return -1;
    return (int)(id - 1);
}

PrimitiveRegistry::PrimitiveRegistry(PrimitiveTable table)
    : m_table(table), m_open_counts(table.size, 0) {}

OPrimitiveID PrimitiveRegistry::Open(const char* locator) {
    const int index = FindPrimitive(m_table, locator);
    if (index < 0) return oprimitiveID_UNDEF;
    std::lock_guard<std::mutex> lock(m_mutex);
    ++m_open_counts[index];
    return PrimitiveIDOfIndex((size_t)index);
}

bool PrimitiveRegistry::Close(OPrimitiveID id) {
    const int index = IndexOfPrimitiveID(m_table, id);
    if (index < 0) return false;
    std::lock_guard<std::mutex> lock(m_mutex);
    if (m_open_counts[index] == 0) return false;
    --m_open_counts[index];
    return true;
}

bool PrimitiveRegistry::IsOpen(OPrimitiveID id) const {
    const int index = IndexOfPrimitiveID(m_table, id);
    if (index < 0) return false;
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_open_counts[index] > 0;
}

}  // namespace body
}  // namespace openr
