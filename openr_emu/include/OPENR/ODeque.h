// ODeque.h: ODeque<T, MaxSize>, a double-ended queue of at most MaxSize items
// in a ring inside the object (no heap), as the OPEN-R template library has it.
//
// PushFront and PushBack return otlOVERFLOW when full, PopFront and PopBack
// otlUNDERFLOW when empty. Front() and Back() of an empty deque give a
// default-constructed T. head_ is the front item's slot and tail_ the back
// item's.
#ifndef _ODeque_h_DEFINED
#define _ODeque_h_DEFINED

#include <OPENR/OTLStatus.h>

template <class T, int MaxSize>
class ODeque {
public:
    ODeque() { Clear(); }
    ODeque(const ODeque<T, MaxSize>& other) { DeepCopy(other); }
    ~ODeque() {}
    ODeque<T, MaxSize>& operator=(const ODeque<T, MaxSize>& other) {
        if (this != &other) DeepCopy(other);
        return *this;
    }

    OTLStatus PushFront(const T& item) {
        if (size_ == MaxSize) return otlOVERFLOW;
        if (size_ == 0) {
            tail_ = head_;
        } else {
            head_ = (head_ + MaxSize - 1) % MaxSize;
        }
        data_[head_] = item;
        ++size_;
        return otlSUCCESS;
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
    OTLStatus PopBack() {
        if (size_ == 0) return otlUNDERFLOW;
        --size_;
        if (size_ != 0) tail_ = (tail_ + MaxSize - 1) % MaxSize;
        return otlSUCCESS;
    }
    T& Front() {
        if (size_ == 0) data_[head_] = T();
        return data_[head_];
    }
    T& Back() {
        if (size_ == 0) data_[tail_] = T();
        return data_[tail_];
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

    void DeepCopy(const ODeque<T, MaxSize>& other) {
        size_ = other.size_;
        head_ = other.head_;
        tail_ = other.tail_;
        for (int i = 0; i < MaxSize; ++i) data_[i] = other.data_[i];
    }
};

#endif  // _ODeque_h_DEFINED
