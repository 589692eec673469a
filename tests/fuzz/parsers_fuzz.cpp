// libFuzzer target for every parser that reads a file (built with clang only; see
// tests/fuzz/CMakeLists.txt): build/tests/parsers_fuzz [corpus dir] runs it.
#include "fuzz/parsers_fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    fuzz_test::FuzzParsersOnce(data, size);
    return 0;
}
