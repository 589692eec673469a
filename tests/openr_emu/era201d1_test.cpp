// era201d1_test.cpp: tests libERA201D1 (openr_emu/src/era201d1): each of the
// four calls answers from the WLAN settings the process publishes
// (SetProcessNetConfig), the MAC address follows ETHER_IP, and with no
// settings every call fails with ETHER_NO_DEVICE.
#include <ERA201D1.h>

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "net/net_config.h"
#include "net/process_net.h"

namespace {

using openr::net::NetConfig;

NetConfig Parse(const std::string& wlanconf) {
    NetConfig config;
    std::vector<std::string> errors;
    openr::net::ParseWlanConf(wlanconf, "WLANCONF.TXT", &config, &errors);
    EXPECT_TRUE(errors.empty());
    return config;
}

class Era201d1Test : public ::testing::Test {
protected:
    void TearDown() override { openr::net::SetProcessNetConfig(std::nullopt); }
};

TEST_F(Era201d1Test, TheMacAddressIsLocalAndFollowsTheRobotsAddress) {
    openr::net::SetProcessNetConfig(Parse("ETHER_IP=10.0.1.100\n"));
    EtherDriverGetMACAddressMsg msg;
    std::memset(static_cast<void*>(&msg), 0xa5, sizeof(msg));
    ASSERT_EQ(ERA201D1_GetMACAddress(&msg), ETHER_OK);
    EXPECT_EQ(msg.status, ETHER_OK);
    EXPECT_EQ(msg.port, 0u);
    const byte expected[6] = {0x02, 0x00, 0x0a, 0x00, 0x01, 0x64};
    EXPECT_EQ(std::memcmp(msg.address.octet, expected, 6), 0);

    openr::net::SetProcessNetConfig(Parse("ETHER_IP=192.168.7.13\n"));
    ASSERT_EQ(ERA201D1_GetMACAddress(&msg), ETHER_OK);
    const byte other[6] = {0x02, 0x00, 192, 168, 7, 13};
    EXPECT_EQ(std::memcmp(msg.address.octet, other, 6), 0);
}

TEST_F(Era201d1Test, TheWlanSettingsAreWlanConfs) {
    openr::net::SetProcessNetConfig(
        Parse("HOSTNAME=red3\nESSID=RoboCup-Field-A\nAPMODE=0\nCHANNEL=11\nWEPENABLE=0\n"));
    EtherDriverGetWLANSettingsMsg msg;
    std::memset(static_cast<void*>(&msg), 0xa5, sizeof(msg));
    ASSERT_EQ(ERA201D1_GetWLANSettings(&msg), ETHER_OK);
    EXPECT_EQ(msg.status, ETHER_OK);
    EXPECT_EQ(msg.port, 0u);
    EXPECT_EQ(msg.mode, ETHER_WLAN_MODE_ADHOC);
    EXPECT_STREQ(msg.essid, "RoboCup-Field-A");
    EXPECT_STREQ(msg.stationName, "red3");
    EXPECT_EQ(msg.channel, 11u);
    EXPECT_EQ(msg.encryption, ETHER_WLAN_ENC_OFF);
    EXPECT_EQ(msg.rate, ETHER_WLAN_RATE_11MB);
    EXPECT_EQ(msg.rts, 2347u);
    EXPECT_EQ(msg.fragmentation, 2346u);
    EXPECT_EQ(msg.sensitivity, ETHER_WLAN_DENSITY_LOW);
}

TEST_F(Era201d1Test, MissingKeysAreWlanDfltsAndLongNamesAreCut) {
    openr::net::SetProcessNetConfig(Parse("ESSID=" + std::string(40, 'e') + "\n"));
    EtherDriverGetWLANSettingsMsg msg;
    ASSERT_EQ(ERA201D1_GetWLANSettings(&msg), ETHER_OK);
    EXPECT_EQ(msg.mode, ETHER_WLAN_MODE_AP);  // APMODE=2: the access point is found
    EXPECT_EQ(msg.channel, 3u);
    EXPECT_EQ(msg.encryption, ETHER_WLAN_ENC_WEP);
    EXPECT_EQ(std::string(msg.essid), std::string(32, 'e'));
    EXPECT_STREQ(msg.stationName, "AIBO");
    openr::net::SetProcessNetConfig(Parse("APMODE=1\n"));
    ASSERT_EQ(ERA201D1_GetWLANSettings(&msg), ETHER_OK);
    EXPECT_EQ(msg.mode, ETHER_WLAN_MODE_AP);
}

TEST_F(Era201d1Test, StatisticsAreWhatTheHostsNetworkCanSay) {
    openr::net::SetProcessNetConfig(NetConfig());
    EtherDriverGetStatisticsMsg ether;
    std::memset(&ether, 0xa5, sizeof(ether));
    ASSERT_EQ(ERA201D1_GetEtherStatistics(&ether), ETHER_OK);
    EXPECT_EQ(ether.statistics.carrierSenseErrorCount, 0u);
    EXPECT_EQ(ether.statistics.frameTooLongCount, 0u);
    EtherDriverGetWLANStatisticsMsg wlan;
    std::memset(&wlan, 0xa5, sizeof(wlan));
    ASSERT_EQ(ERA201D1_GetWLANStatistics(&wlan), ETHER_OK);
    EXPECT_EQ(wlan.status, ETHER_OK);
    EXPECT_EQ(wlan.statistics.link, 100);
    EXPECT_EQ(wlan.statistics.signal, 100);
    EXPECT_EQ(wlan.statistics.noise, 0);
    EXPECT_EQ(wlan.statistics.invalidIDCount, 0u);
    EXPECT_EQ(wlan.statistics.invalidEncCount, 0u);
    EXPECT_EQ(wlan.statistics.invalidMiscCount, 0u);
}

TEST_F(Era201d1Test, WithoutSettingsThereIsNoDevice) {
    EtherDriverGetMACAddressMsg mac;
    EXPECT_EQ(ERA201D1_GetMACAddress(&mac), ETHER_NO_DEVICE);
    EXPECT_EQ(mac.status, ETHER_NO_DEVICE);
    EtherDriverGetStatisticsMsg ether;
    EXPECT_EQ(ERA201D1_GetEtherStatistics(&ether), ETHER_NO_DEVICE);
    EtherDriverGetWLANSettingsMsg settings;
    EXPECT_EQ(ERA201D1_GetWLANSettings(&settings), ETHER_NO_DEVICE);
    EtherDriverGetWLANStatisticsMsg wlan;
    EXPECT_EQ(ERA201D1_GetWLANStatistics(&wlan), ETHER_NO_DEVICE);
    EXPECT_EQ(ERA201D1_GetWLANStatistics(nullptr), ETHER_INVALID_ATTR);
}

}  // namespace
