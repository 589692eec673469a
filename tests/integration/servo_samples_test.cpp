// Boots the sample robots that exercise the servo model and the sensors:
// MasterSlave (limp left legs sink under gravity, the servoed right legs
// follow their measured angles) and SensorPrint (every sensor printed once a
// second in the Model Information's units, as the resting robot reads them).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "robot_run.h"

namespace aibo_test {
namespace {

class ServoSamplesTest : public ::testing::Test {
protected:
    void SetUp() override { scratch = ScratchDir("servo"); }
    void TearDown() override { std::filesystem::remove_all(scratch); }

    std::filesystem::path scratch;
};

std::vector<std::string> Lines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// One joint's measured angle in degrees, by frame time in µs.
using Series = std::map<long long, double>;

std::map<std::string, Series> MeasuredJoints(const std::string& csv) {
    std::map<std::string, Series> joints;
    std::regex row(R"((\d+)\.(\d{6}),([^,]+),(-?\d+),(-?\d+))");
    for (const std::string& line : Lines(csv)) {
        std::smatch m;
        if (!std::regex_match(line, m, row)) continue;
        long long t = std::stoll(m[1]) * 1000000 + std::stoll(m[2]);
        joints[m[3]][t] = std::stod(m[5]) * 180e-6 / M_PI;
    }
    return joints;
}

// The value at the last time at or before t.
double At(const Series& s, double t_s) {
    auto it = s.upper_bound(static_cast<long long>(t_s * 1e6));
    if (it == s.begin()) return NAN;
    return std::prev(it)->second;
}

TEST_F(ServoSamplesTest, MasterSlaveRightLegsFollowTheLimpLeftLegsAsTheySink) {
    auto csv = scratch / "joints.csv";
    RunResult r = RunRobot(BuiltTree("MasterSlave"),
                           "--duration 6 --trace joints='" + csv.string() + "'", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("MasterSlave: left legs limp after 2"), std::string::npos) << r.out;
    std::map<std::string, Series> j = MeasuredJoints(Slurp(csv));
    // Master and slave J1/J2 of the fore and the hind pair.
    const char* const pairs[4][2] = {
        {"PRM:/r2/c1-Joint2:j1", "PRM:/r4/c1-Joint2:j1"},
        {"PRM:/r2/c1/c2-Joint2:j2", "PRM:/r4/c1/c2-Joint2:j2"},
        {"PRM:/r3/c1-Joint2:j1", "PRM:/r5/c1-Joint2:j1"},
        {"PRM:/r3/c1/c2-Joint2:j2", "PRM:/r5/c1/c2-Joint2:j2"},
    };
    const double pose[4] = {60.0, 45.0, 60.0, 45.0};
    for (int p = 0; p < 4; ++p) {
        const Series& master = j[pairs[p][0]];
        const Series& slave = j[pairs[p][1]];
        ASSERT_FALSE(master.empty()) << pairs[p][0];
        ASSERT_FALSE(slave.empty()) << pairs[p][1];
        // Held in the pose while servoed...
        EXPECT_NEAR(At(master, 1.9), pose[p], 2.0) << pairs[p][0];
        EXPECT_NEAR(At(slave, 1.9), pose[p], 2.0) << pairs[p][1];
        // ...then the limp master sinks towards hanging, and the slave with it.
        double sunk = At(master, 5.9);
        EXPECT_LT(sunk, pose[p] - 25.0) << pairs[p][0];
        EXPECT_NEAR(At(slave, 5.9), sunk, 2.0) << pairs[p][1];
        // Following all along: a few frames behind, never far off.
        for (double t = 2.5; t < 5.9; t += 0.25) {
            EXPECT_NEAR(At(slave, t), At(master, t - 0.1), 6.0) << pairs[p][1] << " at " << t;
        }
    }
    // The knees carry no gravity load in the model: the limp master stays put.
    EXPECT_NEAR(At(j["PRM:/r2/c1/c2/c3-Joint2:j3"], 5.9), 30.0, 2.0);
}

TEST_F(ServoSamplesTest, SensorPrintPrintsEverySensorOnceASecond) {
    RunResult r = RunRobot(BuiltTree("SensorPrint"), "--duration 3", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::vector<std::string> blocks;
    for (const std::string& line : Lines(r.out)) {
        if (line.rfind("SensorPrint: t ", 0) == 0) blocks.push_back(line);
    }
    ASSERT_GE(blocks.size(), 3u) << r.out;
    EXPECT_EQ(blocks[0], "SensorPrint: t 0 s");
    EXPECT_EQ(blocks[1], "SensorPrint: t 1 s");
    EXPECT_EQ(blocks[2], "SensorPrint: t 2 s");
    // The last block, the robot at rest on the floor.
    std::string last = r.out.substr(r.out.rfind("SensorPrint: t "));
    std::smatch m;
    ASSERT_TRUE(std::regex_search(
        last, m, std::regex(R"(accel \[m/s\^2\] front (-?[\d.]+) right (-?[\d.]+) up (-?[\d.]+))")))
        << last;
    EXPECT_NEAR(std::stod(m[1]), 0.0, 0.5);
    EXPECT_NEAR(std::stod(m[2]), 0.0, 0.5);
    EXPECT_NEAR(std::stod(m[3]), 9.81, 0.1);
    EXPECT_NE(last.find("SensorPrint: paws LF 1 LH 1 RF 1 RH 1"), std::string::npos) << last;
    EXPECT_NE(last.find("SensorPrint: switches chin 0 back 0"), std::string::npos) << last;
    EXPECT_NE(last.find("SensorPrint: head touch [N] back 0.000 front 0.000"), std::string::npos)
        << last;
    ASSERT_TRUE(std::regex_search(last, m, std::regex(R"(psd \[mm\] ([\d.]+))"))) << last;
    EXPECT_GE(std::stod(m[1]), 100.0);  // the sensor's range, 10-90 cm
    EXPECT_LE(std::stod(m[1]), 900.0);
    ASSERT_TRUE(std::regex_search(last, m, std::regex(R"(thermo \[C\] (-?[\d.]+))"))) << last;
    EXPECT_GT(std::stod(m[1]), 0.0);
    EXPECT_LT(std::stod(m[1]), 60.0);
    // Nothing gives the joints gains: the legs hang at zero, and the limp
    // head has sunk under gravity towards its lower stop (-85 degrees).
    EXPECT_NE(last.find("SensorPrint: leg LF [deg] J1 0.0 J2 0.0 J3 0.0"), std::string::npos)
        << last;
    ASSERT_TRUE(
        std::regex_search(last, m, std::regex(R"(head \[deg\] tilt (-?[\d.]+) pan (-?[\d.]+))")))
        << last;
    EXPECT_LT(std::stod(m[1]), -75.0);
    EXPECT_NEAR(std::stod(m[2]), 0.0, 0.1);
}

}  // namespace
}  // namespace aibo_test
