// What the ERS-210's sensors read, one OSensorValue per primitive, as the
// sensor frames and OPENR::GetSensorValue deliver them.
//
// Joints read their servo (measured angle, commanded angle, drive). The
// accelerometers read the floor's push along the ground's normal as the
// body's stance tilts it (a3 up, a1 forward, a2 right; +1 g on a3 standing
// level), and a paw switch is closed while its paw is in contact
// (body_state.h). The PSD reads the distance along the camera's axis to
// the embedded field's floor or walls (psd.h). The head, chin and back
// sensors read pressed while a scheduled press holds them (touch.h), open
// otherwise; the thermometer reads 25 °C.
#pragma once

#include <OPENR/ODataFormats.h>

#include "ers210_primitives.h"

namespace openr {
namespace body {

// Standard gravity in µm/s², the accelerometers' unit.
const slongword GRAVITY_UM_S2 = 9806650;
const slongword ROOM_TEMPERATURE = 25000000;  // µ°C

// The data type a sensor frame gives for this primitive.
ODataType SensorDataType(const PrimitiveSpec& spec);

// Reads primitive id now; its joint value if it is a joint (OJointValue has
// OSensorValue's size and is cast from it, as Sony's samples do).
void ReadSensor(const PrimitiveSpec& spec, OPrimitiveID id, OSensorValue* value);

}  // namespace body
}  // namespace openr
