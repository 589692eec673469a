// Sensor readings.
#include "sensors.h"

#include <cstring>

#include "joints.h"

namespace openr {
namespace body {

namespace {

// The sensor's short name, the text after the locator's last ':' (f1, s4, a3 ...).
const char* ShortName(const PrimitiveSpec& spec) {
    const char* colon = std::strrchr(spec.locator, ':');
    return colon != nullptr ? colon + 1 : spec.locator;
}

}  // namespace

ODataType SensorDataType(const PrimitiveSpec& spec) {
    if (spec.type == oprimitiveJOINT2) return odataJOINT_VALUE;
    const char* name = ShortName(spec);
    switch (name[0]) {
        case 'a':
            return odataACCELERATION;
        case 'f':
            return odataFORCE;
        case 'p':
            return odataLENGTH;
        case 't':
            return odataTEMPERATURE;
        default:
            return odataSWITCH;  // s1 back, s4 paws, s5 chin
    }
}

void ReadSensor(const PrimitiveSpec& spec, OPrimitiveID id, OSensorValue* value) {
    std::memset(value, 0, sizeof(*value));
    if (spec.type == oprimitiveJOINT2) {
        ProcessJoints().Value(id, reinterpret_cast<OJointValue*>(value));
        return;
    }
    const char* name = ShortName(spec);
    if (std::strcmp(name, "a3") == 0) value->value = GRAVITY_UM_S2;
    if (name[0] == 'p') value->value = PSD_FAR_UM;
    if (name[0] == 't') value->value = ROOM_TEMPERATURE;
}

}  // namespace body
}  // namespace openr
