// OList.h: OList<T, MaxSize>, a doubly linked list of at most MaxSize items
// kept in fixed arrays inside the object (no heap), as OPEN-R programs use it.
//
// PushFront/PushBack/Insert return otlOVERFLOW when full, PopFront/PopBack/
// Erase otlUNDERFLOW when empty. Front()/Back() of an empty list and *End()
// give a default-constructed T. Insert(iter, item) puts item before iter
// (End(): at the back). Iterators stay valid until their item is erased.
// T needs a default constructor and assignment.
#ifndef _OList_h_DEFINED
#define _OList_h_DEFINED

#include <OPENR/ODebug.h>
#include <OPENR/OTLStatus.h>
#include <Types.h>

const int olistNULL = -1;

template <class T, int MaxSize>
class OList {
public:
    class Iterator;
    friend class Iterator;

    OList() { Clear(); }
    OList(const OList& other) { CopyFrom(other); }
    ~OList() {}

    OList& operator=(const OList& other) {
        if (this != &other) CopyFrom(other);
        return *this;
    }

    OTLStatus PushFront(const T& item) { return InsertBefore(head_, item); }
    OTLStatus PushBack(const T& item) { return InsertBefore(olistNULL, item); }
    OTLStatus PopFront() { return Remove(head_); }
    OTLStatus PopBack() { return Remove(tail_); }

    T& Front() { return size_ == 0 ? Default() : data_[head_]; }
    T& Back() { return size_ == 0 ? Default() : data_[tail_]; }

    void Clear() {
        size_ = 0;
        head_ = olistNULL;
        tail_ = olistNULL;
        free_ = MaxSize > 0 ? 0 : olistNULL;
        for (int n = 0; n < MaxSize; ++n) next_[n] = (n + 1 < MaxSize) ? n + 1 : olistNULL;
    }
    int GetSize() { return size_; }
    int GetMaxSize() { return MaxSize; }

    class Iterator {
        friend class OList<T, MaxSize>;

    public:
        Iterator() : list_(0), pos_(olistNULL) {}
        Iterator(OList<T, MaxSize>* list, int pos) : list_(list), pos_(pos) {}
        ~Iterator() {}

        bool operator==(const Iterator& rhs) const { return list_ == rhs.list_ && pos_ == rhs.pos_; }
        bool operator!=(const Iterator& rhs) const { return !(*this == rhs); }

        T& operator*() {
            if (pos_ != olistNULL) return list_->data_[pos_];
            if (list_ == 0) {
                PRINTF(("### FATAL ERROR ### OList::Iterator: an uninitialized iterator is used\n"));
            }
            return list_->Default();
        }
        T* operator->() { return &**this; }

        // ++ from End() stays at End(); -- from End() goes to the last item.
        Iterator operator++() {
            if (list_ == 0) return Iterator();
            if (pos_ != olistNULL) pos_ = list_->next_[pos_];
            return *this;
        }
        Iterator operator--() {
            if (list_ == 0) return Iterator();
            pos_ = (pos_ != olistNULL) ? list_->prev_[pos_] : list_->tail_;
            return *this;
        }
        Iterator operator++(int) {
            Iterator before = *this;
            ++(*this);
            return before;
        }
        Iterator operator--(int) {
            Iterator before = *this;
            --(*this);
            return before;
        }

    private:
        OList<T, MaxSize>* list_;
        int pos_;
    };

    Iterator Begin() { return Iterator(this, head_); }
    Iterator End() { return Iterator(this, olistNULL); }
    OTLStatus Insert(Iterator iter, const T& item) { return InsertBefore(iter.pos_, item); }
    OTLStatus Erase(Iterator iter) {
        if (size_ == 0) return otlUNDERFLOW;
        if (iter.pos_ == olistNULL) return otlFAIL;
        return Remove(iter.pos_);
    }

protected:
    T data_[MaxSize];
    int prev_[MaxSize];
    int next_[MaxSize];
    int size_;
    int head_;
    int tail_;
    int free_; // first free slot, chained through next_
    T default_;

private:
    T& Default() {
        default_ = T();
        return default_;
    }

    // Puts item before the slot pos (olistNULL: at the back).
    OTLStatus InsertBefore(int pos, const T& item) {
        if (free_ == olistNULL) return otlOVERFLOW;
        int slot = free_;
        free_ = next_[slot];
        data_[slot] = item;
        int before = (pos == olistNULL) ? tail_ : prev_[pos];
        prev_[slot] = before;
        next_[slot] = pos;
        if (before == olistNULL) head_ = slot; else next_[before] = slot;
        if (pos == olistNULL) tail_ = slot; else prev_[pos] = slot;
        ++size_;
        return otlSUCCESS;
    }

    OTLStatus Remove(int pos) {
        if (size_ == 0 || pos == olistNULL) return otlUNDERFLOW;
        int before = prev_[pos];
        int after = next_[pos];
        if (before == olistNULL) head_ = after; else next_[before] = after;
        if (after == olistNULL) tail_ = before; else prev_[after] = before;
        next_[pos] = free_;
        free_ = pos;
        --size_;
        return otlSUCCESS;
    }

    void CopyFrom(const OList& other) {
        Clear();
        for (int pos = other.head_; pos != olistNULL; pos = other.next_[pos]) {
            PushBack(other.data_[pos]);
        }
    }
};

#endif /* _OList_h_DEFINED */
