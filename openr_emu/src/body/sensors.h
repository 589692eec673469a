// What the ERS-210's sensors read, one OSensorValue per primitive, as the
// sensor frames and OPENR::GetSensorValue deliver them.
//
// Joints read their servo (measured angle, commanded angle, drive). The
// body does not move yet, so the rest reads a robot standing level on an
// empty floor: the accelerometers the reaction to gravity (a3, z up, +1 g;
// a1 and a2 zero), the PSD its far end (nothing in range), 25 °C on the
// thermometer, and every touch sensor, switch and paw open.
#pragma once

#include <OPENR/ODataFormats.h>

#include "ers210_primitives.h"

namespace openr {
namespace body {

// Standard gravity in µm/s², the accelerometers' unit.
const slongword GRAVITY_UM_S2 = 9806650;
const slongword PSD_FAR_UM = 900000;
const slongword ROOM_TEMPERATURE = 25000000;  // µ°C

// The data type a sensor frame gives for this primitive.
ODataType SensorDataType(const PrimitiveSpec& spec);

// Reads primitive id now; its joint value if it is a joint (OJointValue has
// OSensorValue's size and is cast from it, as Sony's samples do).
void ReadSensor(const PrimitiveSpec& spec, OPrimitiveID id, OSensorValue* value);

}  // namespace body
}  // namespace openr
