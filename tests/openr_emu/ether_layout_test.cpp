// ether_layout_test.cpp: pins the layouts and values of the network driver
// headers (EtherTypes.h, EtherDriverMsg.h, WLANDriverMsg.h, HWAddress.h,
// IPv4Types.h) to the robot's.
//
// The expected sizes and offsets are those of Sony's declarations on the
// robot's 32-bit MIPS (enums, uint32 and longword 4 bytes, uint16 aligned to
// 2, no packing), worked out by hand from the headers. Structures with a
// pointer or size_t member (EtherFrameBufferID, the notification and
// register-client messages) take the host's 8-byte widths and are not pinned.
#include <ERA201D1.h>
#include <EtherDriverMsg.h>
#include <EtherTypes.h>
#include <HWAddress.h>
#include <IPv4Types.h>
#include <WLANDriverMsg.h>

#include <gtest/gtest.h>

#include <cstddef>
#include <sstream>

namespace {

TEST(EtherLayoutTest, MacAddressIsSixBytesOverThreeWords) {
    EXPECT_EQ(sizeof(EtherMACAddress), 6u);
    EXPECT_EQ(alignof(EtherMACAddress), 2u);
    EXPECT_EQ(sizeof(EtherStatus), 4u);
    EtherMACAddress mac(0x02, 0x00, 0x0a, 0x00, 0x01, 0x64);
    EXPECT_EQ(mac.opt.w1, 0x0002u);  // little-endian, as the robot's MIPS
    std::ostringstream text;
    text << mac;
    EXPECT_EQ(text.str(), "02:00:0a:00:01:64");
    EXPECT_FALSE(mac.IsMulticast());
    EtherMACAddress all(0xff, 0xff, 0xff, 0xff, 0xff, 0xff);
    EXPECT_TRUE(all.IsBroadcast());
    EXPECT_FALSE(all.IsMulticast());
    EtherMACAddress copy(mac);
    EXPECT_TRUE(copy == mac);
    byte out[6];
    copy.ToByte(out);
    EXPECT_EQ(out[5], 0x64);
}

TEST(EtherLayoutTest, FrameHeaders) {
    EXPECT_EQ(sizeof(ether_header), 14u);
    EXPECT_EQ(offsetof(ether_header, ether_type), 12u);
    EXPECT_EQ(sizeof(ether_802_3_header), 22u);
    EXPECT_EQ(offsetof(ether_802_3_header, ether_size), 12u);
    EXPECT_EQ(offsetof(ether_802_3_header, dsap), 14u);
    EXPECT_EQ(offsetof(ether_802_3_header, code), 17u);
    EXPECT_EQ(offsetof(ether_802_3_header, ether_type), 20u);
    EXPECT_EQ(sizeof(EtherDriverStatistics), 36u);
}

TEST(EtherLayoutTest, DriverMessages) {
    EXPECT_EQ(sizeof(EtherDeviceInfo), 8u);
    EXPECT_EQ(sizeof(EtherStatistics), 36u);
    EXPECT_EQ(offsetof(EtherStatistics, frameTooLongCount), 32u);
    EXPECT_EQ(sizeof(EtherDriverGetDeviceInfoMsg), 12u);
    EXPECT_EQ(offsetof(EtherDriverGetDeviceInfoMsg, status), 8u);

    EXPECT_EQ(sizeof(EtherDriverGetMACAddressMsg), 16u);
    EXPECT_EQ(offsetof(EtherDriverGetMACAddressMsg, address), 4u);
    EXPECT_EQ(offsetof(EtherDriverGetMACAddressMsg, status), 12u);
    EXPECT_EQ(sizeof(EtherDriverSetMACAddressMsg), 16u);

    EXPECT_EQ(sizeof(EtherDriverGetDeviceModeMsg), 12u);
    EXPECT_EQ(offsetof(EtherDriverSetDeviceModeMsg, status), 8u);

    EXPECT_EQ(sizeof(EtherDriverGetStatisticsMsg), 44u);
    EXPECT_EQ(offsetof(EtherDriverGetStatisticsMsg, statistics), 4u);
    EXPECT_EQ(offsetof(EtherDriverGetStatisticsMsg, status), 40u);

    EXPECT_EQ(sizeof(EtherDriverDeregisterClientMsg), 8u);
    EXPECT_EQ(sizeof(EtherDriverTransmitMsg), 12u);
    EXPECT_EQ(sizeof(EtherDriverStartReceiveMsg), 12u);
    EXPECT_EQ(offsetof(EtherDriverStartReceiveMsg, proto), 4u);
    EXPECT_EQ(offsetof(EtherDriverStopReceiveMsg, status), 8u);
    EXPECT_EQ(sizeof(EtherDriverStartReceivePromiscMsg), 12u);
    EXPECT_EQ(sizeof(EtherDriverStopReceivePromiscMsg), 16u);
    EXPECT_EQ(offsetof(EtherDriverStopReceivePromiscMsg, proto), 8u);
    EXPECT_EQ(offsetof(EtherDriverStopReceivePromiscMsg, status), 12u);
    EXPECT_EQ(sizeof(EtherDriverAddAddressMsg), 16u);
    EXPECT_EQ(offsetof(EtherDriverAddAddressMsg, status), 12u);
    EXPECT_EQ(sizeof(EtherDriverRemoveAddressMsg), 16u);
}

TEST(EtherLayoutTest, WlanMessages) {
    EXPECT_EQ(sizeof(EtherWLANStatistics), 16u);
    EXPECT_EQ(offsetof(EtherWLANStatistics, noise), 2u);
    EXPECT_EQ(offsetof(EtherWLANStatistics, invalidIDCount), 4u);
    EXPECT_EQ(offsetof(EtherWLANStatistics, invalidMiscCount), 12u);

    EXPECT_EQ(sizeof(EtherDriverGetWLANSettingsMsg), 104u);
    EXPECT_EQ(offsetof(EtherDriverGetWLANSettingsMsg, mode), 4u);
    EXPECT_EQ(offsetof(EtherDriverGetWLANSettingsMsg, essid), 8u);
    EXPECT_EQ(offsetof(EtherDriverGetWLANSettingsMsg, stationName), 41u);
    EXPECT_EQ(offsetof(EtherDriverGetWLANSettingsMsg, channel), 76u);
    EXPECT_EQ(offsetof(EtherDriverGetWLANSettingsMsg, encryption), 80u);
    EXPECT_EQ(offsetof(EtherDriverGetWLANSettingsMsg, rate), 84u);
    EXPECT_EQ(offsetof(EtherDriverGetWLANSettingsMsg, rts), 88u);
    EXPECT_EQ(offsetof(EtherDriverGetWLANSettingsMsg, fragmentation), 92u);
    EXPECT_EQ(offsetof(EtherDriverGetWLANSettingsMsg, sensitivity), 96u);
    EXPECT_EQ(offsetof(EtherDriverGetWLANSettingsMsg, status), 100u);

    EXPECT_EQ(sizeof(EtherDriverSetWLANModeMsg), 12u);
    EXPECT_EQ(sizeof(EtherDriverSetWLANESSIDMsg), 44u);
    EXPECT_EQ(offsetof(EtherDriverSetWLANESSIDMsg, length), 36u);
    EXPECT_EQ(offsetof(EtherDriverSetWLANESSIDMsg, status), 40u);
    EXPECT_EQ(sizeof(EtherDriverSetWLANStationNameMsg), 44u);
    EXPECT_EQ(sizeof(EtherDriverSetWLANChannelMsg), 12u);
    EXPECT_EQ(sizeof(EtherDriverSetWLANEncryptionMsg), 20u);
    EXPECT_EQ(offsetof(EtherDriverSetWLANEncryptionMsg, key), 8u);
    EXPECT_EQ(offsetof(EtherDriverSetWLANEncryptionMsg, status), 16u);
    EXPECT_EQ(sizeof(EtherDriverSetWLANEncryption128Msg), 28u);
    EXPECT_EQ(offsetof(EtherDriverSetWLANEncryption128Msg, status), 24u);
    EXPECT_EQ(sizeof(EtherDriverSetWLANRateMsg), 12u);
    EXPECT_EQ(sizeof(EtherDriverSetWLANMediumReservationMsg), 12u);
    EXPECT_EQ(sizeof(EtherDriverSetWLANFragmentationMsg), 12u);
    EXPECT_EQ(sizeof(EtherDriverSetWLANSensitivityMsg), 12u);

    EXPECT_EQ(sizeof(EtherDriverGetWLANStatisticsMsg), 24u);
    EXPECT_EQ(offsetof(EtherDriverGetWLANStatisticsMsg, statistics), 4u);
    EXPECT_EQ(offsetof(EtherDriverGetWLANStatisticsMsg, status), 20u);
}

TEST(EtherLayoutTest, TheRobotsValues) {
    EXPECT_EQ(ETHER_OK, 0);
    EXPECT_EQ(ETHER_UNSUPPORTED, 1);
    EXPECT_EQ(ETHER_INVALID_ATTR, 6);
    EXPECT_EQ(ETHER_NO_DEVICE, 12);
#ifndef NDEBUG
    EXPECT_STREQ(etherStatusStr(ETHER_RCV_BUSY), "ETHER_RCV_BUSY");
#else
    EXPECT_STREQ(etherStatusStr(ETHER_RCV_BUSY),
                 "");  // as Sony's header: names only without NDEBUG
#endif
    EXPECT_EQ(ETHER_P_IP, 0x0800);
    EXPECT_EQ(ETHER_P_ARP, 0x0806);
    EXPECT_EQ(ETHER_P_IPV6, 0x86DD);
    EXPECT_EQ(ETHER_MODE_AUTONEGOTIATION, 5);
    EXPECT_EQ(ETHER_PROMISC_MULTI, 4);
    EXPECT_EQ(ETHER_NOTIFY_FREED, 4);
    EXPECT_EQ(ETHER_WLAN_MODE_AP, 1);
    EXPECT_EQ(ETHER_WLAN_ENC_WEP, 1);
    EXPECT_EQ(ETHER_WLAN_RATE_AUTO, 4);
    EXPECT_EQ(ETHER_WLAN_DENSITY_HIGH, 2);
    EXPECT_EQ(ETHER_WLAN_ESSID_MAX, 32);
    EXPECT_EQ(ETHER_WLAN_ENC_128_MAX, 13);
    EXPECT_EQ(IPV4_CONNECTION_RESET, 8);
    EXPECT_EQ(IPV4_TTL_EXCEEDED, 16);
    EXPECT_EQ(HWADDRESS_MAX_LEN, 32);
}

TEST(EtherLayoutTest, HardwareAddressIsTypeLengthAndContent) {
    EXPECT_EQ(sizeof(HWAddress), 40u);
    HWAddress none;
    int32 len = -1;
    byte* content = 0;
    none.GetContent(len, content);
    EXPECT_EQ(len, 0);
}

}  // namespace
