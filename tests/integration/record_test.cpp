// Tests aibo-robot --record and --replay (docs/record.md) on the embedded field: the
// Chaser, walking to the ball and tracking it, recorded and then replayed from its log
// gives the same run (equal --trace-hash, the effector's outputs the log's); another tree
// on the same log is told where its outputs first differ; a log without images replayed
// into a tree that watches the camera says so and renders them; truncated, corrupt and
// foreign logs stop before anything boots, with the byte offset and what was expected;
// and an image made here, brought in with aibo-import-images, is classified by
// BallTrack's colour table through replay (the ball found in it, not in an empty field).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "robot_run.h"

namespace {

namespace fs = std::filesystem;
using aibo_test::BuiltTree;
using aibo_test::RunCommand;
using aibo_test::RunRobot;
using aibo_test::ScratchDir;
using aibo_test::Slurp;
using aibo_test::WriteFile;

std::string TraceHash(const std::string& err) {
    std::smatch m;
    if (std::regex_search(err, m, std::regex("trace hash ([0-9a-f]+) after ([0-9]+) messages"))) {
        return m[0];
    }
    return "";
}

class RecordTest : public ::testing::Test {
protected:
    void SetUp() override { scratch = ScratchDir("record"); }
    void TearDown() override { fs::remove_all(scratch); }

    // The Chaser with the ball 1000 mm ahead, recorded for `seconds`.
    aibo_test::RunResult RecordChaser(double seconds) {
        WriteFile(scratch / "ahead.scenario", "ball orange 1000 0\nrobot red 0 0 0\n");
        return RunRobot(BuiltTree("Chaser"),
                        "--duration " + std::to_string(seconds) + " --scenario '" +
                            (scratch / "ahead.scenario").string() + "' --trace-hash --record '" +
                            Log().string() + "'",
                        scratch);
    }
    fs::path Log() const { return scratch / "chaser.slog"; }

