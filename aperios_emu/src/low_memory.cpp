// low_memory.cpp: keeps the robot's heap below 4 GiB, where a pointer cast to
// a 32-bit int and back is still the same pointer.
//
// On the robot a pointer was 32 bits, and code of the era stores pointers in
// int and longword fields (message continuations, tables of handles) and casts
// them back. aibo-robot is linked at a fixed low address (not as a position-
// independent executable), so the main heap, which grows up from the end of its
// data, starts low; here malloc is told to take every allocation from that heap,
// however large and from whatever thread, rather than from mmap()ed memory
// high up. Shared memory regions (NewSharedMemoryRegion, RCRegion) and every new
// and malloc of an object then live below 4 GiB. The objects' own code and static
// data and the stacks still lie high: a pointer to a global or a local does not
// survive the cast.
#include <malloc.h>

namespace aperios {
namespace {

__attribute__((constructor)) void KeepTheHeapLow() {
    mallopt(M_ARENA_MAX, 1);  // every thread allocates from the main heap
    mallopt(M_MMAP_MAX, 0);   // large blocks too, rather than from mmap
}

}  // namespace
}  // namespace aperios
