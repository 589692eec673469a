// Tests the sense log's file (sense_log/log.h, docs/record.md): chunks written come back
// with their kinds, times and bytes, from an index at the end; the records of the
// effector's outputs and of the truth round-trip; and bad files (truncated anywhere, a
// byte changed, another kind of file) are refused with the byte offset and what was
// expected there.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "integration/robot_run.h"
#include "sense_log/log.h"
#include "sense_log/meta.h"

namespace {

namespace fs = std::filesystem;
using aibo_test::ScratchDir;
using aibo_test::Slurp;
using aibo_test::WriteFile;

class SenseLogTest : public ::testing::Test {
protected:
    void SetUp() override { scratch = ScratchDir("sense-log"); }
    void TearDown() override { fs::remove_all(scratch); }

    // A log of a meta chunk, 20 "sensor" chunks of seeded noise and an end chunk.
    fs::path WriteLog() {
        fs::path path = scratch / "a.slog";
        sense_log::Writer w;
        std::string error;
        EXPECT_TRUE(w.Open(path.string(), &error)) << error;
        sense_log::LogMeta meta;
        meta.duration_s = 0.64;
        EXPECT_TRUE(w.Append(sense_log::KIND_META, 0, sense_log::EncodeMeta(meta)));
        std::mt19937 random(7);
        for (int i = 0; i < 20; ++i) {
            std::string bytes(3000 + i, '\0');
            for (char& c : bytes) c = static_cast<char>(random() % 16);
            payloads.push_back(bytes);
            EXPECT_TRUE(w.Append(sense_log::KIND_SENSOR, 32000 * (i + 1), bytes));
        }
        EXPECT_TRUE(w.Append(sense_log::KIND_END, 640000, ""));
        EXPECT_TRUE(w.Close(&error)) << error;
        return path;
    }

    std::string OpenError(const fs::path& path) {
        sense_log::Reader r;
        std::string error;
        EXPECT_FALSE(r.Open(path.string(), &error)) << path;
        return error;
    }

    fs::path scratch;
    std::vector<std::string> payloads;
};

TEST_F(SenseLogTest, ChunksComeBackFromTheIndexWithTheirKindsTimesAndBytes) {
    fs::path path = WriteLog();
    sense_log::Reader r;
    std::string error;
    ASSERT_TRUE(r.Open(path.string(), &error)) << error;
    ASSERT_EQ(r.Index().size(), 22u);
    EXPECT_EQ(r.Index()[0].kind, sense_log::KIND_META);
    EXPECT_EQ(r.Index()[21].kind, sense_log::KIND_END);
    EXPECT_EQ(r.Index()[21].time_us, 640000);
    // Out of order: any chunk can be read without the ones before it.
    for (int i = 19; i >= 0; --i) {
        std::string payload;
        ASSERT_TRUE(r.Read(static_cast<std::size_t>(i + 1), &payload, &error)) << error;
        EXPECT_EQ(r.Index()[i + 1].time_us, 32000 * (i + 1));
        EXPECT_EQ(payload, payloads[static_cast<std::size_t>(i)]);
    }
    std::string meta_text;
    ASSERT_TRUE(r.Read(0, &meta_text, &error));
    sense_log::LogMeta meta;
    ASSERT_TRUE(sense_log::DecodeMeta(meta_text, &meta, &error)) << error;
    EXPECT_EQ(meta.duration_s, 0.64);
    EXPECT_EQ(meta.source, "robot");
    // Noise of 16 levels compresses: the file is smaller than what it holds.
    EXPECT_LT(fs::file_size(path), 20u * 3000u);
}

TEST_F(SenseLogTest, CommandAndTruthRecordsRoundTrip) {
    std::vector<sense_log::CommandRecord> commands = {{8000, 7, 0, -1234567}, {16000, 9, 2, 1}};
    std::vector<sense_log::CommandRecord> back;
    std::string error;
    ASSERT_TRUE(sense_log::DecodeCommands(sense_log::EncodeCommands(commands), &back, &error));
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[0].value, -1234567);
    EXPECT_EQ(back[1].primitive, 9u);
    EXPECT_EQ(back[1].kind, 2u);
    EXPECT_FALSE(sense_log::DecodeCommands("12345", &back, &error));
    sense_log::TruthRecord truth;
    truth.at_us = 32000;
    truth.x_mm = 12.5;
    truth.heading_rad = -0.25;
    truth.has_ball = true;
    truth.ball_y_mm = -150;
    sense_log::TruthRecord t;
    ASSERT_TRUE(sense_log::DecodeTruth(sense_log::EncodeTruth(truth), &t, &error));
    EXPECT_EQ(t.x_mm, 12.5);
    EXPECT_EQ(t.heading_rad, -0.25);
    EXPECT_TRUE(t.has_ball);
    EXPECT_EQ(t.ball_y_mm, -150);
}

