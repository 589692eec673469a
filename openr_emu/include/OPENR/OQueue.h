// OQueue.h: OQueue<T, MaxSize>, a first-in first-out queue of at most MaxSize
// items in a ring inside the object (no heap), as the OPEN-R template library
// has it.
//
// PushBack returns otlOVERFLOW when full, PopFront otlUNDERFLOW when empty.
// Front() of an empty queue gives a default-constructed T. head_ is the front
// item's slot and tail_ the back item's.
#ifndef _OQueue_h_DEFINED
#define _OQueue_h_DEFINED

#include <OPENR/OTLStatus.h>

template <class T, int MaxSize>
class OQueue {
public:
    OQueue() { Clear(); }
    OQueue(const OQueue<T, MaxSize>& other) { DeepCopy(other); }
    ~OQueue() {}
    OQueue<T, MaxSize>& operator=(const OQueue<T, MaxSize>& other) {
        if (this != &other) DeepCopy(other);
        return *this;
    }

    OTLStatus PushBack(const T& item) {
        if (size_ == MaxSize) return otlOVERFLOW;
        tail_ = size_ == 0 ? head_ : (tail_ + 1) % MaxSize;
        data_[tail_] = item;
        ++size_;
        return otlSUCCESS;
    }
    OTLStatus PopFront() {
        if (size_ == 0) return otlUNDERFLOW;
        --size_;
        if (size_ != 0) head_ = (head_ + 1) % MaxSize;
        return otlSUCCESS;
    }
    T& Front() {
        if (size_ == 0) data_[head_] = T();
        return data_[head_];
    }
    void Clear() {
        size_ = 0;
        head_ = 0;
        tail_ = 0;
    }
    int GetSize() { return size_; }
    int GetMaxSize() { return MaxSize; }

protected:
    T data_[MaxSize];
    int size_;
    int head_;
    int tail_;

    void DeepCopy(const OQueue<T, MaxSize>& other) {
        size_ = other.size_;
        head_ = other.head_;
        tail_ = other.tail_;
        for (int i = 0; i < MaxSize; ++i) data_[i] = other.data_[i];
    }
};

#endif  // _OQueue_h_DEFINED
