// Boots sound robots with aibo-robot: Beep's tone arrives in the speaker's
// WAV file (--speaker-wav) at its own rate and width, for as long and at the
// frequency Beep made it; MicListen hears a WAV file given with --mic-wav
// every 32 ms, then silence; a mic file of the wrong format stops the boot.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <regex>
#include <vector>

#include "robot_run.h"
#include "sound/wav.h"

namespace aibo_test {
namespace {

using openr::sound::WavData;
using openr::sound::WavFormat;

class SoundBootTest : public ::testing::Test {
protected:
    void SetUp() override { scratch = ScratchDir("sound"); }
    void TearDown() override { std::filesystem::remove_all(scratch); }

    void WriteWav(const std::filesystem::path& path, const WavFormat& f,
                  const std::vector<std::int16_t>& samples) {
        std::vector<std::uint8_t> bytes = openr::sound::WavHeader(
            f, static_cast<std::uint32_t>(samples.size() * sizeof(std::int16_t)));
        for (std::int16_t v : samples) {
            bytes.push_back(static_cast<std::uint8_t>(v & 0xff));
            bytes.push_back(static_cast<std::uint8_t>((v >> 8) & 0xff));
        }
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes.data()),
                  static_cast<std::streamsize>(bytes.size()));
    }

    std::filesystem::path MicListenTree() {
        return std::filesystem::path(AIBO_BINARY_DIR) / "tests/integration/MicListen/MS";
    }

    std::filesystem::path scratch;
};

TEST_F(SoundBootTest, BeepsToneIsInTheSpeakersWavFile) {
    auto wav_path = scratch / "beep.wav";
    RunResult r = RunRobot(BuiltTree("Beep"),
                           "--duration 2 --speaker-wav '" + wav_path.string() + "'", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("Beep: 32 vectors of tone sent"), std::string::npos) << r.out;
    // The speaker's first ready comes before DoStart, as Sony's SoundPlay needs.
    const std::size_t ready = r.out.find("Beep: the speaker is ready before DoStart");
    ASSERT_NE(ready, std::string::npos) << r.out;
    EXPECT_LT(ready, r.out.find("Beep: started"));
    WavData wav;
    std::string error;
    ASSERT_TRUE(openr::sound::ReadWav(wav_path.string(), &wav, &error)) << error;
    // As played: 8000 Hz 8-bit mono, 32 vectors of 256 samples (1.024 s).
    EXPECT_EQ(wav.format, (WavFormat{1, 8000, 8}));
    ASSERT_EQ(wav.samples.size(), 32u * 256);
    const double seconds = static_cast<double>(wav.samples.size()) / 8000;
    // WAVE's 8-bit samples are offset binary: the tone swings about 128.
    int crossings = 0, lowest = 255, highest = 0;
    for (std::size_t i = 0; i < wav.samples.size(); ++i) {
        int v = wav.samples[i];
        lowest = std::min(lowest, v);
        highest = std::max(highest, v);
        if (i > 0 && (wav.samples[i - 1] >= 128) != (v >= 128)) ++crossings;
    }
    EXPECT_NEAR(crossings / (2 * seconds), 500.0, 1.0);
    // Amplitude 100, sampled half a step off the crests: sin(7 pi / 16) * 100 is 98.
    EXPECT_EQ(highest - 128, 98);
    EXPECT_EQ(128 - lowest, 98);
}