    fs::path scratch;
};

TEST_F(RecordTest, RecordThenReplayGivesTheSameTraceHashForTheChaserWalkingToTheBall) {
    auto recorded = RecordChaser(6.0);
    ASSERT_EQ(recorded.exit_code, 0) << recorded.err;
    EXPECT_NE(recorded.out.find("Chaser: ball found"), std::string::npos) << recorded.out;
    ASSERT_TRUE(fs::exists(Log()));
    // The replay renders nothing, and its field has no ball: what the Chaser sees is the log's.
    WriteFile(scratch / "empty.scenario", "robot red 0 0 0\n");
    auto replayed = RunRobot(BuiltTree("Chaser"),
                             "--trace-hash --replay '" + Log().string() + "' --scenario '" +
                                 (scratch / "empty.scenario").string() + "' --trace body='" +
                                 (scratch / "body.csv").string() + "'",
                             scratch);
    ASSERT_EQ(replayed.exit_code, 0) << replayed.err;
    ASSERT_NE(TraceHash(recorded.err), "") << recorded.err;
    EXPECT_EQ(TraceHash(replayed.err), TraceHash(recorded.err)) << replayed.err;
    EXPECT_EQ(replayed.out, recorded.out);
    EXPECT_NE(replayed.err.find("the effector's outputs are the log's"), std::string::npos)
        << replayed.err;
    EXPECT_NE(replayed.err.find(" images;"), std::string::npos) << replayed.err;
    EXPECT_EQ(replayed.err.find("renders"), std::string::npos) << replayed.err;
    // It walked: the body's last row is well ahead of the start.
    const std::string body = Slurp(scratch / "body.csv");
    std::smatch m;
    std::string last = body.substr(body.rfind('\n', body.size() - 2) + 1);
    ASSERT_TRUE(std::regex_search(last, m, std::regex(R"(^[\d.]+,(-?[\d.]+),)"))) << last;
    EXPECT_GT(std::stod(m[1]), 100.0) << last;
}

TEST_F(RecordTest, ReplayedSensorVectorsAreTheLogsNotTheBodys) {
    // The head sensor pressed while recording, not while replaying: SensorPrint prints the
    // same readings, because they come from the log.
    const fs::path log = scratch / "sensors.slog";
    auto rec =
        RunRobot(BuiltTree("SensorPrint"),
                 "--duration 2.5 --press head@0.9+1.2 --trace-hash --record '" + log.string() + "'",
                 scratch);
    ASSERT_EQ(rec.exit_code, 0) << rec.err;
    auto plain = RunRobot(BuiltTree("SensorPrint"), "--duration 2.5", scratch);
    ASSERT_NE(plain.out, rec.out) << "the press shows in what SensorPrint prints";
    auto r =
        RunRobot(BuiltTree("SensorPrint"), "--trace-hash --replay '" + log.string() + "'", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, rec.out);
    EXPECT_EQ(TraceHash(r.err), TraceHash(rec.err)) << r.err;
    EXPECT_NE(r.err.find("replayed 78 sensor vectors and 0 images"), std::string::npos) << r.err;
}

TEST_F(RecordTest, AnotherTreeOnTheLogIsToldWhereItsOutputsFirstDiffer) {
    ASSERT_EQ(RecordChaser(2.0).exit_code, 0);
    auto r = RunRobot(BuiltTree("BallTrack"), "--replay '" + Log().string() + "'", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(
        r.err, m,
        std::regex(
            R"(the effector's outputs differ, first at ([\d.]+) s: (PRM:\S+): logged (-?\d+))")))
        << r.err;
}

TEST_F(RecordTest, ALogWithoutImagesIntoATreeThatWatchesTheCameraSaysSoAndRenders) {
    // SensorPrint observes the sensors only: its log has no image.
    auto rec =
        RunRobot(BuiltTree("SensorPrint"),
                 "--duration 1.5 --record '" + (scratch / "sensors.slog").string() + "'", scratch);
    ASSERT_EQ(rec.exit_code, 0) << rec.err;
    WriteFile(scratch / "ball.scenario", "ball pink 500 -150\nrobot red 0 0 0\n");
    auto r = RunRobot(BuiltTree("BallTrack"),
                      "--replay '" + (scratch / "sensors.slog").string() + "' --scenario '" +
                          (scratch / "ball.scenario").string() + "'",
                      scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("the log has no images: the camera renders them"), std::string::npos)
        << r.err;
    // The camera it went on with sees the scenario's ball.
    EXPECT_NE(r.out.find("BallTrack: ball found"), std::string::npos) << r.out;
}

TEST_F(RecordTest, TruncatedCorruptAndForeignLogsStopWithTheOffsetAndWhatWasExpected) {
    ASSERT_EQ(RecordChaser(1.0).exit_code, 0);
    const std::string whole = Slurp(Log());
    struct Case {
        std::string name, bytes, said;
    };
    std::string corrupt = whole;
    corrupt[whole.size() / 2] ^= 0x5a;
    const Case cases[] = {
        {"truncated", whole.substr(0, whole.size() / 2), "truncated"},
        {"corrupt", corrupt, "corrupt"},
        {"foreign", "P6\n176 144\n255\n" + std::string(176 * 144 * 3, '\x40'),
         "byte 0: expected the magic \"AIBOSLOG\" of a sense log"},
    };
    for (const Case& c : cases) {
        fs::path bad = scratch / (c.name + ".slog");
        WriteFile(bad, c.bytes);
        auto r = RunRobot(BuiltTree("Chaser"), "--replay '" + bad.string() + "'", scratch);
        EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.err;
        EXPECT_NE(r.err.find("aibo-robot: --replay: " + bad.string() + ": byte "),
                  std::string::npos)
            << c.name << ": " << r.err;
        EXPECT_NE(r.err.find("expected"), std::string::npos) << c.name << ": " << r.err;
        EXPECT_NE(r.err.find(c.said), std::string::npos) << c.name << ": " << r.err;
        EXPECT_EQ(r.out.find("Chaser"), std::string::npos) << c.name << ": nothing boots";
    }
}

TEST_F(RecordTest, AnImportedImageIsClassifiedByBallTracksColourTableThroughReplay) {
    // A frame rendered here with the full camera model, the pink ball 800 mm ahead,
    // written as PNG; and one of the field without a ball.
    const std::string scene = std::string(AIBO_SOURCE_DIR) + "/data/scenes/field_2004.scene";
    WriteFile(scratch / "ball.scenario", "ball pink 800 0\nrobot red 0 0 0\n");
    WriteFile(scratch / "empty.scenario", "robot red 0 0 0\n");
    for (const char* name : {"ball", "empty"}) {
        fs::create_directories(scratch / name);
        auto made = RunCommand(std::string(AIBO_BIN_DIR) + "/aibo-camera --scene '" + scene +
                                   "' --scenario '" + (scratch / name).string() +
                                   ".scenario' --robot 0 -o '" +
                                   (scratch / name / "frame.png").string() + "'",
                               scratch);
        ASSERT_EQ(made.exit_code, 0) << made.err;
        auto imported = RunCommand(std::string(AIBO_BIN_DIR) + "/aibo-import-images '" +
                                       (scratch / name).string() + "' --out '" +
                                       (scratch / name).string() + ".slog' --hold 3",
                                   scratch);
        ASSERT_EQ(imported.exit_code, 0) << imported.err;
    }
    auto seen = RunRobot(BuiltTree("BallTrack"),
                         "--replay '" + (scratch / "ball.slog").string() + "'", scratch);
    ASSERT_EQ(seen.exit_code, 0) << seen.err;
    EXPECT_NE(seen.out.find("BallTrack: ball found"), std::string::npos) << seen.out << seen.err;
    auto none = RunRobot(BuiltTree("BallTrack"),
                         "--replay '" + (scratch / "empty.slog").string() + "'", scratch);
    ASSERT_EQ(none.exit_code, 0) << none.err;
    EXPECT_EQ(none.out.find("BallTrack: ball found"), std::string::npos) << none.out;
    // The images it saw were the log's (replayed, not rendered).
    EXPECT_EQ(none.err.find("renders"), std::string::npos) << none.err;
}

TEST_F(RecordTest, ImportRefusesAnImageOfAnotherSize) {
    fs::create_directories(scratch / "odd");
    WriteFile(scratch / "odd" / "a.ppm", "P6\n10 10\n255\n" + std::string(300, '\x10'));
    auto r = RunCommand(std::string(AIBO_BIN_DIR) + "/aibo-import-images '" +
                            (scratch / "odd").string() + "' --out '" +
                            (scratch / "odd.slog").string() + "'",
                        scratch);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("expected 352 x 288 or 176 x 144, found 10 x 10"), std::string::npos)
        << r.err;
}

}  // namespace
