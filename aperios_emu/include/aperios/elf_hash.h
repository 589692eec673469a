// elf_hash.h: repairs the symbol hash tables of an object whose names were
// patched after linking.
//
// Tekkotsu links one BIN and makes MainObj and MotoObj of it by swapping the
// bytes of "MMCombo" for the new name everywhere in the file (its strswap).
// On the robot the names were only data; in an ELF shared object the dynamic
// symbols are found through hash tables of their names, so a renamed symbol
// no longer hashes to where the table has it and loading fails with
// "undefined symbol". RehashDynamicSymbols checks the tables against the names
// and, where they disagree, rewrites them in place: the SysV table with the
// same buckets, the GNU table as one bucket with an all-ones Bloom filter
// (it needs its symbols sorted by bucket, and the symbols cannot move).
#pragma once

#include <string>
#include <vector>

namespace aperios {

// What RehashDynamicSymbols did.
enum class RehashResult {
    UNCHANGED,  // the tables matched the names (or there are none)
    REPAIRED,   // at least one table was rewritten
    MALFORMED,  // not an ELF64 little-endian object we can read; error says why
};

// Checks and repairs the dynamic symbol hash tables of the ELF image in place.
RehashResult RehashDynamicSymbols(std::vector<unsigned char>* image, std::string* error);

}  // namespace aperios
