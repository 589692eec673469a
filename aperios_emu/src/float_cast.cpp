// Robot code's float to integer conversions, checked as the robot's FPU checks them.
//
// The SDK's compilers build robot code with -fsanitize=float-cast-overflow: every
// conversion to an integer type whose value C leaves undefined calls the handlers below
// (the names and records are the sanitizer runtime's ABI, as GCC and Clang emit them). They
// decide whether the robot would have trapped (aperios/fpu.h: RobotConversionTraps) and if
// so end the run as the robot's exception monitor does; otherwise the conversion goes on
// with the host's result.
#include <ucontext.h>

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "aperios/crash.h"
#include "aperios/fpu.h"

namespace {

// The sanitizer's records.
struct TypeDescriptor {
    std::uint16_t kind;  // 0 integer, 1 float
    std::uint16_t info;  // integer: log2(bits) << 1 | signed; float: bits
    char name[1];        // 'unsigned int', with the quotes
};

struct SourceLocation {
    const char* file;
    std::uint32_t line;
    std::uint32_t column;
};

// The record with a source location (GCC 9 on, Clang); the one before had only the types.
struct FloatCastData {
    SourceLocation location;
    const TypeDescriptor* from;
    const TypeDescriptor* to;
};
struct FloatCastDataWithoutLocation {
    const TypeDescriptor* from;
    const TypeDescriptor* to;
};

// Whether data is the old record: its first word then points at a type descriptor (a small
// kind and a quoted name), not at a file name.
bool IsWithoutLocation(const void* data) {
    const auto* first = *static_cast<const unsigned char* const*>(data);
    return first != nullptr && first[0] <= 1 && first[1] == 0 && first[4] == '\'';
}

double ValueOf(const TypeDescriptor* from, std::uintptr_t handle) {
    const int bits = from->info;
    if (bits == 32) {
        float f;
        std::uint32_t v = static_cast<std::uint32_t>(handle);
        std::memcpy(&f, &v, 4);
        return f;
    }
    if (bits == 64) {
        double d;
        std::memcpy(&d, &handle, 8);
        return d;
    }
    // Wider than a word: passed by address.
    return static_cast<double>(*reinterpret_cast<const long double*>(handle));
}

void Check(void* data, std::uintptr_t handle, void* caller) {
    const TypeDescriptor* from;
    const TypeDescriptor* to;
    const SourceLocation* location = nullptr;
    if (IsWithoutLocation(data)) {
        const auto* d = static_cast<const FloatCastDataWithoutLocation*>(data);
        from = d->from;
        to = d->to;
    } else {
        const auto* d = static_cast<const FloatCastData*>(data);
        from = d->from;
        to = d->to;
        location = &d->location;
    }
    if (from->kind != 1 || to->kind != 0) return;
    const double value = ValueOf(from, handle);
    const int to_bits = 1 << (to->info >> 1);
    const bool to_signed = (to->info & 1) != 0;
    if (!aperios::RobotConversionTraps(value, to_bits, to_signed, to->name)) return;
    char detail[512];
    if (location != nullptr && location->file != nullptr) {
        std::snprintf(detail, sizeof(detail), "%g to %s at %s:%u:%u", value, to->name,
                      location->file, location->line, location->column);
    } else {
        std::snprintf(detail, sizeof(detail), "%g to %s", value, to->name);
    }
    // The registers as they are here, the program counter at the conversion's call.
    ucontext_t uc;
    getcontext(&uc);
#if defined(__x86_64__)
    uc.uc_mcontext.gregs[REG_RIP] = reinterpret_cast<greg_t>(caller);
#else
    (void)caller;
#endif
    aperios::ReportFpuException("conversion out of range", detail, &uc);
}

}  // namespace

extern "C" {

__attribute__((visibility("default"), noinline)) void __ubsan_handle_float_cast_overflow(
    void* data, void* value) {
    Check(data, reinterpret_cast<std::uintptr_t>(value), __builtin_return_address(0));
}

__attribute__((visibility("default"), noinline)) void __ubsan_handle_float_cast_overflow_abort(
    void* data, void* value) {
    Check(data, reinterpret_cast<std::uintptr_t>(value), __builtin_return_address(0));
}

}  // extern "C"
