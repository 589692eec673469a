// elf_hash.cpp: checks and rebuilds the dynamic symbol hash tables of an ELF64
// image whose symbol names were patched after linking (see elf_hash.h).
#include "aperios/elf_hash.h"

#include <elf.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>

namespace aperios {
namespace {

std::uint32_t GnuHash(const char* name) {
    std::uint32_t h = 5381;
    for (const unsigned char* p = reinterpret_cast<const unsigned char*>(name); *p; ++p) {
        h = h * 33 + *p;
    }
    return h;
}

std::uint32_t SysvHash(const char* name) {
    std::uint32_t h = 0;
    for (const unsigned char* p = reinterpret_cast<const unsigned char*>(name); *p; ++p) {
        h = (h << 4) + *p;
        std::uint32_t g = h & 0xf0000000u;
        if (g != 0) h ^= g >> 24;
        h &= ~g;
    }
    return h;
}

// Bounds-checked access to the image.
class Image {
public:
    explicit Image(std::vector<unsigned char>* bytes) : m_bytes(bytes) {}

    bool Has(std::uint64_t offset, std::uint64_t size) const {
        return offset <= m_bytes->size() && size <= m_bytes->size() - offset;
    }
    template <class T>
    T Read(std::uint64_t offset) const {
        T value;
        std::memcpy(&value, m_bytes->data() + offset, sizeof value);
        return value;
    }
    template <class T>
    void Write(std::uint64_t offset, T value) {
        std::memcpy(m_bytes->data() + offset, &value, sizeof value);
    }
    // The NUL-terminated string at offset, or nullptr when it runs off the end.
    const char* String(std::uint64_t offset, std::uint64_t limit) const {
        if (offset >= limit || limit > m_bytes->size()) return nullptr;
        const void* end = std::memchr(m_bytes->data() + offset, 0, limit - offset);
        return end != nullptr ? reinterpret_cast<const char*>(m_bytes->data() + offset) : nullptr;
    }

private:
    std::vector<unsigned char>* m_bytes;
};

// The file offset of a virtual address, through the PT_LOAD segments.
std::optional<std::uint64_t> FileOffset(const Image& image, const Elf64_Ehdr& header,
                                        std::uint64_t address) {
    for (int i = 0; i < header.e_phnum; ++i) {
        auto phdr = image.Read<Elf64_Phdr>(header.e_phoff + std::uint64_t(i) * header.e_phentsize);
        if (phdr.p_type != PT_LOAD) continue;
        if (address >= phdr.p_vaddr && address < phdr.p_vaddr + phdr.p_filesz) {
            return phdr.p_offset + (address - phdr.p_vaddr);
        }
    }
    return std::nullopt;
}

struct Symbols {
    std::uint64_t symtab = 0;  // file offsets
    std::uint64_t strtab = 0;
    std::uint64_t strsz = 0;
    std::uint64_t count = 0;
    std::optional<std::uint64_t> gnu_hash;
    std::optional<std::uint64_t> sysv_hash;
};

const char* Name(const Image& image, const Symbols& s, std::uint64_t index) {
    auto sym = image.Read<Elf64_Sym>(s.symtab + index * sizeof(Elf64_Sym));
    return image.String(s.strtab + sym.st_name, s.strtab + s.strsz);
}

// The number of dynamic symbols: the SysV table's nchain, or the end of the
// last GNU hash chain.
std::optional<std::uint64_t> CountSymbols(const Image& image, const Symbols& s) {
    if (s.sysv_hash && image.Has(*s.sysv_hash, 8)) {
        return image.Read<std::uint32_t>(*s.sysv_hash + 4);
    }
    if (!s.gnu_hash || !image.Has(*s.gnu_hash, 16)) return std::nullopt;
    std::uint64_t at = *s.gnu_hash;
    auto nbuckets = image.Read<std::uint32_t>(at);
    auto symoffset = image.Read<std::uint32_t>(at + 4);
    auto bloom_size = image.Read<std::uint32_t>(at + 8);
    std::uint64_t buckets = at + 16 + std::uint64_t(bloom_size) * 8;
    std::uint64_t chains = buckets + std::uint64_t(nbuckets) * 4;
    if (!image.Has(buckets, std::uint64_t(nbuckets) * 4)) return std::nullopt;
    std::uint32_t last = 0;
    for (std::uint32_t b = 0; b < nbuckets; ++b) {
        last = std::max(last, image.Read<std::uint32_t>(buckets + b * 4));
    }
    if (last < symoffset) return symoffset;
    for (std::uint64_t i = last;; ++i) {
        std::uint64_t link = chains + (i - symoffset) * 4;
        if (!image.Has(link, 4)) return std::nullopt;
        if (image.Read<std::uint32_t>(link) & 1) return i + 1;
    }
}

bool GnuTableMatches(const Image& image, const Symbols& s) {
    std::uint64_t at = *s.gnu_hash;
    auto nbuckets = image.Read<std::uint32_t>(at);
    auto symoffset = image.Read<std::uint32_t>(at + 4);
    auto bloom_size = image.Read<std::uint32_t>(at + 8);
    auto bloom_shift = image.Read<std::uint32_t>(at + 12);
    if (nbuckets == 0 || bloom_size == 0) return false;
    std::uint64_t bloom = at + 16;
    std::uint64_t chains = bloom + std::uint64_t(bloom_size) * 8 + std::uint64_t(nbuckets) * 4;
    for (std::uint64_t i = symoffset; i < s.count; ++i) {
        const char* name = Name(image, s, i);
        if (name == nullptr) return false;
        std::uint32_t h = GnuHash(name);
        if ((image.Read<std::uint32_t>(chains + (i - symoffset) * 4) | 1) != (h | 1)) return false;
        std::uint64_t word = image.Read<std::uint64_t>(bloom + ((h / 64) % bloom_size) * 8);
        std::uint64_t bits = (std::uint64_t(1) << (h % 64)) |
                             (std::uint64_t(1) << ((h >> bloom_shift) % 64));
        if ((word & bits) != bits) return false;
        // Symbols are sorted by bucket: a symbol's bucket is never below its predecessor's.
        if (i > symoffset) {
            const char* previous = Name(image, s, i - 1);
            if (previous == nullptr || GnuHash(previous) % nbuckets > h % nbuckets) return false;
        }
    }
    return true;
}

void RebuildGnuTable(Image* image, const Symbols& s) {
    std::uint64_t at = *s.gnu_hash;
    auto symoffset = image->Read<std::uint32_t>(at + 4);
    auto bloom_size = image->Read<std::uint32_t>(at + 8);
    image->Write<std::uint32_t>(at, 1);  // one bucket: every symbol, in order
    std::uint64_t bloom = at + 16;
    for (std::uint32_t w = 0; w < bloom_size; ++w) image->Write<std::uint64_t>(bloom + w * 8, ~0ull);
    std::uint64_t bucket = bloom + std::uint64_t(bloom_size) * 8;
    image->Write<std::uint32_t>(bucket, s.count > symoffset ? symoffset : 0);
    std::uint64_t chains = bucket + 4;
    for (std::uint64_t i = symoffset; i < s.count; ++i) {
        std::uint32_t h = GnuHash(Name(*image, s, i)) & ~1u;
        if (i + 1 == s.count) h |= 1;
        image->Write<std::uint32_t>(chains + (i - symoffset) * 4, h);
    }
}

bool SysvTableMatches(const Image& image, const Symbols& s) {
    std::uint64_t at = *s.sysv_hash;
    auto nbucket = image.Read<std::uint32_t>(at);
    if (nbucket == 0) return false;
    std::uint64_t buckets = at + 8;
    std::uint64_t chains = buckets + std::uint64_t(nbucket) * 4;
    for (std::uint64_t i = 1; i < s.count; ++i) {
        const char* name = Name(image, s, i);
        if (name == nullptr) return false;
        // Walk the symbol's bucket; it must be there.
        std::uint32_t j = image.Read<std::uint32_t>(buckets + (SysvHash(name) % nbucket) * 4);
        std::uint64_t steps = 0;
        while (j != 0 && j != i && j < s.count && ++steps <= s.count) {
            j = image.Read<std::uint32_t>(chains + std::uint64_t(j) * 4);
        }
        if (j != i) return false;
    }
    return true;
}

void RebuildSysvTable(Image* image, const Symbols& s) {
    std::uint64_t at = *s.sysv_hash;
    auto nbucket = image->Read<std::uint32_t>(at);
    std::uint64_t buckets = at + 8;
    std::uint64_t chains = buckets + std::uint64_t(nbucket) * 4;
    for (std::uint32_t b = 0; b < nbucket; ++b) image->Write<std::uint32_t>(buckets + b * 4, 0);
    for (std::uint64_t i = 0; i < s.count; ++i) image->Write<std::uint32_t>(chains + i * 4, 0);
    for (std::uint64_t i = 1; i < s.count; ++i) {
        std::uint64_t bucket = buckets + (SysvHash(Name(*image, s, i)) % nbucket) * 4;
        image->Write<std::uint32_t>(chains + i * 4, image->Read<std::uint32_t>(bucket));
        image->Write<std::uint32_t>(bucket, static_cast<std::uint32_t>(i));
    }
}

}  // namespace

RehashResult RehashDynamicSymbols(std::vector<unsigned char>* bytes, std::string* error) {
    Image image(bytes);
    if (!image.Has(0, sizeof(Elf64_Ehdr))) {
        *error = "too short for an ELF header";
        return RehashResult::MALFORMED;
    }
    auto header = image.Read<Elf64_Ehdr>(0);
    if (std::memcmp(header.e_ident, ELFMAG, SELFMAG) != 0 ||
        header.e_ident[EI_CLASS] != ELFCLASS64 || header.e_ident[EI_DATA] != ELFDATA2LSB ||
        header.e_phentsize != sizeof(Elf64_Phdr) ||
        !image.Has(header.e_phoff, std::uint64_t(header.e_phnum) * sizeof(Elf64_Phdr))) {
        *error = "not a 64-bit little-endian ELF object";
        return RehashResult::MALFORMED;
    }
    std::optional<Elf64_Phdr> dynamic;
    for (int i = 0; i < header.e_phnum; ++i) {
        auto phdr = image.Read<Elf64_Phdr>(header.e_phoff + std::uint64_t(i) * sizeof(Elf64_Phdr));
        if (phdr.p_type == PT_DYNAMIC) dynamic = phdr;
    }
    if (!dynamic) return RehashResult::UNCHANGED;  // a static object: nothing is looked up
    if (!image.Has(dynamic->p_offset, dynamic->p_filesz)) {
        *error = "the dynamic section lies outside the file";
        return RehashResult::MALFORMED;
    }

    Symbols s;
    std::optional<std::uint64_t> symtab, strtab, gnu, sysv;
    for (std::uint64_t at = dynamic->p_offset; at + sizeof(Elf64_Dyn) <= dynamic->p_offset +
                                                                            dynamic->p_filesz;
         at += sizeof(Elf64_Dyn)) {
        auto dyn = image.Read<Elf64_Dyn>(at);
        if (dyn.d_tag == DT_NULL) break;
        if (dyn.d_tag == DT_SYMTAB) symtab = FileOffset(image, header, dyn.d_un.d_ptr);
        if (dyn.d_tag == DT_STRTAB) strtab = FileOffset(image, header, dyn.d_un.d_ptr);
        if (dyn.d_tag == DT_STRSZ) s.strsz = dyn.d_un.d_val;
        if (dyn.d_tag == DT_GNU_HASH) gnu = FileOffset(image, header, dyn.d_un.d_ptr);
        if (dyn.d_tag == DT_HASH) sysv = FileOffset(image, header, dyn.d_un.d_ptr);
    }
    if (!symtab || !strtab || (!gnu && !sysv)) return RehashResult::UNCHANGED;
    s.symtab = *symtab;
    s.strtab = *strtab;
    s.gnu_hash = gnu;
    s.sysv_hash = sysv;
    std::optional<std::uint64_t> count = CountSymbols(image, s);
    if (!count || !image.Has(s.symtab, *count * sizeof(Elf64_Sym)) ||
        !image.Has(s.strtab, s.strsz)) {
        *error = "the dynamic symbol table lies outside the file";
        return RehashResult::MALFORMED;
    }
    s.count = *count;
    for (std::uint64_t i = 0; i < s.count; ++i) {
        if (Name(image, s, i) == nullptr) {
            *error = "a dynamic symbol's name lies outside its string table";
            return RehashResult::MALFORMED;
        }
    }
    if (s.gnu_hash) {
        std::uint64_t at = *s.gnu_hash;
        if (!image.Has(at, 16)) {
            *error = "the GNU hash table lies outside the file";
            return RehashResult::MALFORMED;
        }
        auto nbuckets = image.Read<std::uint32_t>(at);
        auto symoffset = image.Read<std::uint32_t>(at + 4);
        auto bloom_size = image.Read<std::uint32_t>(at + 8);
        std::uint64_t size = 16 + std::uint64_t(bloom_size) * 8 + std::uint64_t(nbuckets) * 4 +
                             (s.count > symoffset ? (s.count - symoffset) * 4 : 0);
        if (!image.Has(at, size) || nbuckets == 0) {
            *error = "the GNU hash table lies outside the file";
            return RehashResult::MALFORMED;
        }
    }
    if (s.sysv_hash) {
        std::uint64_t at = *s.sysv_hash;
        if (!image.Has(at, 8) ||
            !image.Has(at, 8 + (std::uint64_t(image.Read<std::uint32_t>(at)) + s.count) * 4)) {
            *error = "the SysV hash table lies outside the file";
            return RehashResult::MALFORMED;
        }
    }

    RehashResult result = RehashResult::UNCHANGED;
    if (s.gnu_hash && !GnuTableMatches(image, s)) {
        RebuildGnuTable(&image, s);
        result = RehashResult::REPAIRED;
    }
    if (s.sysv_hash && !SysvTableMatches(image, s)) {
        RebuildSysvTable(&image, s);
        result = RehashResult::REPAIRED;
    }
    return result;
}

}  // namespace aperios
