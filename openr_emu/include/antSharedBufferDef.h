// antSharedBufferDef.h: a memory region shared between a program and the
// network stack; data to send and received data pass through it.
//
// The stack creates the region (antEnvCreateSharedBufferMsg); the program maps
// it into its own address space with Map() before it touches GetAddress().
#ifndef _antSharedBufferDef_H_
#define _antSharedBufferDef_H_

#include <antTypes.h>

class antSharedBuffer {
    friend class antSharedBufferManager;

public:
    /* Maps the buffer into the caller's address space. */
    antError Map();
    /* Removes the buffer from the caller's address space. */
    antError UnMap();

    /* The buffer's base address once mapped. */
    void* GetAddress() { return base; }
    /* The buffer's size in bytes. */
    uint32 GetSize() { return size; }

private:
    MemoryRegionID region;
    void* base;
    uint32 size;
    void* cookie;
};

#endif
