// TID.h: a reply-box (mailer) identifier. Reply boxes are not emulated.
#ifndef _TID_h_DEFINED
#define _TID_h_DEFINED

#include <OID.h>
#include <Types.h>

#define TID_UNDEF 0

#ifdef __cplusplus
class TID {
protected:
    OID mailer;
    longword value;

public:
    TID() : value(TID_UNDEF) {}
    bool IsValid() const { return value != TID_UNDEF; }
    void MakeInvalid() { value = TID_UNDEF; }
    OID GetMailer() { return mailer; }
    longword GetValue() { return value; }
    bool operator==(const TID& t) const { return mailer == t.mailer && value == t.value; }
    bool operator!=(const TID& t) const { return !(*this == t); }
};
#else
typedef struct {
    structOID mailer;
    longword value;
} TID;
#endif
// Sony's name for the record; TID is its typedef there.
typedef TID BaseTID;

#endif
