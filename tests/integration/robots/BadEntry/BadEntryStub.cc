// HandStub's hand-written stub with one entry that points nowhere (0x1234), as a stub
// written by hand may: the loader must refuse the object before anything starts.
#define AIBO_TEST_BAD_ENTRY 1
#include "../HandStub/HandStubStub.cc"
