// ObjectEntryTable.h: how an object tells the kernel its entry points.
//
// Every object defines ObjectEntryTable[], pairs of selector and entry, ended by
// {UNDEF, ENTRY_UNDEF}. The loader reads it after loading the object.
#ifndef _ObjectEntryTable_h_DEFINED
#define _ObjectEntryTable_h_DEFINED

#include <Types.h>

struct ObjectEntry {
    Selector selector;
    Entry entry;
};

struct InitInfo;
#ifdef __cplusplus
extern "C" void Prologue(InitInfo*);
extern "C" ObjectEntry ObjectEntryTable[];
#else
extern void Prologue(struct InitInfo*);
extern struct ObjectEntry ObjectEntryTable[];
#endif

#define ENTRY_UNDEF ((Entry)Prologue)

#endif /* _ObjectEntryTable_h_DEFINED */
