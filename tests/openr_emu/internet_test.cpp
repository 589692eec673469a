// internet_test.cpp: tests what libInternet holds (openr_emu/src/ant/
// internet.cpp): HWAddress's members and the names of the IPv4 error codes.
#include <HWAddress.h>
#include <IPv4Types.h>

#include <gtest/gtest.h>

#include <sstream>

namespace {

template <typename T>
std::string Text(const T& value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

TEST(InternetTest, AMacAddressCopiesComparesAndPrints) {
    const byte octets[6] = {0x02, 0x00, 0x0a, 0x00, 0x01, 0x64};
    HWAddress mac(HWADDRESS_MAC, octets);
    EXPECT_EQ(Text(mac), "02:00:0a:00:01:64");
    HWAddress copy(mac);
    EXPECT_TRUE(copy == mac);
    HWAddress assigned;
    EXPECT_FALSE(assigned == mac);
    assigned = mac;
    EXPECT_TRUE(assigned == mac);
    int32 len = 0;
    byte* content = 0;
    assigned.GetContent(len, content);
    EXPECT_EQ(len, 6);
    byte out[6] = {0};
    assigned.ToByte(out);
    EXPECT_EQ(out[5], 0x64);
    assigned.Init();
    EXPECT_EQ(Text(assigned), "UNKNOWN");
    EXPECT_EQ(Text(HWAddress(HWADDRESS_INVALID, octets)), "UNKNOWN");
}

TEST(InternetTest, Ipv4ErrorsPrintTheirNames) {
    EXPECT_EQ(Text(IPV4_SUCCESS), "IPV4_SUCCESS");
    EXPECT_EQ(Text(IPV4_CONNECTION_RESET), "IPV4_CONNECTION_RESET");
    EXPECT_EQ(Text(IPV4_TTL_EXCEEDED), "IPV4_TTL_EXCEEDED");
    EXPECT_EQ(Text(static_cast<IPv4Error>(40)), "Unknown IPv4Error: 40");
}

}  // namespace
