// Tests the TCPGateway's configuration files (ROBOTGW.CFG, HOSTGW.CFG): the
// lines Sony's Remote Processing samples use, and bad lines named by line.
// The gateway's links are tested end to end in tests/integration/net_test.cpp.
#include <gtest/gtest.h>

#include "net/tcp_gateway.h"

namespace {

using openr::net::GatewayLine;
using openr::net::ParseGatewayConfig;

TEST(GatewayConfigTest, RobotAndHostLinesAsSonyWritesThem) {
    std::vector<std::string> errors;
    std::vector<GatewayLine> robot = ParseGatewayConfig(
        "TCPGateway.Proxy.AperiosMessage.P 59001\n"
        "TCPGateway.ReceiveString1.char.O  59002\n",
        "ROBOTGW.CFG", &errors);
    ASSERT_TRUE(errors.empty());
    ASSERT_EQ(robot.size(), 2u);
    EXPECT_EQ(robot[0].service, "");  // the proxy
    EXPECT_EQ(robot[1].service, "TCPGateway.ReceiveString1.char.O");
    EXPECT_EQ(robot[1].port, 59002);
    EXPECT_EQ(robot[1].address, "");
    std::vector<GatewayLine> host = ParseGatewayConfig(
        "!ROBOT_PROXY                  59001 10.0.1.100\n"
        "TCPGateway.SendString1.char.S 59002 10.0.1.100   # to the robot\n",
        "HOSTGW.CFG", &errors);
    ASSERT_TRUE(errors.empty());
    ASSERT_EQ(host.size(), 2u);
    EXPECT_EQ(host[1].address, "10.0.1.100");
    EXPECT_EQ(host[1].line, 2);
}

TEST(GatewayConfigTest, BadLinesAreNamedAndSkipped) {
    std::vector<std::string> errors;
    std::vector<GatewayLine> lines = ParseGatewayConfig(
        "TCPGateway.A.char.O\n"
        "TCPGateway.B.char.O 70000\n"
        "Other.C.char.O 59003\n"
        "TCPGateway.D.char.X 59004\n"
        "TCPGateway.E.char.S 59005 10.0.1.100 extra\n"
        "TCPGateway.F.char.S 59006\n",
        "ROBOTGW.CFG", &errors);
    ASSERT_EQ(errors.size(), 5u);
    EXPECT_EQ(errors[0], "ROBOTGW.CFG:1: error: TCPGateway.A.char.O has no port");
    EXPECT_EQ(errors[1], "ROBOTGW.CFG:2: error: port \"70000\" is not 1 to 65535");
    EXPECT_NE(errors[2].find("ROBOTGW.CFG:3: error: \"Other.C.char.O\" is not a TCPGateway"),
              std::string::npos);
    EXPECT_NE(errors[3].find("ROBOTGW.CFG:4:"), std::string::npos);
    EXPECT_NE(errors[4].find("ROBOTGW.CFG:5: error: unexpected \"extra\""), std::string::npos);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_EQ(lines[0].service, "TCPGateway.F.char.S");
}

}  // namespace
