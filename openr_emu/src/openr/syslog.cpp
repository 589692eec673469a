// osysprint and osyslog: the robot's console, through the kernel.
#include <OPENR/OSyslog.h>

#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <string>

#include "aperios/kernel.h"

namespace {

void Write(const char* text, size_t size) {
    if (aperios::Kernel* k = aperios::ActiveKernel()) {
        k->ConsoleWrite(std::string_view(text, size));
    } else {
        std::fwrite(text, 1, size, stdout);
    }
}

std::string Format(const char* format, va_list args) {
    va_list copy;
    va_copy(copy, args);
    int n = std::vsnprintf(nullptr, 0, format, copy);
    va_end(copy);
    if (n <= 0) return std::string();
    std::string text(static_cast<size_t>(n) + 1, '\0');
    std::vsnprintf(&text[0], text.size(), format, args);
    text.resize(static_cast<size_t>(n));
    return text;
}

}  // namespace

OStatus osysprint(const char* format, ...) {
    if (format == NULL) return oINVALID_ARG;
    va_list args;
    va_start(args, format);
    std::string text = Format(format, args);
    va_end(args);
    Write(text.data(), text.size());
    return oSUCCESS;
}

// The robot prints "[oid:80000043,prio:1] message" and a newline, the message
// cut at osyslogMAX_SIZE characters; the DEBUG priorities print the bare text.
OStatus osyslog(OSyslogPriority priority, const char* format, ...) {
    if (format == NULL) return oINVALID_ARG;
    va_list args;
    va_start(args, format);
    std::string text = Format(format, args);
    va_end(args);
    if (text.size() > osyslogMAX_SIZE) text.resize(osyslogMAX_SIZE);
    if (priority == osyslogDEBUG_NO_NEWLINE) {
        Write(text.data(), text.size());
        return oSUCCESS;
    }
    if (priority == osyslogDEBUG) {
        text += '\n';
        Write(text.data(), text.size());
        return oSUCCESS;
    }
    std::uintptr_t oid = 0;
    if (aperios::Kernel* k = aperios::ActiveKernel()) {
        oid = reinterpret_cast<std::uintptr_t>(k->Current().GetAddress());
    }
    char prefix[64];
    int n = std::snprintf(prefix, sizeof(prefix), "[oid:%08lx,prio:%u] ",
                          static_cast<unsigned long>(oid & 0xffffffffu), priority);
    std::string line(prefix, static_cast<size_t>(n));
    line += text;
    line += '\n';
    Write(line.data(), line.size());
    return oSUCCESS;
}