TEST_F(SenseLogTest, ATruncatedLogIsRefusedWithTheByteOffsetWhereItEnds) {
    const std::string whole = Slurp(WriteLog());
    // Cut inside the file header, inside a chunk header, inside a payload, just
    // before the index, inside the footer.
    for (std::size_t cut : {std::size_t{10}, std::size_t{16 + 20}, std::size_t{16 + 40 + 5},
                            whole.size() - 24 - 40 - 22 * 24, whole.size() - 3}) {
        fs::path path = scratch / "cut.slog";
        WriteFile(path, whole.substr(0, cut));
        const std::string error = OpenError(path);
        EXPECT_NE(error.find("byte "), std::string::npos) << error;
        EXPECT_NE(error.find("expected"), std::string::npos) << error;
        if (cut > 16) {
            EXPECT_TRUE(error.find("truncated") != std::string::npos ||
                        error.find("footer") != std::string::npos)
                << cut << ": " << error;
        }
    }
    fs::path path = scratch / "cut.slog";
    WriteFile(path, whole.substr(0, 16 + 40 + 5));
    EXPECT_NE(OpenError(path).find("byte 56: "), std::string::npos) << OpenError(path);
}

TEST_F(SenseLogTest, AChangedByteIsFoundByItsChunksChecksum) {
    std::string bytes = Slurp(WriteLog());
    sense_log::Reader r;
    std::string error;
    ASSERT_TRUE(r.Open((scratch / "a.slog").string(), &error));
    const std::uint64_t fifth = r.Index()[5].offset;
    // In the payload of the fifth chunk: its checksum, at its payload's offset.
    bytes[fifth + 40 + 100] ^= 0x20;
    fs::path path = scratch / "bad.slog";
    WriteFile(path, bytes);
    std::string e = OpenError(path);
    EXPECT_NE(e.find("byte " + std::to_string(fifth + 40) + ": "), std::string::npos) << e;
    EXPECT_NE(e.find("checksum"), std::string::npos) << e;
    EXPECT_NE(e.find("corrupt"), std::string::npos) << e;
    // In its header (the time stamp): the header's checksum.
    bytes[fifth + 40 + 100] ^= 0x20;
    bytes[fifth + 9] ^= 0x01;
    WriteFile(path, bytes);
    e = OpenError(path);
    EXPECT_NE(e.find("byte " + std::to_string(fifth) + ": "), std::string::npos) << e;
    EXPECT_NE(e.find("header"), std::string::npos) << e;
}

TEST_F(SenseLogTest, AForeignFileIsNotASenseLog) {
    fs::path path = scratch / "other.slog";
    WriteFile(path, "\x89PNG\r\n\x1a\n and then some bytes of a picture");
    std::string e = OpenError(path);
    EXPECT_NE(e.find("byte 0: expected the magic \"AIBOSLOG\""), std::string::npos) << e;
    EXPECT_NE(e.find("not a sense log"), std::string::npos) << e;
    WriteFile(path, "");
    e = OpenError(path);
    EXPECT_NE(e.find("byte 0: expected the 16-byte header"), std::string::npos) << e;
}

}  // namespace
