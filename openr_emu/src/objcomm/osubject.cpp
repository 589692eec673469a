// OSubject: queues, notifies and the subject's side of the ready handshake.
//
// The rules, per observer (Level2 Reference ch. 2, Programmer's Guide 1.3):
// - SetData queues a region (adding a reference); past the observer's max
//   buffer size the oldest queued region is dropped. With skip s, only every
//   (s+1)-th SetData is queued.
// - NotifyObserver sends the queue at once if the observer has asserted
//   ready and at least min regions are queued; deletes it if the observer has
//   deasserted; otherwise keeps it and sends it when the observer asserts.
// - After a send the observer is "sent" (ready_flag 0) until it asserts again;
//   its assert hands back the regions it was sent (their references drop).
#include <MCOOP.h>
#include <OPENR/OSubject.h>
#include <OPENR/OSyslog.h>

#include <cstring>

namespace {

const size_t DEFAULT_MAX_BUFFER_SIZE = MAX_NUM_DATA + 1;

bool IsAddCommand(ObjcommCommand c) {
    return c == objcommCMD_ADDOBSERVER || c == objcommCMD_ADDOBSERVER_SELF ||
           c == objcommCMD_ADDOBSERVER_V22;
}

bool IsRemoveCommand(ObjcommCommand c) {
    return c == objcommCMD_REMOVEOBSERVER || c == objcommCMD_REMOVEOBSERVER_SELF ||
           c == objcommCMD_REMOVEOBSERVER_V22;
}

}  // namespace

OSubject::OSubject(void)
    : myID_(), observers_(), maxBufferSize_(DEFAULT_MAX_BUFFER_SIZE), notifyUnitSize_(1) {}

OSubject::~OSubject() {
    for (ObserverIterator it = observers_.begin(); it != observers_.end(); ++it) {
        DropQueue(*it->impl_);
        delete it->impl_;
    }
}

OStatus OSubject::SetReadyEntry(const OServiceEntry& readyEntry) {
    myID_ = readyEntry;
    return oSUCCESS;
}

OStatus OSubject::SetBufferSize(size_t size) {
    if (size == 0) return oINVALID_ARG;
    maxBufferSize_ = size;
    return oSUCCESS;
}

OStatus OSubject::SetNotifyUnitSize(size_t size) {
    if (size == 0) return oINVALID_ARG;
    notifyUnitSize_ = size;
    return oSUCCESS;
}

ObserverIterator OSubject::findObserver(const ObserverID& id) {
    for (ObserverIterator it = observers_.begin(); it != observers_.end(); ++it) {
        if (it->impl_->id == id) return it;
    }
    return observers_.end();
}

ObserverConstIterator OSubject::findObserver(const ObserverID& id) const {
    for (ObserverConstIterator it = observers_.begin(); it != observers_.end(); ++it) {
        if (it->impl_->id == id) return it;
    }
    return observers_.end();
}

void OSubject::DropQueue(_OObserverInfo& info) {
    for (size_t i = 0; i < info.queue.size(); ++i) info.queue[i]->RemoveReference();
    info.queue.clear();
    info.n_notify = 0;
}

OStatus OSubject::SetData(const OObserverInfo& info, RCRegion* r) {
    if (r == NULL || info.impl_ == NULL) return oINVALID_ARG;
    _OObserverInfo& o = *info.impl_;
    size_t n = o.n_data++;
    if (o.d_skip > 0 && n % (o.d_skip + 1) != 0) return oSUCCESS;
    r->AddReference();
    o.queue.push_back(r);
    size_t limit = o.d_max > 0 ? o.d_max : 1;
    if (limit > maxBufferSize_) limit = maxBufferSize_;
    while (o.queue.size() > limit) {
        o.queue.front()->RemoveReference();
        o.queue.pop_front();
    }
    return oSUCCESS;
}

