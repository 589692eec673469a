// Boots the WlanInfo sample (libERA201D1, libInternet's HWAddress, the
// IPStack registry) and checks that what the card reports follows the memory
// stick's WLANCONF.TXT, or WLANDFLT.TXT when there is none, or the defaults
// when there is neither; a bad value stops the boot with its file and line.
#include <gtest/gtest.h>

#include "robot_run.h"

namespace aibo_test {
namespace {

class WlanInfoTest : public ::testing::Test {
protected:
    void SetUp() override {
        scratch = ScratchDir("wlan-info");
        ms = CopyTree(BuiltTree("WlanInfo"), scratch);
    }
    void TearDown() override { std::filesystem::remove_all(scratch); }

    std::filesystem::path Conf(const std::string& name) {
        return ms / "OPEN-R" / "SYSTEM" / "CONF" / name;
    }

    std::filesystem::path scratch;
    std::filesystem::path ms;
};

TEST_F(WlanInfoTest, WithoutASettingsFileTheCardHasSonysDefaults) {
    RunResult r = RunRobot(ms, "--duration 1", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out,
              "mac 02:00:0a:00:01:64\n"
              "wlan essid=AIBONET station=AIBO mode=ap channel=3 wep=1\n"
              "stats link=100 signal=100 noise=0 fcs=0\n"
              "ip 10.0.1.100\n");
}

TEST_F(WlanInfoTest, WlanConfGivesTheRobotsOwnCard) {
    WriteFile(Conf("wlanconf.txt"),
              "HOSTNAME=BLUE2\r\nETHER_IP=10.0.1.22\r\nESSID=RoboCup\r\nAPMODE=0\r\n"
              "CHANNEL=11\r\nWEPENABLE=0\r\n");
    WriteFile(Conf("WLANDFLT.TXT"), "ETHER_IP=10.0.1.99\n");
    RunResult r = RunRobot(ms, "--duration 1", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out,
              "mac 02:00:0a:00:01:16\n"
              "wlan essid=RoboCup station=BLUE2 mode=adhoc channel=11 wep=0\n"
              "stats link=100 signal=100 noise=0 fcs=0\n"
              "ip 10.0.1.22\n");
}

TEST_F(WlanInfoTest, WlanDfltServesWhenThereIsNoWlanConf) {
    WriteFile(Conf("WLANDFLT.TXT"), "ETHER_IP=10.0.1.99\nCHANNEL=6\n");
    RunResult r = RunRobot(ms, "--duration 1", scratch);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("mac 02:00:0a:00:01:63\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(" channel=6 "), std::string::npos) << r.out;
}

TEST_F(WlanInfoTest, ABadChannelStopsTheBootWithItsLine) {
    WriteFile(Conf("WLANCONF.TXT"), "ESSID=RoboCup\nCHANNEL=0\n");
    RunResult r = RunRobot(ms, "--duration 1", scratch);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("WLANCONF.TXT:2: error: CHANNEL: expected a number from 1 to 14, "
                         "found \"0\""),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.out, "");
}

}  // namespace
}  // namespace aibo_test
