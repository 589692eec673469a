// MWInformationTypes.h: identifiers of the Level1 middleware-information API.
#ifndef _OPENR_MWInformationTypes_h_DEFINED_
#define _OPENR_MWInformationTypes_h_DEFINED_

#include <Types.h>

typedef longword MWIID;
const MWIID mwiidINVALID = 0xFFFFFFFF;

typedef byte SensorType;       // kind of sensor: camera, microphone, PSD, ...
typedef byte AttachedParts;    // where it is attached: head, leg, body, ...
typedef byte AttachedPosition; // which one of those parts: 1, 2, 3, ...

#endif /* _OPENR_MWInformationTypes_h_DEFINED_ */
