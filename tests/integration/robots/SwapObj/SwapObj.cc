#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>
#include <string.h>
#include "SwapObj.h"

SwapObj::SwapObj() {}

OStatus SwapObj::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    return oSUCCESS;
}

OStatus SwapObj::DoStart(const OSystemEvent& event)
{
    // As Tekkotsu's MMCombo tells MainObj from MotoObj: by comparing stubgen's objectName.
    if (strcmp(objectName, "SwapTwo") == 0) {
        OSYSPRINT(("Renamed: the SwapTwo part runs\n"));
    } else {
        OSYSPRINT(("Renamed: running as %s\n", objectName));
    }
    return oSUCCESS;
}

OStatus SwapObj::DoStop(const OSystemEvent& event)
{
    return oSUCCESS;
}

OStatus SwapObj::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}
