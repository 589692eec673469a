// Runs the codec's fuzz entry point, under g++ where libFuzzer is not available, over
// seeded mutations of valid frames and over random bytes: nothing may crash, every decoded
// message must round-trip, every failure must carry a reason, and both outcomes must occur.
#include <gtest/gtest.h>

#include <random>

#include "world_server/codec_fuzz_entry.h"

namespace {

std::vector<std::vector<uint8_t>> SeedFrames() {
    world::Hello hello;
    hello.robot_name = "keeper";
    world::RobotTick tick;
    tick.tick = 5;
    tick.joints = {{1, 100}, {2, -100}};
    tick.contacts = {{1, 2, 3, 4, 5}};
    world::WorldTick world_tick;
    world_tick.others.resize(2);
    world_tick.others[0].joints = {{7, 7}};
    std::vector<std::vector<uint8_t>> seeds;
    for (const world::Message& message :
         {world::Message{hello}, world::Message{world::Welcome{}}, world::Message{tick},
          world::Message{world_tick}, world::Message{world::Bye{"x"}},
          world::Message{world::Reject{"no"}}, world::Message{world::CameraRequest{9}},
          world::Message{world::CameraImage{1, 2, "png"}}}) {
        seeds.push_back(world::EncodeFrame(message));
    }
    return seeds;
}

TEST(WorldCodecFuzz, SeededMutationsDecodeCleanly) {
    std::mt19937 random(20261212);
    std::vector<std::vector<uint8_t>> seeds = SeedFrames();
    int decoded = 0;
    int failed = 0;
    for (int run = 0; run < 5000; ++run) {
        std::vector<uint8_t> input;
        // A few frames back to back, then mutations anywhere in the stream.
        int frames = 1 + static_cast<int>(random() % 3);
        for (int i = 0; i < frames; ++i) {
            const auto& seed = seeds[random() % seeds.size()];
            input.insert(input.end(), seed.begin(), seed.end());
        }
        int mutations = static_cast<int>(random() % 4);
        for (int i = 0; i < mutations && !input.empty(); ++i) {
            size_t at = random() % input.size();
            switch (random() % 4) {
                case 0:
                    input[at] ^= static_cast<uint8_t>(1u << (random() % 8));
                    break;
                case 1:
                    input[at] = static_cast<uint8_t>(random());
                    break;
                case 2:
                    input.resize(at);
                    break;
                case 3:
                    input.insert(input.begin() + static_cast<long>(at),
                                 static_cast<uint8_t>(random()));
                    break;
            }
        }
        // One chunking byte in front, as the fuzz entry reads it.
        input.insert(input.begin(), static_cast<uint8_t>(random()));
        world_test::FuzzOutcome outcome = world_test::FuzzCodecOnce(input.data(), input.size());
        decoded += outcome.messages;
        failed += outcome.failed ? 1 : 0;
    }
    EXPECT_GT(decoded, 1000);
    EXPECT_GT(failed, 500);
}

TEST(WorldCodecFuzz, RandomBytesDecodeCleanly) {
    std::mt19937 random(7);
    int failed = 0;
    for (int run = 0; run < 3000; ++run) {
        std::vector<uint8_t> input(random() % 200);
        for (uint8_t& byte : input) byte = static_cast<uint8_t>(random());
        failed += world_test::FuzzCodecOnce(input.data(), input.size()).failed ? 1 : 0;
    }
    EXPECT_GT(failed, 1000);
}

}  // namespace
