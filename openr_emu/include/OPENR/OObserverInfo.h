// OObserverInfo.h: what a subject keeps for each observer connected to it.
//
// ready_flag is the observer's state as the subject saw it last:
// 1 asserted, 0 initial or sent (data already on its way), -1 deasserted.
#ifndef OObserverInfo_h_DEFINED
#define OObserverInfo_h_DEFINED

#include <deque>
#include <OPENR/ObjcommTypes.h>
#include <OPENR/RCRegion.h>

typedef RCRegion* RCRegion_p;

struct _OObserverInfo {
    ObserverID id;
    size_t d_skip;
    size_t d_min;
    size_t d_max;
    int ready_flag;
    size_t n_notify;      // NotifyObserver() calls not yet delivered
    size_t n_data;        // SetData() calls, for the skip counter
    std::deque<RCRegion_p> queue; // data waiting for delivery, oldest first
    ObjcommVersion version;

    _OObserverInfo()
        : id(), d_skip(0), d_min(1), d_max(1), ready_flag(0), n_notify(0), n_data(0),
          version(objcommVERSION_UNDEF) {}
    _OObserverInfo(ObserverID i, size_t skip, size_t min, size_t max, ObjcommVersion v)
        : id(i), d_skip(skip), d_min(min), d_max(max), ready_flag(0), n_notify(0), n_data(0),
          version(v) {}
};

class OObserverInfo {
public:
    OObserverInfo() : impl_(0) {}
    const ObserverID& GetObserverID() const { return impl_->id; }

private:
    friend class OSubject;
    OObserverInfo(_OObserverInfo* info) : impl_(info) {}
    _OObserverInfo* impl_;
};

typedef OObserverInfo ObserverInfo;

#endif /* OObserverInfo_h_DEFINED */
