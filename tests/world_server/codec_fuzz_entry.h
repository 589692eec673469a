// The codec's fuzz entry point, shared by the libFuzzer target (clang builds) and the seeded
// GoogleTest that runs it under g++. It feeds the bytes to a Decoder in pieces whose size the
// input's first byte picks (the stream is the rest), and checks that every message decoded encodes
// back to a frame that decodes to the same message, that every failure comes with a reason, and
// that the world's check of a RobotTick (input_check.h) takes whatever the decoder lets through.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <cstdio>

#include "world/input_check.h"
#include "world/protocol.h"

namespace world_test {

// What one run saw, so the GoogleTest can check that the inputs reached both outcomes.
struct FuzzOutcome {
    int messages = 0;
    bool failed = false;
};

inline void FuzzCheck(bool condition, const char* what) {
    if (!condition) {
        std::fprintf(stderr, "codec fuzz: %s\n", what);
        std::abort();
    }
}

inline FuzzOutcome FuzzCodecOnce(const uint8_t* data, size_t size) {
    FuzzOutcome outcome;
    if (size == 0) return outcome;
    size_t chunk = data[0] % 17 + 1;
    ++data;
    --size;
    world::Decoder decoder;
    for (size_t offset = 0; offset < size && !decoder.Failed(); offset += chunk) {
        size_t piece = offset + chunk <= size ? chunk : size - offset;
        decoder.Feed(data + offset, piece);
        while (std::optional<world::Message> message = decoder.Next()) {
            ++outcome.messages;
            std::vector<uint8_t> frame = world::EncodeFrame(*message);
            FuzzCheck(frame.size() <= world::FRAME_HEADER_SIZE + world::MaxPayloadSize(frame[4]),
                      "re-encoded frame over the limit");
            auto again = world::DecodePayload(frame[4], frame.data() + world::FRAME_HEADER_SIZE,
                                              frame.size() - world::FRAME_HEADER_SIZE);
            FuzzCheck(std::holds_alternative<world::Message>(again), "re-encoded frame fails");
            FuzzCheck(std::get<world::Message>(again) == *message, "round trip changed it");
            // What the world host does next with a robot's tick: the check against the model.
            if (const auto* tick = std::get_if<world::RobotTick>(&*message)) {
                const std::optional<std::string> bad = world::CheckRobotTick(*tick, 0.0, 0.0);
                FuzzCheck(!bad || !bad->empty(), "a refused RobotTick without a reason");
            }
        }
    }
    if (decoder.Failed()) {
        outcome.failed = true;
        FuzzCheck(!decoder.Error()->reason.empty(), "an error without a reason");
        FuzzCheck(!decoder.Next().has_value(), "a message after an error");
    }
    return outcome;
}

}  // namespace world_test
