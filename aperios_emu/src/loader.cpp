// The object loader: gzip, memfd, dlopen, ObjectEntryTable.
#include "aperios/loader.h"

#include "aperios/elf_hash.h"
#include "aperios/fpu.h"

#include <ObjectEntryTable.h>
#include <dlfcn.h>
#include <elf.h>
#include <sys/mman.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

namespace aperios {

namespace {

bool ReadFile(const std::filesystem::path& path, std::vector<unsigned char>* bytes) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    bytes->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return true;
}

// No object of a 2004 robot program comes near this (the ERS-210 had 32 MB of memory); more
// inflated from a .BIN is a damaged file or a gzip bomb.
constexpr size_t MAX_INFLATED_BYTES = 64 * 1024 * 1024;

// Why bytes are not a whole ELF shared object for this host, or "" when they are. dlopen maps
// what the headers promise; a file cut short maps pages past its end, and touching them is a
// SIGBUS inside the loader, so the headers are checked against the size first.
std::string CheckElf(const std::vector<unsigned char>& bytes) {
    const size_t size = bytes.size();
    if (size < sizeof(Elf64_Ehdr)) return "truncated: shorter than an ELF header";
    Elf64_Ehdr header;
    std::memcpy(&header, bytes.data(), sizeof(header));
    if (header.e_ident[EI_CLASS] != ELFCLASS64 || header.e_machine != EM_X86_64) {
        return "not a 64-bit x86 object (built for another machine?)";
    }
    auto within = [size](uint64_t offset, uint64_t length) {
        return offset <= size && length <= size - offset;
    };
    const std::string cut = "truncated: " + std::to_string(size) + " bytes, but its ";
    if (header.e_phentsize != sizeof(Elf64_Phdr) ||
        !within(header.e_phoff, uint64_t{header.e_phnum} * sizeof(Elf64_Phdr))) {
        return cut + "program headers lie past the end";
    }
    for (unsigned i = 0; i < header.e_phnum; ++i) {
        Elf64_Phdr segment;
        std::memcpy(&segment, bytes.data() + header.e_phoff + i * sizeof(Elf64_Phdr),
                    sizeof(segment));
        if (segment.p_type == PT_LOAD && !within(segment.p_offset, segment.p_filesz)) {
            return cut + "segment " + std::to_string(i) + " ends at byte " +
                   std::to_string(segment.p_offset + segment.p_filesz);
        }
    }
    if (header.e_shoff != 0) {
        if (header.e_shentsize != sizeof(Elf64_Shdr) ||
            !within(header.e_shoff, uint64_t{header.e_shnum} * sizeof(Elf64_Shdr))) {
            return cut + "section headers lie past the end";
        }
        for (unsigned i = 0; i < header.e_shnum; ++i) {
            Elf64_Shdr section;
            std::memcpy(&section, bytes.data() + header.e_shoff + i * sizeof(Elf64_Shdr),
                        sizeof(section));
            if (section.sh_type != SHT_NOBITS && !within(section.sh_offset, section.sh_size)) {
                return cut + "section " + std::to_string(i) + " ends at byte " +
                       std::to_string(section.sh_offset + section.sh_size);
            }
        }
    }
    return "";
}

const char* const STUB_PREFIXES[][2] = {
    {"_controlstub", "Control"}, {"_readystub", "Ready"}, {"_connectstub", "Connect"},
    {"_notifystub", "Notify"},   {"_hookstub", "Hook"},
};

}  // namespace

bool IsGzip(const std::vector<unsigned char>& bytes) {
    return bytes.size() >= 2 && bytes[0] == 0x1f && bytes[1] == 0x8b;
}

bool Gunzip(const std::vector<unsigned char>& in, std::vector<unsigned char>* out,
            std::string* error) {
    z_stream z;
    std::memset(&z, 0, sizeof(z));
    if (inflateInit2(&z, 16 + MAX_WBITS) != Z_OK) {
        *error = "cannot start zlib";
        return false;
    }
    z.next_in = const_cast<unsigned char*>(in.data());
    z.avail_in = static_cast<uInt>(in.size());
    out->resize(std::min(in.size() * 4 + 4096, MAX_INFLATED_BYTES));
    int rc = Z_OK;
    while (rc == Z_OK) {
        if (z.total_out == out->size()) {
            if (out->size() >= MAX_INFLATED_BYTES) {
                inflateEnd(&z);
                out->clear();
                *error = "inflates to more than " + std::to_string(MAX_INFLATED_BYTES >> 20) +
                         " MiB (a damaged file or a gzip bomb)";
                return false;
            }
            out->resize(std::min(out->size() * 2, MAX_INFLATED_BYTES));
        }
        z.next_out = out->data() + z.total_out;
        z.avail_out = static_cast<uInt>(out->size() - z.total_out);
        rc = inflate(&z, Z_NO_FLUSH);
        if (rc == Z_BUF_ERROR && z.avail_in == 0) break;
        if (rc == Z_BUF_ERROR) rc = Z_OK;
    }
    out->resize(z.total_out);
    inflateEnd(&z);
    if (rc != Z_STREAM_END) {
        *error = std::string("corrupt or truncated gzip data (") + (z.msg ? z.msg : "zlib") + ")";
        return false;
    }
    return true;
}

