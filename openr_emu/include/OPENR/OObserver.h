// OObserver.h: the receiving end of a connection between objects.
//
// An observer is connected to its subjects by the system (CONNECT.CFG), asserts
// ready when it can take data, and after each notify asserts again; asserting
// hands the regions of the last notify back to their subject.
#ifndef _OObserver_h_DEFINED
#define _OObserver_h_DEFINED

#include <iostream>
using std::cout;
using std::endl;
#include <list>
#include <vector>
using std::list;
#include <Types.h>
#include <OPENR/OPENR.h>
#include <OPENR/ObjcommTypes.h>
#include <OPENR/ObjcommMessages.h>
#include <OPENR/ObjcommEvent.h>
#include <OPENR/OSubjectInfo.h>
#include <OPENR/DataManager.h>
#include <OPENR/MemoryMapAgent.h>

typedef list<OSubjectInfo>::iterator SubjectIterator;
typedef list<OSubjectInfo>::const_iterator SubjectConstIterator;

class OObserver {
public:
    OObserver(void);
    virtual ~OObserver();

    OStatus SetNotifyEntry(const OServiceEntry& entry);
    void SetSkip(size_t d) {
        d_skip_ = d;
        d_min_ = 1;
        d_max_ = 1;
    }
    void SetBufCtrlParam(size_t skip, size_t min, size_t max) {
        d_skip_ = skip;
        d_min_ = min;
        d_max_ = max;
    }

    // Called by the stubs.
    OStatus ConnectHandler(const OConnectMessage& msg, OStatus s = oSUCCESS);
    OStatus NotifyHandler(const ONotifyMessage& msg, ONotifyEvent* pEvent);
    OStatus ConnectHandler(OConnectMessage* msg) { return ConnectHandler(*msg); }
    OStatus NotifyHandler(ONotifyMessage* msg, ONotifyEvent* pEvent) {
        return NotifyHandler(*msg, pEvent);
    }

    OStatus AssertReady(void) { return SendReadyAll(objcommCMD_ASSERT_READY); }
    OStatus DeassertReady(void) { return SendReadyAll(objcommCMD_DEASSERT_READY); }
    OStatus AssertReady(const SubjectID& id) { return SendReady(objcommCMD_ASSERT_READY, id); }
    OStatus DeassertReady(const SubjectID& id) { return SendReady(objcommCMD_DEASSERT_READY, id); }
    OStatus AssertReady(const OSubjectInfo& info) {
        return SendReady(objcommCMD_ASSERT_READY, info.GetSubjectID());
    }
    OStatus DeassertReady(const OSubjectInfo& info) {
        return SendReady(objcommCMD_DEASSERT_READY, info.GetSubjectID());
    }

    SubjectConstIterator begin(void) const { return subjects_.begin(); }
    SubjectConstIterator end(void) const { return subjects_.end(); }
    SubjectID FindSender(RCRegion* region) const;
    int NumberOfSubjects(void) const;
    const ObserverID& GetObserverID(void) const { return myID_; }
    const ObserverID& GetID(void) const { return myID_; }

protected:
    // The regions of the last notify from one subject, held until the
    // observer asserts or deasserts to it.
    struct HeldData {
        SubjectID subject;
        std::vector<RCRegion*> regions;
    };

    void SetObserverID(const ObserverID& entry) { myID_ = entry; }
    OStatus SendReadyAll(int cmd);
    OStatus SendReady(int cmd, const SubjectID& subject);
    HeldData& HeldFor(const SubjectID& subject);

    ObserverID myID_;
    size_t d_skip_;
    size_t d_min_;
    size_t d_max_;
    list<OSubjectInfo> subjects_;
    list<HeldData> held_;

private:
    OObserver(const OObserver&);
    OObserver& operator=(const OObserver&);
};

#endif /* _OObserver_h_DEFINED */
