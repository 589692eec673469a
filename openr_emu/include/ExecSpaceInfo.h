// ExecSpaceInfo.h: one execution space (the kernel's home of an object), as
// AnalyzerGetContentsOfExecSpace describes it. Sony's members and order.
//
// Sony sizes the name with the registry's NAME_MAX (80, RegistryTypes.h); the figure is
// written here, since after <limits.h> NAME_MAX is the host's 255 (RegistryTypes.h).
#ifndef _ExecSpaceInfo_h_DEFINED
#define _ExecSpaceInfo_h_DEFINED

#include <Types.h>
#include <OID.h>
#include <RegistryTypes.h>
#include <string.h>

struct ExecSpaceInfo {
    // The metaspace an execution space runs under.
    enum MetaSpaceType { mCOOP = 0, mDrive, mAV, mCore, mSystem, mClass };

    ExecSpaceID execSpace;
    OID object;
    char name[80];  // NUL-terminated when shorter than 80
    MetaSpaceType metaSpaceType;

    ExecSpaceInfo() : execSpace(0) {}
    ExecSpaceInfo(ExecSpaceID id, OID oid, char* n) : execSpace(id), object(oid) {
        strncpy(name, n, sizeof name);
    }
};

#endif  // _ExecSpaceInfo_h_DEFINED
