// MCOOPTypes.h: types of the mCOOP metaspace API.
#ifndef _MCOOPTypes_h_DEFINED
#define _MCOOPTypes_h_DEFINED
#include <TID.h>
typedef TID RID;
#endif
