// OSubject.h: the sending end of a connection between objects.
//
// The handshake, as on the robot: SetData() queues a region for each observer
// (the oldest is dropped past the observer's buffer size); NotifyObservers()
// sends the queue at once to an observer that has asserted ready, deletes it
// for one that has deasserted, and keeps it for one that has not answered yet
// (or was just sent data) until that observer asserts.
#ifndef _OSubject_h_DEFINED
#define _OSubject_h_DEFINED

#include <Types.h>
#include <list>
using std::list;
#include <OPENR/OPENR.h>
#include <OPENR/ObjcommTypes.h>
#include <OPENR/ObjcommMessages.h>
#include <OPENR/OObserverInfo.h>
#include <map>
#include <OPENR/OShmPtr.h>

typedef list<OObserverInfo>::iterator ObserverIterator;
typedef list<OObserverInfo>::const_iterator ObserverConstIterator;

class OSubject {
public:
    OSubject(void);
    ~OSubject();

    OStatus SetReadyEntry(const OServiceEntry& readyEntry);
    const SubjectID& GetID(void) const { return myID_; }
    OStatus SetBufferSize(size_t size);
    size_t GetBufferSize(void) const { return maxBufferSize_; }
    OStatus SetNotifyUnitSize(size_t size);
    size_t GetNotifyUnitSize(void) const { return notifyUnitSize_; }

    OStatus SetData(const OObserverInfo& info, RCRegion* r);
    OStatus SetData(const ObserverID& id, RCRegion* r);
    OStatus SetData(RCRegion* r);
    OStatus SetData(const OObserverInfo& info, const void* buf, size_t size);
    OStatus SetData(const ObserverID& id, const void* buf, size_t size);
    OStatus SetData(const void* buf, size_t size);

    OStatus NotifyObserver(const OObserverInfo& observer);
    OStatus NotifyObserver(const ObserverID& observer);
    OStatus NotifyObservers(void);

    size_t RemainBuffer(const OObserverInfo& observer) const;
    size_t RemainBuffer(const ObserverID& id) const;
    size_t RemainBuffer(void) const;
    OStatus ClearBuffer(const OObserverInfo& info);
    OStatus ClearBuffer(const ObserverID& id);
    OStatus ClearBuffer();

    // Called by the stubs.
    OStatus ControlHandler(const OControlMessage& msg, OStatus status = oSUCCESS);
    OStatus ReadyHandler(const OReadyMessage& msg);
    OStatus ControlHandler(OControlMessage* msg) { return ControlHandler(*msg); }
    OStatus ReadyHandler(OReadyMessage* msg) { return ReadyHandler(*msg); }

    int NumberOfObservers(void) const;
    ObserverConstIterator begin(void) const { return observers_.begin(); }
    ObserverConstIterator end(void) const { return observers_.end(); }
    ObserverConstIterator FindObserver(const ObserverID& id) const { return findObserver(id); }

    int ReadyStatus(const ObserverID& id) const;
    int ReadyStatus(const OObserverInfo& info) const { return info.impl_->ready_flag; }
    int IsAllReady(void) const;
    int IsAnyReady(void) const;
    int IsReady(void) const { return IsAnyReady(); }
    int IsReady(const ObserverID& id) const;
    int IsReady(const OObserverInfo& info) const { return info.impl_->ready_flag > 0; }

protected:
    const SubjectID& SetID(const SubjectID& entry) { return myID_ = entry; }
    ObserverIterator findObserver(const ObserverID& id);
    ObserverConstIterator findObserver(const ObserverID& id) const;
    OStatus SendNotify(_OObserverInfo& info);
    void DropQueue(_OObserverInfo& info);

    SubjectID myID_;
    list<OObserverInfo> observers_;
    size_t maxBufferSize_;
    size_t notifyUnitSize_;

private:
    OSubject(const OSubject&);
    OSubject& operator=(const OSubject&);
};

#endif /* _OSubject_h_DEFINED */
