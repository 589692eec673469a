// OID.h: the Aperios object identifier.
//
// On the robot an OID is the kernel's address of the object. The emulator hands
// out small numbers (0x80000040 and up) cast to a pointer, so that logs print the
// robot's familiar "oid:80000043".
#ifndef _OID_h_DEFINED
#define _OID_h_DEFINED

#include <Types.h>
#include <WellknownOID.h>

#define OID_UNDEF 0xFFFFFFFF

#ifdef __cplusplus
struct structOID {
    void* address;
};

class OID : public structOID {
public:
    OID() { address = (void*)(size_t)OID_UNDEF; }
    OID(void* value) { address = value; }
    void SetAddress(void* value) { address = value; }
    void* GetAddress() const { return address; }
    bool IsValid() const { return address != (void*)(size_t)OID_UNDEF; }
    void MakeInvalid() { address = (void*)(size_t)OID_UNDEF; }
    bool operator==(const OID& o) const { return address == o.address; }
    bool operator!=(const OID& o) const { return address != o.address; }
    bool operator<(const OID& o) const { return address < o.address; }
    bool operator<=(const OID& o) const { return address <= o.address; }
    bool operator>(const OID& o) const { return address > o.address; }
    bool operator>=(const OID& o) const { return address >= o.address; }
    static OID Namer();
    static OID RegistryManager() { return OID((void*)(size_t)OID_REGISTRYMGR); }
    Object* GetObject() { return (Object*)address; }
};
#else
typedef struct structOID {
    void* address;
} structOID;
typedef structOID OID;
#endif

#endif /* _OID_h_DEFINED */
