// OPair.h: OPair<T1, T2>, the OPEN-R template library's pair: first and second.
#ifndef _OPair_h_DEFINED
#define _OPair_h_DEFINED

template <class T1, class T2>
struct OPair {
    T1 first;
    T2 second;

    OPair() {}
    OPair(const T1& a, const T2& b) : first(a), second(b) {}
    const OPair& operator=(const OPair<T1, T2>& other) {
        if (this != &other) {
            first = other.first;
            second = other.second;
        }
        return *this;
    }
};

#endif  // _OPair_h_DEFINED
