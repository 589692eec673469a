// SystemResource.h: kernel resource names for Get/SetResourceValue.
#ifndef _SystemResource_h_DEFINED
#define _SystemResource_h_DEFINED
#include <Types.h>
typedef longword sResource;
#ifdef __cplusplus
const longword SystemCommonResourceBase = 0;
const sResource rUNDEF = SystemCommonResourceBase + 0;
const longword SystemResourceBase = 10;
const sResource rMAXMESSAGESIZE = SystemResourceBase + 0;
const sResource rMAXQUEUESIZE = SystemResourceBase + 1;
const sResource rMAXEVENT = SystemResourceBase + 2;
const sResource rMAXENTRIES = SystemResourceBase + 3;
const sResource rMAXSWITCHNUMOFS = SystemResourceBase + 4;
const longword NumberOfResource = SystemResourceBase + 4 + 256;
#define rMAXSWITCHNUM(x) (rMAXSWITCHNUMOFS + x)
#endif
#endif
