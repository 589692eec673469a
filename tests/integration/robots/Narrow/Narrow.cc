#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/RCRegion.h>
#include <OPENR/core_macro.h>
#include <stdlib.h>
#include "Narrow.h"

Narrow::Narrow() {}

OStatus Narrow::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    return oSUCCESS;
}

// Whether p, stored in an int as 32-bit code does, comes back as itself.
static const char* Survives(void* p)
{
    int stored = (int)p;
    return (void*)stored == p ? "kept" : "lost";
}

OStatus Narrow::DoStart(const OSystemEvent& event)
{
    unsigned int page = 0;
    unsigned int free_size = 0;
    sError page_result = GetPageSize(&page);
    sError free_result = GetFreeMemorySize(&free_size);

    ODesignDataID design;
    byte* data = 0;
    unsigned int data_size = 12345;
    OStatus design_result = OPENR::FindDesignData("NO_SUCH_KEYWORD", &design, &data, &data_size);

    void* small = malloc(64);
    void* big = malloc(8 * 1024 * 1024);
    int* object = new int[4];
    MemoryRegionID region_id;
    void* region = 0;
    NewSharedMemoryRegion(4096, MEMPROTINFO_RW, &region_id, &region);
    RCRegion* rc = new RCRegion(1024);

    OSYSPRINT(("Narrow: page %u (%d) free %u (%d) design %d size %u\n", page, page_result,
               free_size, free_result, (int)design_result, data_size));
    OSYSPRINT(("Narrow: malloc %s big %s new %s region %s rcregion %s base %s\n",
               Survives(small), Survives(big), Survives(object), Survives(region), Survives(rc),
               Survives(rc->Base())));

    rc->RemoveReference();
    DeleteSharedMemoryRegion(region_id);
    delete[] object;
    free(big);
    free(small);
    return oSUCCESS;
}

OStatus Narrow::DoStop(const OSystemEvent& event)
{
    return oSUCCESS;
}

OStatus Narrow::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}
