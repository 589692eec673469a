// AnalyzerAPI.h: The heap and thread analyser's API.
//
// Of the analyser only the free-memory query is provided: it is what robot code asks
// (Tekkotsu reports free memory with it), and it answers what GetFreeMemorySize answers.
// The rest (execution spaces, threads, contexts, segments, the metaspace's dispatchers,
// mutexes and locks) describes Aperios' insides, which the emulator does not have; those
// calls are not declared, so that code using them fails to compile rather than run on
// made-up answers.
//
// Sony's header also brings along, through MAVTypes.h and RegistryTypes.h, macros such as
// OK, ERROR and NAME_MAX. They are not the analyser's (no call here uses them), and on the
// host they collide with the C library's (NAME_MAX of <limits.h>) and with common
// enumerators, so this header does not make them visible.
#ifndef _AnalyzerAPI_h_DEFINED
#define _AnalyzerAPI_h_DEFINED

#include <Types.h>
#include <AnalyzerTypes.h>
#include <AnalyzerError.h>
#include <OID.h>
#include <ExecSpaceInfo.h>
#include <ThreadInfo.h>
#include <ContextInfo.h>
#include <SegmentInfo.h>
#include <EventInfo.h>

#ifdef __cplusplus
extern "C" {
#endif

// The free memory, in bytes: the same figure as GetFreeMemorySize. azrINVALIDARG for a
// null pointer.
azrError AnalyzerGetSizeOfFreeMemory(size_t* sizeOfFreeMemory);

#ifdef __cplusplus
}

// Code written for the robot's 32-bit size_t passes an unsigned int* (or longword*).
template <class T>
inline azrError AnalyzerGetSizeOfFreeMemory(T* sizeOfFreeMemory) {
    size_t wide = 0;
    azrError result =
        AnalyzerGetSizeOfFreeMemory(sizeOfFreeMemory != NULL ? &wide : (size_t*)NULL);
    if (sizeOfFreeMemory != NULL) *sizeOfFreeMemory = (T)wide;
    return result;
}
#endif

#endif  // _AnalyzerAPI_h_DEFINED
