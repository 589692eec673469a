#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/core_macro.h>
#include <MCOOP.h>
#include "Hello.h"

Hello::Hello() {}

OStatus Hello::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    OSYSDEBUG(("Hello::DoInit()\n"));
    return oSUCCESS;
}

OStatus Hello::DoStart(const OSystemEvent& event)
{
    char design[orobotdesignNAME_MAX + 1];
    if (OPENR::GetRobotDesign(design) != oSUCCESS) strcpy(design, "unknown robot");
    OSYSPRINT(("Hello from an emulated %s!\n", design));
    return oSUCCESS;
}

OStatus Hello::DoStop(const OSystemEvent& event)
{
    SystemTime now;
    GetSystemTime(&now);
    OSYSLOG1((osyslogINFO, "Goodbye after %u.%06u s", now.seconds, now.useconds));
    return oSUCCESS;
}

OStatus Hello::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}