OStatus OSubject::SetData(const ObserverID& id, RCRegion* r) {
    ObserverIterator it = findObserver(id);
    if (it == observers_.end()) return oINVALID_ARG;
    return SetData(*it, r);
}

OStatus OSubject::SetData(RCRegion* r) {
    if (r == NULL) return oINVALID_ARG;
    for (ObserverIterator it = observers_.begin(); it != observers_.end(); ++it) SetData(*it, r);
    return oSUCCESS;
}

OStatus OSubject::SetData(const OObserverInfo& info, const void* buf, size_t size) {
    if (buf == NULL && size > 0) return oINVALID_ARG;
    RCRegion* r = new RCRegion(size);
    if (size > 0) memcpy(r->Base(), buf, size);
    OStatus status = SetData(info, r);
    r->RemoveReference();
    return status;
}

OStatus OSubject::SetData(const ObserverID& id, const void* buf, size_t size) {
    ObserverIterator it = findObserver(id);
    if (it == observers_.end()) return oINVALID_ARG;
    return SetData(*it, buf, size);
}

OStatus OSubject::SetData(const void* buf, size_t size) {
    if (buf == NULL && size > 0) return oINVALID_ARG;
    RCRegion* r = new RCRegion(size);
    if (size > 0) memcpy(r->Base(), buf, size);
    OStatus status = SetData(r);
    r->RemoveReference();
    return status;
}

OStatus OSubject::SendNotify(_OObserverInfo& o) {
    ONotifyMessage msg;
    msg.subjectID = myID_;
    msg.numOfNotify = static_cast<short>(o.n_notify);
    size_t n = o.queue.size() < MAX_NUM_DATA ? o.queue.size() : MAX_NUM_DATA;
    for (size_t i = 0; i < n; ++i) {
        // The queue's reference travels with the message; the observer's
        // next ready message hands it back.
        msg.Write(o.queue.front());
        o.queue.pop_front();
    }
    o.n_notify = o.queue.empty() ? 0 : 1;
    o.ready_flag = 0;
    sError e = Send(o.id.oid, o.id.selector, &msg, sizeof(msg));
    if (e != sSUCCESS) {
        for (int i = 0; i < msg.numOfData; ++i) msg.data[i].srcRCR->RemoveReference();
        return oSEND_FAIL;
    }
    return oSUCCESS;
}

OStatus OSubject::NotifyObserver(const OObserverInfo& observer) {
    if (observer.impl_ == NULL) return oINVALID_ARG;
    _OObserverInfo& o = *observer.impl_;
    if (o.ready_flag < 0) {
        DropQueue(o);
        return oSUCCESS;
    }
    ++o.n_notify;
    if (o.ready_flag > 0 && !o.queue.empty() && o.queue.size() >= o.d_min) return SendNotify(o);
    return oSUCCESS;
}

OStatus OSubject::NotifyObserver(const ObserverID& id) {
    ObserverIterator it = findObserver(id);
    if (it == observers_.end()) return oINVALID_ARG;
    return NotifyObserver(*it);
}

OStatus OSubject::NotifyObservers(void) {
    OStatus result = oSUCCESS;
    for (ObserverIterator it = observers_.begin(); it != observers_.end(); ++it) {
        OStatus s = NotifyObserver(*it);
        if (s != oSUCCESS) result = s;
    }
    return result;
}

size_t OSubject::RemainBuffer(const OObserverInfo& observer) const {
    if (observer.impl_ == NULL) return 0;
    size_t limit = observer.impl_->d_max > 0 ? observer.impl_->d_max : 1;
    if (limit > maxBufferSize_) limit = maxBufferSize_;
    size_t used = observer.impl_->queue.size();
    return used < limit ? limit - used : 0;
}

size_t OSubject::RemainBuffer(const ObserverID& id) const {
    ObserverConstIterator it = findObserver(id);
    return it == observers_.end() ? 0 : RemainBuffer(*it);
}

