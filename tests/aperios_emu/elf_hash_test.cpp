// Tests RehashDynamicSymbols (aperios_emu/src/elf_hash.cpp) on shared objects
// built here with the host compiler, with GNU, SysV and both hash tables, then
// renamed after linking by swapping bytes, as Tekkotsu's strswap does: the
// renamed object does not load as it is, loads once repaired with its symbols
// found under their new names, and an object left alone is left unchanged.
#include "aperios/elf_hash.h"

#include <dlfcn.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::vector<unsigned char> ReadBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<unsigned char>(std::istreambuf_iterator<char>(in),
                                      std::istreambuf_iterator<char>());
}

void WriteBytes(const fs::path& path, const std::vector<unsigned char>& bytes) {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<long>(bytes.size()));
}

// Replaces every occurrence of from with to (the same length), as strswap does.
int Swap(std::vector<unsigned char>* bytes, const std::string& from, const std::string& to) {
    int count = 0;
    for (size_t i = 0; i + from.size() <= bytes->size(); ++i) {
        if (std::equal(from.begin(), from.end(), bytes->begin() + static_cast<long>(i))) {
            std::copy(to.begin(), to.end(), bytes->begin() + static_cast<long>(i));
            ++count;
        }
    }
    return count;
}

class ElfHashTest : public ::testing::TestWithParam<const char*> {
protected:
    void SetUp() override {
        std::string pattern = (fs::temp_directory_path() / "elf_hash_test.XXXXXX").string();
        ASSERT_NE(mkdtemp(pattern.data()), nullptr);
        m_dir = pattern;
        // MMCombo's functions call each other through the PLT, by name, as in a real BIN.
        std::ofstream(m_dir / "combo.cc")
            << "extern \"C\" int MMComboValue() { return 42; }\n"
               "extern \"C\" int MMComboTwice() { return 2 * MMComboValue(); }\n"
               "struct MMCombo { virtual int Run() { return MMComboTwice(); } };\n"
               "extern \"C\" int MMComboRun() { MMCombo c; return c.Run(); }\n";
        std::string command = "g++ -shared -fPIC -O0 -Wl,--hash-style=" + std::string(GetParam()) +
                              " -o " + (m_dir / "combo.so").string() + " " +
                              (m_dir / "combo.cc").string();
        ASSERT_EQ(std::system(command.c_str()), 0) << command;
    }
    void TearDown() override {
        std::error_code ignored;
        fs::remove_all(m_dir, ignored);
    }

    fs::path m_dir;
};

TEST_P(ElfHashTest, AnObjectLeftAloneIsUnchanged) {
    std::vector<unsigned char> bytes = ReadBytes(m_dir / "combo.so");
    std::vector<unsigned char> before = bytes;
    std::string error;
    EXPECT_EQ(aperios::RehashDynamicSymbols(&bytes, &error), aperios::RehashResult::UNCHANGED)
        << error;
    EXPECT_EQ(bytes, before);
}

TEST_P(ElfHashTest, ARenamedObjectLoadsOnceRepaired) {
    std::vector<unsigned char> bytes = ReadBytes(m_dir / "combo.so");
    ASSERT_GE(Swap(&bytes, "MMCombo", "MainObj"), 4);
    fs::path renamed = m_dir / "renamed.so";
    WriteBytes(renamed, bytes);
    bool gnu = std::string(GetParam()) != "sysv";
    if (gnu) {
        // glibc looks symbols up through the GNU table where there is one. (A small SysV
        // table may still find a renamed name by chance: its buckets are long chains.)
        void* broken = dlopen(renamed.c_str(), RTLD_NOW | RTLD_LOCAL);
        bool found_before = broken != nullptr && dlsym(broken, "MainObjValue") != nullptr;
        EXPECT_FALSE(found_before) << "the renamed object was expected not to load as it is";
        if (broken != nullptr) dlclose(broken);
    }

    std::string error;
    aperios::RehashResult result = aperios::RehashDynamicSymbols(&bytes, &error);
    if (gnu) {
        ASSERT_EQ(result, aperios::RehashResult::REPAIRED) << error;
    } else {
        ASSERT_NE(result, aperios::RehashResult::MALFORMED) << error;
    }
    std::vector<unsigned char> repaired = bytes;
    EXPECT_EQ(aperios::RehashDynamicSymbols(&repaired, &error), aperios::RehashResult::UNCHANGED);
    fs::path fixed = m_dir / "fixed.so";
    WriteBytes(fixed, bytes);
    void* handle = dlopen(fixed.c_str(), RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(handle, nullptr) << dlerror();
    auto run = reinterpret_cast<int (*)()>(dlsym(handle, "MainObjRun"));
    ASSERT_NE(run, nullptr);
    EXPECT_EQ(run(), 84);
    EXPECT_EQ(dlsym(handle, "MMComboRun"), nullptr);
    dlclose(handle);
}

INSTANTIATE_TEST_SUITE_P(HashStyles, ElfHashTest, ::testing::Values("gnu", "sysv", "both"));

TEST(ElfHash, NotAnElfObjectIsMalformed) {
    std::vector<unsigned char> bytes(100, 'x');
    std::string error;
    EXPECT_EQ(aperios::RehashDynamicSymbols(&bytes, &error), aperios::RehashResult::MALFORMED);
    EXPECT_FALSE(error.empty());
    std::vector<unsigned char> empty;
    EXPECT_EQ(aperios::RehashDynamicSymbols(&empty, &error), aperios::RehashResult::MALFORMED);
}

}  // namespace