std::string EntryName(Selector selector, const char* symbol) {
    static const char* const HOOKS[] = {"Init", "Start", "Stop", "Destroy"};
    if (selector < 4) return HOOKS[selector];
    if (symbol == nullptr || *symbol == 0) return "selector " + std::to_string(selector);
    std::string s = symbol;
    for (const auto& prefix : STUB_PREFIXES) {
        size_t n = std::strlen(prefix[0]);
        if (s.compare(0, n, prefix[0]) == 0)
            return std::string(prefix[1]) + "[" + s.substr(n) + "]";
    }
    // Extra entries are _<Func>stub.
    if (s.size() > 5 && s[0] == '_' && s.compare(s.size() - 4, 4, "stub") == 0) {
        return s.substr(1, s.size() - 5);
    }
    return s;
}

LoadResult LoadObject(Kernel& kernel, const std::filesystem::path& host_file,
                      const std::string& robot_path) {
    LoadResult result;
    std::vector<unsigned char> bytes;
    if (!ReadFile(host_file, &bytes)) {
        result.error = "cannot read " + host_file.string();
        return result;
    }
    if (IsGzip(bytes)) {
        std::vector<unsigned char> inflated;
        if (!Gunzip(bytes, &inflated, &result.error)) return result;
        bytes.swap(inflated);
    }
    if (bytes.size() < 4 || std::memcmp(bytes.data(),
                                        "\x7f"
                                        "ELF",
                                        4) != 0) {
        result.error = host_file.string() + " is not an object built by mkbin (no ELF header)";
        return result;
    }
    if (std::string bad = CheckElf(bytes); !bad.empty()) {
        result.error = host_file.string() + ": " + bad;
        return result;
    }

    // A BIN whose names were patched after linking (Tekkotsu's strswap) needs its symbol
    // hash tables made to match the names again, or its own symbols are not found.
    std::string rehash_error;
    if (RehashDynamicSymbols(&bytes, &rehash_error) == RehashResult::MALFORMED) {
        result.error = host_file.string() + ": " + rehash_error;
        return result;
    }

    std::string stem = host_file.stem().string();
    int fd = memfd_create(stem.c_str(), MFD_CLOEXEC);
    if (fd < 0) {
        result.error = std::string("memfd_create failed: ") + std::strerror(errno);
        return result;
    }
    size_t written = 0;
    while (written < bytes.size()) {
        ssize_t n = write(fd, bytes.data() + written, bytes.size() - written);
        if (n <= 0) {
            close(fd);
            result.error = std::string("cannot stage object: ") + std::strerror(errno);
            return result;
        }
        written += static_cast<size_t>(n);
    }

    OID oid = kernel.AddObject(stem, robot_path);
    OID saved = kernel.Current();
    const char* saved_entry = kernel.CurrentEntryName();
    kernel.SetCurrent(oid, "(global constructors, at load)");
    int flags = RTLD_NOW | RTLD_LOCAL;
#if !defined(__SANITIZE_ADDRESS__)
    // The sanitizer runtimes refuse RTLD_DEEPBIND; RTLD_LOCAL alone still
    // keeps objects apart, since no object's symbols enter the global scope.
    flags |= RTLD_DEEPBIND;
#endif
    std::string fd_path = "/proc/self/fd/" + std::to_string(fd);
    void* handle = nullptr;
    {
        // Its global constructors are robot code, under the robot's floating-point traps;
        // the dynamic loader around them does no floating point.
        RobotFpuMode fpu;
        handle = dlopen(fd_path.c_str(), flags);
    }
    kernel.SetCurrent(saved, saved_entry);
    // The descriptor stays open for the life of the process: dlopen knows a
    // library by its path, and a reused descriptor number would make the
    // next object's path equal to this one's.
    if (handle == nullptr) close(fd);
    if (handle == nullptr) {
        result.error = std::string("cannot load: ") + dlerror();
        return result;
    }

    kernel.Object(oid)->image = fd_path;
    if (auto* ocf_name = static_cast<const char*>(dlsym(handle, "aibo_ocf_name"))) {
        kernel.RenameObject(oid, ocf_name);
    }
    // Two objects of one name would register the same services: the same object listed
    // under a second file name, most likely.
    for (OID other : kernel.Objects()) {
        const ObjectInfo* info = kernel.Object(other);
        if (other != oid && info->name == kernel.Object(oid)->name) {
            result.error = "is object " + info->name + " again, already loaded from " + info->file;
            return result;
        }
    }
    auto* table = static_cast<ObjectEntry*>(dlsym(handle, "ObjectEntryTable"));
    if (table == nullptr) {
        result.error = "has no ObjectEntryTable (build it with stubgen2, or write its stub)";
        return result;
    }
    const int MAX_ENTRIES = 4096;
    int count = 0;
    for (; count < MAX_ENTRIES && table[count].selector != UNDEF; ++count) {
        Dl_info info;
        const char* symbol = nullptr;
        void* address = reinterpret_cast<void*>(table[count].entry);
        // An entry must be code of this object: anything else (a stray 0x1234) would crash the
        // first message, and the crash report with it, at an address no backtrace can name.
        if (dladdr(address, &info) == 0 || info.dli_fname == nullptr || fd_path != info.dli_fname) {
            char where[32];
            std::snprintf(where, sizeof(where), "%p", address);
            result.error = "ObjectEntryTable entry " + std::to_string(count) + " (selector " +
                           std::to_string(table[count].selector) + ") points at " + where +
                           ", outside the object";
            return result;
        }
        symbol = info.dli_sname;
        kernel.SetEntry(oid, table[count].selector, reinterpret_cast<EntryFn>(table[count].entry),
                        EntryName(table[count].selector, symbol));
    }
    if (count == MAX_ENTRIES) {
        result.error = "ObjectEntryTable has no {UNDEF, ENTRY_UNDEF} end";
        return result;
    }
    result.ok = true;
    result.oid = oid;
    return result;
}

}  // namespace aperios
