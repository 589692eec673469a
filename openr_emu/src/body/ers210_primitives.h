// ers210_primitives.h: the ERS-210's CPC primitives as read-only data, and
// the record of which of them are open.
//
// The table is the robot's description: every locator of Sony's Model
// Information for ERS-210 (§2.1), its primitive type, its index in
// OSensorFrameVectorData (p.15), the software and mechanical joint limits
// (§2.2.1) and the standard servo gains (§2.3). The virtual body reads it;
// nothing writes it. What changes at run time (which primitives a program has
// opened) lives apart, in PrimitiveRegistry.
#pragma once

#include <OPENR/OPENR.h>
#include <Types.h>

#include <cstddef>
#include <mutex>
#include <vector>

namespace openr {
namespace body {

// OSensorFrameVectorData on the ERS-210 carries 31 elements (Model
// Information p.15); ears, LEDs, camera, mic and speaker are not among them.
const int ERS210_NUM_SENSOR_FRAMES = 31;

// The angles one joint may take, in microradians. The software limits are
// what OVirtualRobotComm clamps commands to; the mechanical stops lie 3
// degrees beyond each of them on every ERS-210 joint (§2.2.1). The leg J2
// minima that depend on J1 (§2.2.2) and the head's tilt/pan-dependent roll
// and mouth zones (§2.2.3) are not part of this single-joint range.
struct JointLimits {
    slongword min;
    slongword max;
    slongword mechanical_min;
    slongword mechanical_max;
};

// The standard servo gains of a Joint2 primitive, as OPENR::SetJointGain
// takes them. The shifts are fixed by the hardware (§2.3: "PSHIFT, ISHIFT,
// DSHIFT are fixed values").
struct JointGains {
    word p;
    word i;
    word d;
    word p_shift;
    word i_shift;
    word d_shift;
};

// One CPC primitive of the ERS-210.
struct PrimitiveSpec {
    const char* locator;  // exactly as OPENR::OpenPrimitive takes it
    OPrimitiveType type;  // oprimitiveJOINT2, oprimitiveSENSOR, ...
    const char* part;     // the Model Information's name for it
    int sensor_index;     // index in OSensorFrameVectorData, -1 if not sensed
    bool has_limits;      // Joint2 primitives only (the ears' Joint3 has two states)
    JointLimits limits;   // microradians; zero unless has_limits
    bool has_gains;       // Joint2 primitives only
    JointGains gains;     // zero unless has_gains
};

// A read-only view of a primitive table, usable in range-for.
struct PrimitiveTable {
    const PrimitiveSpec* entries;
    size_t size;

    const PrimitiveSpec* begin() const { return entries; }
    const PrimitiveSpec* end() const { return entries + size; }
    const PrimitiveSpec& operator[](size_t index) const { return entries[index]; }
};

// Every primitive of the ERS-210, in the order of Model Information §2.1.
PrimitiveTable Ers210Primitives();

// The index in table of the primitive whose locator is exactly locator, or
// -1. Locators are matched byte for byte, as Sony's are case-sensitive.
int FindPrimitive(const PrimitiveTable& table, const char* locator);

// The primitive ID of table entry index: index + 1, so that an ID is a small
// stable number, equal for every object that opens the same locator, and
// zero-filled memory never names a primitive.
OPrimitiveID PrimitiveIDOfIndex(size_t index);

// The table index an ID names, or -1 when it names no entry of table.
int IndexOfPrimitiveID(const PrimitiveTable& table, OPrimitiveID id);

// Which primitives of a table are open. Several objects may open the same
// primitive (a sensor observer and a motion object both open the joints), so
// each open is counted and a primitive stays open until every open has been
// closed. Safe to use from several threads.
class PrimitiveRegistry {
public:
    explicit PrimitiveRegistry(PrimitiveTable table);

    const PrimitiveTable& Table() const { return m_table; }

    // Opens the primitive at locator and returns its ID, or
    // oprimitiveID_UNDEF when the table has no such locator.
    OPrimitiveID Open(const char* locator);
    // Closes one open of id; false when id is unknown or not open.
    bool Close(OPrimitiveID id);
    bool IsOpen(OPrimitiveID id) const;

private:
    PrimitiveTable m_table;
    mutable std::mutex m_mutex;
    std::vector<int> m_open_counts;
};

}  // namespace body
}  // namespace openr
