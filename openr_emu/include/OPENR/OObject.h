// OObject.h: the base class of every OPEN-R object.
//
// The system calls Init, Start, Stop and Destroy (through the object's stub);
// they call the Do... hooks the object overrides and report their status.
#ifndef _OObject_h_DEFINED
#define _OObject_h_DEFINED

#include <OPENR/OPENR.h>
#include <OPENR/OPENREvent.h>

class OObject {
public:
    OObject();
    virtual ~OObject();

    void Init(const OSystemEvent& event);
    void Start(const OSystemEvent& event);
    void Stop(const OSystemEvent& event);
    void Destroy(const OSystemEvent& event);

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

protected:
    OID myOID_;
    OStatus RegisterServiceEntry(const OServiceEntry& entry, const char* name);

private:
    OObject(const OObject&);
    OObject& operator=(const OObject&);
};

#endif /* _OObject_h_DEFINED */
