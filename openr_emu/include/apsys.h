// apsys.h: GEN_ENTRY and the console primitives.
//
// On the robot GEN_ENTRY(ENTRY, FUNC) emits a MIPS trampoline that sets up the
// global pointer and calls FUNC. On x86-64 the entry is a plain jump to FUNC, so
// FUNC receives the message pointer in the first argument register unchanged.
// FUNC may be defined in another translation unit (Prologue is in libOPENR).
#ifndef apsys_h_DEFINED
#define apsys_h_DEFINED

#if defined(__x86_64__)
#define GEN_ENTRY(ENTRYNAME, FUNNAME)                                          \
    extern "C" void ENTRYNAME();                                               \
    __asm__(".pushsection .text\n"                                             \
            "\t.globl " #ENTRYNAME "\n"                                        \
            "\t.type " #ENTRYNAME ",@function\n"                               \
            #ENTRYNAME ":\n"                                                   \
            "\tjmp " #FUNNAME "@PLT\n"                                         \
            "\t.size " #ENTRYNAME ",.-" #ENTRYNAME "\n"                        \
            ".popsection\n")
#else
#error "apsys.h: GEN_ENTRY is only provided for x86-64 hosts"
#endif

extern "C" int apsysWrite(int fno, const void* buf, int size);
extern "C" int apsysRead(int fno, void* buf, int size);
extern "C" void apsysPut(const char* str);
extern "C" void apsysPutHex(unsigned int);

#endif /* apsys_h_DEFINED */
