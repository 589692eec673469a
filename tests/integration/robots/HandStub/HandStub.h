// HandStub: an object with a hand-written stub and entry table, as Sony's
// HelloWorld sample has, instead of one stubgen2 writes.
#ifndef HandStub_h_DEFINED
#define HandStub_h_DEFINED

#include <OPENR/OObject.h>

class HandStub : public OObject {
public:
    HandStub() {}
    virtual ~HandStub() {}
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
};

#endif
