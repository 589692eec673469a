// libFuzzer target for the world protocol's decoder (built with clang only):
// build/tests/world_codec_fuzz [corpus dir] runs it.
#include "world_server/codec_fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    world_test::FuzzCodecOnce(data, size);
    return 0;
}
