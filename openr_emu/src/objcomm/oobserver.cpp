// OObserver: connecting to subjects, receiving notifies, asserting ready.
#include <MCOOP.h>
#include <OPENR/OObserver.h>
#include <OPENR/OSyslog.h>

OObserver::OObserver(void) : myID_(), d_skip_(0), d_min_(1), d_max_(1) {}

OObserver::~OObserver() {
    for (list<HeldData>::iterator it = held_.begin(); it != held_.end(); ++it) {
        for (size_t i = 0; i < it->regions.size(); ++i) it->regions[i]->RemoveReference();
    }
}

OStatus OObserver::SetNotifyEntry(const OServiceEntry& entry) {
    myID_ = entry;
    return oSUCCESS;
}

// The system sends CONNECT with the subject's control entry; the observer
// asks the subject to add it, and keeps the subject's ID from the reply.
OStatus OObserver::ConnectHandler(const OConnectMessage& msg, OStatus s) {
    if (s != oSUCCESS) return s;
    if (msg.command != oconnectcmdCONNECT) {
        OControlMessage ctrl(objcommCMD_REMOVEOBSERVER_V22, myID_, d_skip_, d_min_, d_max_,
                             msg.subName);
        OControlReplyMessage reply;
        Call(msg.entry.oid, msg.entry.selector, &ctrl, sizeof(ctrl), &reply, sizeof(reply));
        for (SubjectIterator it = subjects_.begin(); it != subjects_.end(); ++it) {
            if (it->GetSubjectID() == reply.subjectID) {
                subjects_.erase(it);
                break;
            }
        }
        return oSUCCESS;
    }
    OControlMessage ctrl(objcommCMD_ADDOBSERVER_V22, myID_, d_skip_, d_min_, d_max_, msg.subName);
    OControlReplyMessage reply;
    sError e = Call(msg.entry.oid, msg.entry.selector, &ctrl, sizeof(ctrl), &reply, sizeof(reply));
    if (e != sSUCCESS || reply.status != oSUCCESS) {
        OSYSLOG1((osyslogERROR, "OObserver: subject refused connection (%s)", msg.subName));
        return oFAIL;
    }
    subjects_.push_back(OSubjectInfo(reply.subjectID, objcommVERSION22));
    return oSUCCESS;
}

OObserver::HeldData& OObserver::HeldFor(const SubjectID& subject) {
    for (list<HeldData>::iterator it = held_.begin(); it != held_.end(); ++it) {
        if (it->subject == subject) return *it;
    }
    held_.push_back(HeldData());
    held_.back().subject = subject;
    return held_.back();
}

OStatus OObserver::NotifyHandler(const ONotifyMessage& msg, ONotifyEvent* pEvent) {
    HeldData& held = HeldFor(msg.subjectID);
    int n = msg.numOfData < MAX_NUM_DATA ? msg.numOfData : MAX_NUM_DATA;
    if (pEvent != NULL) {
        pEvent->SetSubjectInfo(OSubjectInfo(msg.subjectID, objcommVERSION22));
        pEvent->SetNumOfData(n);
        pEvent->SetNumOfNotify(msg.numOfNotify);
    }
    for (int i = 0; i < n; ++i) {
        held.regions.push_back(msg.data[i].srcRCR);
        if (pEvent != NULL) pEvent->SetData(i, msg.data[i].srcRCR);
    }
    return oSUCCESS;
}

OStatus OObserver::SendReady(int cmd, const SubjectID& subject) {
    OReadyMessage msg;
    msg.command = cmd;
    msg.observerID = myID_;
    HeldData& held = HeldFor(subject);
    // A subject sends again only after an assert, so at most one notify's
    // regions (MAX_NUM_DATA) are held per subject.
    for (size_t i = 0; i < held.regions.size(); ++i) {
        if (msg.numOfData < MAX_NUM_DATA) {
            msg.rcRegion[msg.numOfData++] = held.regions[i];
        } else {
            held.regions[i]->RemoveReference();
        }
    }
    held.regions.clear();
    sError e = Send(subject.oid, subject.selector, &msg, sizeof(msg));
    return e == sSUCCESS ? oSUCCESS : oSEND_FAIL;
}

OStatus OObserver::SendReadyAll(int cmd) {
    OStatus result = oSUCCESS;
    for (SubjectConstIterator it = subjects_.begin(); it != subjects_.end(); ++it) {
        OStatus s = SendReady(cmd, *it);
        if (s != oSUCCESS) result = s;
    }
    return result;
}

SubjectID OObserver::FindSender(RCRegion* region) const {
    for (list<HeldData>::const_iterator it = held_.begin(); it != held_.end(); ++it) {
        for (size_t i = 0; i < it->regions.size(); ++i) {
            if (it->regions[i] == region) return it->subject;
        }
    }
    return SubjectID();
}

int OObserver::NumberOfSubjects(void) const { return static_cast<int>(subjects_.size()); }
