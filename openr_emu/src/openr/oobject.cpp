// OObject and OSystemEvent.
#include <MCOOP.h>
#include <OPENR/OObject.h>
#include <OPENR/OPENRMessages.h>
#include <OPENR/OSyslog.h>

#include "aperios/kernel.h"

OSystemEvent::OSystemEvent(OReason reason, void* param, size_t paramSize)
    : reason_(reason), param_(param), paramSize_(paramSize) {}
OSystemEvent::~OSystemEvent() {}
OReason OSystemEvent::Reason() const { return reason_; }
const void* OSystemEvent::Param() const { return param_; }
size_t OSystemEvent::ParamSize() const { return paramSize_; }

// The object's OID is known while its global constructors run: the loader
// makes the object current before it opens it.
OObject::OObject() { WhoAmI(&myOID_); }
OObject::~OObject() {}

namespace {

// The hook's status goes back to the system (the runner's Call).
void ReportStatus(OStatus status) {
    OStatusMessage reply(status);
    Reply(&reply, sizeof(reply));
}

}  // namespace

void OObject::Init(const OSystemEvent& event) { ReportStatus(DoInit(event)); }
void OObject::Start(const OSystemEvent& event) { ReportStatus(DoStart(event)); }
void OObject::Stop(const OSystemEvent& event) { ReportStatus(DoStop(event)); }
void OObject::Destroy(const OSystemEvent& event) { ReportStatus(DoDestroy(event)); }

OStatus OObject::DoInit(const OSystemEvent&) { return oSUCCESS; }
OStatus OObject::DoStart(const OSystemEvent&) { return oSUCCESS; }
OStatus OObject::DoStop(const OSystemEvent&) { return oSUCCESS; }
OStatus OObject::DoDestroy(const OSystemEvent&) { return oSUCCESS; }

OStatus OObject::RegisterServiceEntry(const OServiceEntry& entry, const char* name) {
    aperios::Kernel* k = aperios::ActiveKernel();
    if (k == NULL) return oFAIL;
    if (name == NULL) return oINVALID_ARG;
    OStatus status = k->RegisterService(name, entry);
    if (status == oALREADY_EXIST) {
        osyslog(osyslogERROR, "RegisterServiceEntry: service %s is already registered", name);
    }
    return status;
}