size_t OSubject::RemainBuffer(void) const {
    size_t smallest = maxBufferSize_;
    for (ObserverConstIterator it = observers_.begin(); it != observers_.end(); ++it) {
        size_t r = RemainBuffer(*it);
        if (r < smallest) smallest = r;
    }
    return smallest;
}

OStatus OSubject::ClearBuffer(const OObserverInfo& info) {
    if (info.impl_ == NULL) return oINVALID_ARG;
    DropQueue(*info.impl_);
    return oSUCCESS;
}

OStatus OSubject::ClearBuffer(const ObserverID& id) {
    ObserverIterator it = findObserver(id);
    if (it == observers_.end()) return oINVALID_ARG;
    return ClearBuffer(*it);
}

OStatus OSubject::ClearBuffer() {
    for (ObserverIterator it = observers_.begin(); it != observers_.end(); ++it)
        DropQueue(*it->impl_);
    return oSUCCESS;
}

OStatus OSubject::ControlHandler(const OControlMessage& msg, OStatus status) {
    OStatus result = status;
    if (status == oSUCCESS) {
        if (IsAddCommand(msg.command)) {
            if (findObserver(msg.observerID) == observers_.end()) {
                observers_.push_back(OObserverInfo(new _OObserverInfo(
                    msg.observerID, msg.d_skip, msg.d_min, msg.d_max, objcommVERSION22)));
            } else {
                result = oALREADY_EXIST;
            }
        } else if (IsRemoveCommand(msg.command)) {
            ObserverIterator it = findObserver(msg.observerID);
            if (it != observers_.end()) {
                DropQueue(*it->impl_);
                delete it->impl_;
                observers_.erase(it);
            } else {
                result = oNOT_FOUND;
            }
        } else {
            result = oUNKNOWN_COMMAND;
        }
    }
    OControlReplyMessage reply(result, myID_, 0);
    Reply(&reply, sizeof(reply));
    return result;
}

OStatus OSubject::ReadyHandler(const OReadyMessage& msg) {
    for (int i = 0; i < msg.numOfData && i < MAX_NUM_DATA; ++i) {
        if (msg.rcRegion[i] != NULL) msg.rcRegion[i]->RemoveReference();
    }
    ObserverIterator it = findObserver(msg.observerID);
    if (it == observers_.end()) return oNOT_FOUND;
    _OObserverInfo& o = *it->impl_;
    if (msg.command == objcommCMD_ASSERT_READY) {
        o.ready_flag = 1;
        if (o.n_notify > 0 && !o.queue.empty() && o.queue.size() >= o.d_min) return SendNotify(o);
    } else if (msg.command == objcommCMD_DEASSERT_READY) {
        o.ready_flag = -1;
        DropQueue(o);
    } else {
        return oUNKNOWN_COMMAND;
    }
    return oSUCCESS;
}

int OSubject::NumberOfObservers(void) const { return static_cast<int>(observers_.size()); }

int OSubject::ReadyStatus(const ObserverID& id) const {
    ObserverConstIterator it = findObserver(id);
    return it == observers_.end() ? 0 : it->impl_->ready_flag;
}

int OSubject::IsAllReady(void) const {
    bool any_asserted = false;
    for (ObserverConstIterator it = observers_.begin(); it != observers_.end(); ++it) {
        int f = it->impl_->ready_flag;
        if (f == 0) return 0;
        if (f > 0) any_asserted = true;
    }
    return any_asserted ? 1 : 0;
}

int OSubject::IsAnyReady(void) const {
    for (ObserverConstIterator it = observers_.begin(); it != observers_.end(); ++it) {
        if (it->impl_->ready_flag > 0) return 1;
    }
    return 0;
}

int OSubject::IsReady(const ObserverID& id) const {
    ObserverConstIterator it = findObserver(id);
    return it != observers_.end() && it->impl_->ready_flag > 0;
}
