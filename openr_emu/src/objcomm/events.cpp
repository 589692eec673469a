// The events stubs hand to user functions.
#include <OPENR/ObjcommEvent.h>
#include <OPENR/OPENREvent.h>

OConnectEvent::OConnectEvent(int index, char* name, OConnectCmd command)
    : obsIndex_(index), subName_(name), command_(command) {}
OConnectEvent::~OConnectEvent() {}
int OConnectEvent::ObsIndex() const { return obsIndex_; }
const char* OConnectEvent::SubName() const { return subName_; }
bool OConnectEvent::IsConnect() const { return command_ == oconnectcmdCONNECT; }
bool OConnectEvent::IsDisconnect() const { return command_ != oconnectcmdCONNECT; }

OControlEvent::OControlEvent(int index, char* name, ObjcommCommand command)
    : sbjIndex_(index), observerID_(), subName_(name), command_(command) {}
OControlEvent::OControlEvent(int index, ObserverID id, char* name, ObjcommCommand command)
    : sbjIndex_(index), observerID_(id), subName_(name), command_(command) {}
OControlEvent::~OControlEvent() {}
int OControlEvent::SbjIndex() const { return sbjIndex_; }
const char* OControlEvent::SubName() const { return subName_; }
bool OControlEvent::IsAddObserver() const {
    return command_ == objcommCMD_ADDOBSERVER || command_ == objcommCMD_ADDOBSERVER_SELF ||
           command_ == objcommCMD_ADDOBSERVER_V22;
}
bool OControlEvent::IsRemoveObserver() const {
    return command_ == objcommCMD_REMOVEOBSERVER || command_ == objcommCMD_REMOVEOBSERVER_SELF ||
           command_ == objcommCMD_REMOVEOBSERVER_V22;
}
const ObserverID& OControlEvent::SenderID() const { return observerID_; }

OReadyEvent::OReadyEvent(int index, ObserverID id, ObjcommCommand command)
    : sbjIndex_(index), observerID_(id), command_(command) {}
OReadyEvent::~OReadyEvent() {}
int OReadyEvent::SbjIndex() const { return sbjIndex_; }
const ObserverID& OReadyEvent::SenderID() const { return observerID_; }
bool OReadyEvent::IsAssert() const { return command_ == objcommCMD_ASSERT_READY; }
bool OReadyEvent::IsDeassert() const { return command_ == objcommCMD_DEASSERT_READY; }

const void* ONotifyEvent::Data(int i) const {
    if (i < 0 || i >= nData_ || data_[i] == NULL) return NULL;
    return data_[i]->Base();
}

const void** ONotifyEvent::Data() const { return const_cast<const void**>(base_); }

RCRegion* ONotifyEvent::RCData(int i) const {
    if (i < 0 || i >= nData_) return NULL;
    return data_[i];
}

OStatus ONotifyMessage::Write(RCRegion* rc) {
    if (numOfData >= MAX_NUM_DATA) return oFAIL;
    TransferedData& d = data[numOfData++];
    d.srcRCR = rc;
    d.memID = rc->MemID();
    d.offset = rc->Offset();
    d.size = rc->Size();
    return oSUCCESS;
}

size_t ONotifyMessage::GetSizeOfMessage() const {
    return sizeof(ONotifyMessage) - sizeof(TransferedData) * (MAX_NUM_DATA - numOfData);
}

ostream& operator<<(ostream& os, const OServiceEntry& id) {
    return os << "[oid:" << id.oid.GetAddress() << ",sel:" << id.selector << "]";
}
