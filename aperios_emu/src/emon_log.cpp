// EMON.LOG in the exception monitor's format, filled with the emulator's values.
#include "aperios/emon_log.h"

#include <dlfcn.h>
#include <sys/syscall.h>
#include <ucontext.h>
#include <unistd.h>

#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "aperios/kernel.h"

namespace aperios {

namespace {

// Output through one fixed buffer, flushed with write(2).
class Out {
public:
    explicit Out(int fd) : m_fd(fd) {}
    ~Out() { Flush(); }
    Out(const Out&) = delete;
    Out& operator=(const Out&) = delete;

    void Printf(const char* format, ...) __attribute__((format(printf, 2, 3))) {
        char line[512];
        va_list args;
        va_start(args, format);
        int n = std::vsnprintf(line, sizeof(line), format, args);
        va_end(args);
        if (n <= 0) return;
        size_t len = static_cast<size_t>(n) < sizeof(line) ? static_cast<size_t>(n)
                                                           : sizeof(line) - 1;
        if (m_used + len > sizeof(m_buffer)) Flush();
        std::memcpy(m_buffer + m_used, line, len);
        m_used += len;
    }

    void Flush() {
        const char* p = m_buffer;
        while (m_used > 0) {
            ssize_t w = write(m_fd, p, m_used);
            if (w <= 0) break;
            p += w;
            m_used -= static_cast<size_t>(w);
        }
        m_used = 0;
    }

private:
    int m_fd;
    char m_buffer[8192];
    size_t m_used = 0;
};

const char* const UNKNOWN = "----------";

unsigned long OidValue(const OID& oid) {
    return static_cast<unsigned long>(reinterpret_cast<std::uintptr_t>(oid.GetAddress()));
}

// Where an object's code is loaded: the mapping that holds one of its entries.
unsigned long ExecSpace(const ObjectInfo& object) {
    for (const auto& [selector, entry] : object.entries) {
        Dl_info info;
        if (entry.fn != nullptr && dladdr(reinterpret_cast<void*>(entry.fn), &info) != 0) {
            return static_cast<unsigned long>(reinterpret_cast<std::uintptr_t>(info.dli_fbase));
        }
    }
    return 0;
}

const mcontext_t* Machine(const EmonFault& fault) {
    if (fault.ucontext == nullptr) return nullptr;
    return &static_cast<const ucontext_t*>(fault.ucontext)->uc_mcontext;
}

unsigned long Register(const EmonFault& fault, int index) {
#if defined(__x86_64__)
    const mcontext_t* m = Machine(fault);
    return m != nullptr ? static_cast<unsigned long>(m->gregs[index]) : 0;
#else
    (void)fault;
    (void)index;
    return 0;
#endif
}

void Hex(char* out, size_t size, bool known, unsigned long value) {
    if (known) {
        std::snprintf(out, size, "0x%08lx", value);
    } else {
        std::snprintf(out, size, "%s", UNKNOWN);
    }
}

// The `exception` command: [exception info], [object info], [register dump], the code.
void Exception(Out& out, const EmonFault& fault, const Kernel* k, unsigned long pc) {
    const bool have_context = Machine(fault) != nullptr;
    const ObjectInfo* object = k != nullptr ? k->CurrentObject() : nullptr;
    char badvaddr[32], epc[32], context[32];
    Hex(badvaddr, sizeof(badvaddr), fault.has_badvaddr, fault.badvaddr);
    Hex(epc, sizeof(epc), have_context, pc);
    Hex(context, sizeof(context), object != nullptr, object ? OidValue(object->oid) : 0);
    out.Printf("mCOOP exception\n");
    out.Printf("[exception info]\n");
    out.Printf("   time stamp: 0x%016llx\n",
               static_cast<unsigned long long>(k != nullptr ? k->Now() : 0));
    out.Printf("   status:$12: %s, cause:$13: 0x%08x\n", UNKNOWN,
               static_cast<unsigned>(fault.exception_code) << 2);
    out.Printf(" badvaddr: $8: %s,   epc:$14: %s\n", badvaddr, epc);
    out.Printf("[object info]\n");
    out.Printf(" context: %s, state: %s\n", context, UNKNOWN);
    out.Printf(" last context: %s,last thread: %s\n", UNKNOWN, UNKNOWN);
    out.Printf("[register dump] (host x86-64 registers)\n");
#if defined(__x86_64__)
    if (have_context) {
        static const struct {
            const char* name;
            int index;
        } REGS[] = {{"rax", REG_RAX}, {"rbx", REG_RBX}, {"rcx", REG_RCX}, {"rdx", REG_RDX},
                    {"rsi", REG_RSI}, {"rdi", REG_RDI}, {"rbp", REG_RBP}, {"rsp", REG_RSP},
                    {"r8", REG_R8},   {"r9", REG_R9},   {"r10", REG_R10}, {"r11", REG_R11},
                    {"r12", REG_R12}, {"r13", REG_R13}, {"r14", REG_R14}, {"r15", REG_R15},
                    {"rip", REG_RIP}, {"eflags", REG_EFL}};
        const size_t n = sizeof(REGS) / sizeof(REGS[0]);
        for (size_t i = 0; i < n; i += 4) {
            char line[256] = "";
            size_t used = 0;
            for (size_t j = i; j < i + 4 && j < n; ++j) {
                used += static_cast<size_t>(
                    std::snprintf(line + used, sizeof(line) - used, "%s%6s: 0x%016lx",
                                  j == i ? " " : ", ", REGS[j].name, Register(fault, REGS[j].index)));
            }
            out.Printf("%s\n", line);
        }
    } else {
        out.Printf(" %s\n", UNKNOWN);
    }
#else
    out.Printf(" %s\n", UNKNOWN);
#endif
    out.Printf("\n");
    if (fault.fpu_kind != nullptr) {
        out.Printf("exception code: %3d %s (%s)\n", fault.exception_code,
                   EmonExceptionName(fault.exception_code), fault.fpu_kind);
    } else {
        out.Printf("exception code: %3d %s\n", fault.exception_code,
                   EmonExceptionName(fault.exception_code));
    }
}

// The `cp0` command: the system control coprocessor, of which the emulator knows the three
// registers an exception sets.
void Cp0(Out& out, const EmonFault& fault, unsigned long pc) {
    char badvaddr[32], cause[32], epc[32];
    Hex(badvaddr, sizeof(badvaddr), fault.has_badvaddr, fault.badvaddr);
    Hex(cause, sizeof(cause), true, static_cast<unsigned long>(fault.exception_code) << 2);
    Hex(epc, sizeof(epc), Machine(fault) != nullptr, pc);
    const char* grid[8][4][2] = {
        {{"Index", UNKNOWN}, {"Random", UNKNOWN}, {"EntryLo0", UNKNOWN}, {"EntryLo1", UNKNOWN}},
        {{"Context", UNKNOWN}, {"PageMask", UNKNOWN}, {"Wired", UNKNOWN}, {"???", UNKNOWN}},
        {{"BadVAddr", badvaddr}, {"Count", UNKNOWN}, {"EntryHi", UNKNOWN}, {"Compare", UNKNOWN}},
        {{"Status", UNKNOWN}, {"Cause", cause}, {"EPC", epc}, {"PRId", UNKNOWN}},
        {{"Config", UNKNOWN}, {"LLAddr", UNKNOWN}, {"???", UNKNOWN}, {"???", UNKNOWN}},
        {{"XContext", UNKNOWN}, {"???", UNKNOWN}, {"???", UNKNOWN}, {"???", UNKNOWN}},
        {{"???", UNKNOWN}, {"???", UNKNOWN}, {"ECC", UNKNOWN}, {"CacheErr", UNKNOWN}},
        {{"TagLo", UNKNOWN}, {"TagHi", UNKNOWN}, {"ErrorEPC", UNKNOWN}, {"???", UNKNOWN}}};
    out.Printf("\n[system control co-processor registers]\n");
    for (const auto& row : grid) {
        out.Printf("%8s %-10s %8s %-10s %8s %-10s %8s %s\n", row[0][0], row[0][1], row[1][0],
                   row[1][1], row[2][0], row[2][1], row[3][0], row[3][1]);
    }
}

// The `cp1` command. The MIPS floating-point registers do not exist here; fp_csr is the mode
// the robot runs in (FS, round to nearest), with cause E for a floating-point trap.
void Cp1(Out& out, const EmonFault& fault) {
    out.Printf("\n[floating-point general registers]\n");
    for (int i = 0; i < 32; i += 4) {
        out.Printf(" $f%02d: %s $f%02d: %s $f%02d: %s $f%02d: %s\n", i, UNKNOWN, i + 1, UNKNOWN,
                   i + 2, UNKNOWN, i + 3, UNKNOWN);
    }
    constexpr unsigned FCSR_FS = 1u << 24;
    constexpr unsigned FCSR_CAUSE_E = 1u << 17;
    const unsigned fcsr = FCSR_FS | (fault.exception_code == 15 ? FCSR_CAUSE_E : 0u);
    // Bits 17-0: cause E V Z O U I, enables V Z O U I, flags V Z O U I, rounding mode.
    char bits[19];
    const char* letters = "EVZOUIVZOUIVZOUI";
    for (int bit = 17, i = 0; bit >= 2; --bit, ++i) {
        bits[i] = (fcsr & (1u << bit)) ? letters[i] : '-';
    }
    static const char* const ROUNDING[] = {"RN", "RZ", "RP", "RM"};
    std::memcpy(bits + 16, ROUNDING[fcsr & 3u], 2);
    bits[18] = 0;
    out.Printf("[floating-point control registers]\n");
    out.Printf("  $0:fp_eir: %s\n", UNKNOWN);
    out.Printf(" $31:fp_csr: 0x%08x (bit[17-0]: %s)\n", fcsr, bits);
}

// The `objs` command: every object of the kernel.
void Objs(Out& out, const Kernel* k) {
    out.Printf("\n[object list]\n");
    out.Printf("%-22s %-10s %-11s %-10s %-11s %s\n", "Name", "ContextID", "ThreadID",
               "ExecSpcID", "OID", "MetaSpace");
    out.Printf("-------------------------------------------------------------------------------\n");
    if (k == nullptr) return;
    const unsigned long thread = static_cast<unsigned long>(syscall(SYS_gettid));
    for (OID oid : k->Objects()) {
        const ObjectInfo* object = k->Object(oid);
        out.Printf("%-22s 0x%08lx 0x%08lx 0x%08lx 0x%08lx mCOOP\n", object->name.c_str(),
                   OidValue(oid), thread, ExecSpace(*object), OidValue(oid));
    }
}

// The `dstack -max 0x4000 -r 0x40` command: from 0x40 below sp, at most 0x4000 bytes, inside
// the thread's stack.
void Dstack(Out& out, unsigned long sp, std::uintptr_t lo, std::uintptr_t hi) {
    out.Printf("\n[stack info]\n");
    if (sp == 0 || lo == 0 || sp < lo || sp >= hi) {
        out.Printf(" area: %s - %s, sp: 0x%08lx\n", UNKNOWN, UNKNOWN, sp);
        return;
    }
    out.Printf(" area: 0x%08lx - 0x%08lx, sp: 0x%08lx\n", static_cast<unsigned long>(lo),
               static_cast<unsigned long>(hi), sp);
    out.Printf("[stack dump]\n");
    std::uintptr_t from = (sp - 0x40 < lo ? lo : sp - 0x40) & ~static_cast<std::uintptr_t>(15);
    std::uintptr_t to = from + 0x4000 < hi ? from + 0x4000 : hi;
    for (std::uintptr_t a = from; a + 16 <= to; a += 16) {
        std::uint32_t w[4];
        std::memcpy(w, reinterpret_cast<const void*>(a), sizeof(w));
        char text[17];
        const unsigned char* bytes = reinterpret_cast<const unsigned char*>(w);
        for (int i = 0; i < 16; ++i) {
            text[i] = bytes[i] >= 0x20 && bytes[i] < 0x7f ? static_cast<char>(bytes[i]) : '.';
        }
        text[16] = 0;
        out.Printf("%08lx: %08x %08x %08x %08x %s\n", static_cast<unsigned long>(a), w[0], w[1],
                   w[2], w[3], text);
    }
}

}  // namespace

const char* EmonExceptionName(int code) {
    switch (code) {
        case 0: return "Interrupt";
        case 1: return "TLB modification exception";
        case 2: return "TLB exception (load or instruction fetch)";
        case 3: return "TLB exception (store)";
        case 4: return "Address error exception (load or instruction fetch)";
        case 5: return "Address error exception (store)";
        case 6: return "Bus error exception (instruction fetch)";
        case 7: return "Bus error exception (data reference: load or store)";
        case 8: return "Syscall exception";
        case 9: return "Breakpoint exception";
        case 10: return "Reserved instruction exception";
        case 11: return "Coprocessor unusable exception";
        case 12: return "Arithmetic overflow exception";
        case 13: return "Trap exception";
        case 15: return "Floating-point exception";
        default: return "unknown exception";
    }
}

void WriteEmonLog(int fd, const EmonFault& fault, const Kernel* k, std::uintptr_t stack_lo,
                  std::uintptr_t stack_hi) {
#if defined(__x86_64__)
    const unsigned long sp = Register(fault, REG_RSP);
    const unsigned long pc = Register(fault, REG_RIP);
#else
    const unsigned long sp = 0;
    const unsigned long pc = 0;
#endif
    Out out(fd);
    Exception(out, fault, k, pc);
    Cp0(out, fault, pc);
    Cp1(out, fault);
    Objs(out, k);
    Dstack(out, sp, stack_lo, stack_hi);
}

}  // namespace aperios
