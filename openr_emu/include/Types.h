// Types.h: the Aperios scalar types, as the OPEN-R SDK names them.
//
// On the robot these are the sizes of a 32-bit little-endian MIPS. We keep
// every one of them at that size on x86-64 (longword is 32 bits, not 64), so
// that each OPEN-R data structure has the size and layout the SDK documents.
// size_t stays the host's: Sony's headers redefine it, the host's libc cannot.
// This header must compile as C, C++98 and later.
#ifndef _Types_h_DEFINED
#define _Types_h_DEFINED

#include <stddef.h>
#include <sys/types.h> /* u_char, u_short, u_int, u_long: defined once, by libc */

typedef unsigned char byte;
typedef unsigned short word;
typedef unsigned int longword;
typedef char sbyte;
typedef short sword;
typedef int slongword;
typedef byte* pbyte;
typedef word* pword;
typedef int* plongword;
typedef unsigned int magicword;

typedef char int8;
typedef unsigned char uint8;
typedef short int16;
typedef unsigned short uint16;
typedef int int32;
typedef unsigned int uint32;
typedef long long int64;
typedef unsigned long long uint64;

#ifndef __cplusplus
#ifndef __bool_true_false_are_defined
#include <stdbool.h>
#endif
#endif

#ifndef NULL
#define NULL 0
#endif
#ifndef TRUE
#define TRUE (!NULL)
#define FALSE NULL
#endif

typedef bool Boolean;
typedef slongword sError;
typedef longword Selector;
typedef byte* VirtualAddress;
typedef void* PhysicalAddress;

#ifdef __cplusplus
const Selector UNDEF = 0xffffffff;
#else
#define UNDEF 0xffffffff
#endif

typedef long double AlignedBlock;
#define AlignedSize(size) (((size) + (sizeof(AlignedBlock) - 1)) / sizeof(AlignedBlock))

/* An object's entry point, as it appears in ObjectEntryTable. */
#ifdef __cplusplus
typedef void (*Entry)(...);
#else
typedef void (*Entry)();
#endif

#ifdef __cplusplus
struct Context;
struct EntryTable;
struct Thread;
struct Object;
struct ExecSpace;
#else
typedef struct Context Context;
typedef struct EntryTable EntryTable;
typedef struct Thread Thread;
typedef struct Object Object;
typedef struct ExecSpace ExecSpace;
#endif
typedef struct Context* CName;
typedef struct EntryTable* EntryTableID;
typedef struct Thread* ThreadID;
typedef struct Object* ObjectPtr;
typedef struct ExecSpace* ExecSpaceID;

#define EXECSPACEID_UNDEF 0
#define EXECSPACEID_ALL 1
#define EXECSPACEID_ISVALID(x) ((x) != EXECSPACEID_UNDEF)
#define EXECSPACEID_MAKEINVALID(x) ((x) = EXECSPACEID_UNDEF)

typedef unsigned int MemoryRegionID;
typedef MemoryRegionID SharedMemoryRegionID;
typedef enum { MEMPROTINFO_INVALID = 0, MEMPROTINFO_R = 1, MEMPROTINFO_RW = 2 } MemoryProtectionInfo;
typedef MemoryProtectionInfo SharedMemoryProtectionInfo;

#endif /* _Types_h_DEFINED */