TEST_F(SoundBootTest, TheMicHearsTheWavFileEvery32msThenSilence) {
    // 768 stereo samples (48 ms): a ramp on the left, its negative on the right.
    std::vector<std::int16_t> samples;
    for (int i = 0; i < 768; ++i) {
        samples.push_back(static_cast<std::int16_t>(i));
        samples.push_back(static_cast<std::int16_t>(-i));
    }
    auto mic = scratch / "mic.wav";
    WriteWav(mic, WavFormat{2, 16000, 16}, samples);
    RunResult r =
        RunRobot(MicListenTree(), "--duration 0.3 --mic-wav '" + mic.string() + "'", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::regex line(
        R"(MicListen: vector at (\d+)\.(\d{6}) s frame (\d+): (\d+) bytes, (\d+) Hz (\d+)-bit (\d) ch, first (-?\d+) (-?\d+) last (-?\d+) (-?\d+))");
    std::vector<long> at;
    std::vector<std::smatch> m;
    for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), line);
         it != std::sregex_iterator(); ++it) {
        m.push_back(*it);
        at.push_back(std::stol((*it)[1]) * 1000000 + std::stol((*it)[2]));
    }
    ASSERT_EQ(m.size(), 8u) << r.out;
    EXPECT_GE(at[0], 32000);
    EXPECT_LT(at[0], 33000);
    for (std::size_t i = 0; i < m.size(); ++i) {
        if (i > 0) {
            EXPECT_EQ(at[i] - at[i - 1], 32000) << i;
        }
        EXPECT_EQ(std::stoul(m[i][3]), 1 + 4 * i);
        EXPECT_EQ(m[i][4], "2048");
        EXPECT_EQ(m[i][5], "16000");
        EXPECT_EQ(m[i][6], "16");
        EXPECT_EQ(m[i][7], "2");
    }
    auto sample = [&](std::size_t i, int k) { return std::stoi(m[i][8 + k]); };
    EXPECT_EQ(sample(0, 0), 0);
    EXPECT_EQ(sample(0, 2), 511);
    EXPECT_EQ(sample(0, 3), -511);
    EXPECT_EQ(sample(1, 0), 512);
    EXPECT_EQ(sample(1, 1), -512);
    EXPECT_EQ(sample(1, 2), 0);  // the file ended halfway through
    for (int k = 0; k < 4; ++k) EXPECT_EQ(sample(2, k), 0);
    EXPECT_NE(r.out.find("MicListen: 9 vectors heard"), std::string::npos) << r.out;
}

TEST_F(SoundBootTest, WithoutAFileTheMicIsSilentAndMonoIsHeardOnBothSides) {
    RunResult silent = RunRobot(MicListenTree(), "--duration 0.1", scratch);
    ASSERT_EQ(silent.exit_code, 0) << silent.err;
    EXPECT_NE(silent.out.find("frame 1: 2048 bytes, 16000 Hz 16-bit 2 ch, first 0 0 last 0 0"),
              std::string::npos)
        << silent.out;
    auto mono = scratch / "mono.wav";
    WriteWav(mono, WavFormat{1, 16000, 16}, std::vector<std::int16_t>(512, -300));
    RunResult r =
        RunRobot(MicListenTree(), "--duration 0.1 --mic-wav '" + mono.string() + "'", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("frame 1: 2048 bytes, 16000 Hz 16-bit 2 ch, first -300 -300 last -300 "
                         "-300"),
              std::string::npos)
        << r.out;
}

TEST_F(SoundBootTest, AMicFileOfTheWrongFormatStopsTheBoot) {
    auto wrong = scratch / "wrong.wav";
    WriteWav(wrong, WavFormat{1, 8000, 16}, std::vector<std::int16_t>(100, 0));
    RunResult r =
        RunRobot(MicListenTree(), "--duration 0.1 --mic-wav '" + wrong.string() + "'", scratch);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find(wrong.string() +
                         ": the mic hears 16000 Hz 16-bit PCM, mono or stereo; this file is "
                         "8000 Hz 16-bit mono"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.out.find("MicListen: vector"), std::string::npos);
    RunResult missing =
        RunRobot(MicListenTree(), "--mic-wav '" + (scratch / "none.wav").string() + "'", scratch);
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_NE(missing.err.find("none.wav: cannot open"), std::string::npos) << missing.err;
}

TEST_F(SoundBootTest, ASpeakerFileThatCannotBeWrittenStopsTheRun) {
    RunResult r =
        RunRobot(BuiltTree("Beep"), "--duration 0.1 --speaker-wav /nonexistent/dir/x.wav", scratch);
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("/nonexistent/dir/x.wav: cannot write the speaker's WAV file"),
              std::string::npos)
        << r.err;
}

}  // namespace
}  // namespace aibo_test
