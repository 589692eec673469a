#include <OPENR/OSyslog.h>
#include "HandStub.h"

OStatus HandStub::DoStart(const OSystemEvent& event)
{
    OSYSPRINT(("HandStub: started through a hand-written entry table\n"));
    return oSUCCESS;
}

OStatus HandStub::DoStop(const OSystemEvent& event)
{
    OSYSLOG1((osyslogERROR, "HandStub: stopped"));
    return oSUCCESS;
}
