// EventID.h: the handle of a kernel event (SetTimeEvent, CancelEvent).
#ifndef _EventID_h_DEFINED
#define _EventID_h_DEFINED

#include <Types.h>

#define EventID_UNDEF 0x0

#ifdef __cplusplus
class EventID {
private:
    longword value;

public:
    EventID() : value(EventID_UNDEF) {}
    EventID(longword v) : value(v) {}
    bool IsValid() const { return value != EventID_UNDEF; }
    void MakeInvalid() { value = EventID_UNDEF; }
    bool operator==(const EventID& e) const { return value == e.value; }
    bool operator!=(const EventID& e) const { return value != e.value; }
    void SetValue(longword v) { value = v; }
    longword GetValue() { return value; }
    longword GetValue() const { return value; }
};
#else
typedef struct {
    longword value;
} EventID;
#endif

#endif
