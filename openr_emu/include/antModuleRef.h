// antModuleRef.h: a handle on a module inside the network stack, such as one
// TCP or UDP endpoint. Programs get one back from antEnvCreateEndpointMsg and
// pass it in every endpoint message; they never look inside.
#ifndef _antModuleRef_H_
#define _antModuleRef_H_

#include <antTypes.h>

class antModuleBase;

class antModuleRef {
public:
    antModuleRef() : module(0), index(0) {}
    antModuleRef(void* _ptr, uint32 _index) : module((antModuleBase*)_ptr), index(_index) {}
    ~antModuleRef() {}

    int operator==(const antModuleRef& _ref) const {
        return module == _ref.module && index == _ref.index;
    }

    OSTREAM& Print(OSTREAM& _os) const;

private:
    antModuleBase* module;
    uint32 index;
};

OSTREAM& operator<<(OSTREAM& _os, const antModuleRef& _ref);

#endif
