// WellknownOID.h: object IDs the Aperios kernel reserves.
#ifndef WellknownOID_h_DEFINED
#define WellknownOID_h_DEFINED
#include <R4000/FixedPtr.h>
#define OID_ALL 0x00000000
#define WELKNOWNOID_NUM 1
#define OID_REGISTRYMGR 0x80000000
#endif
