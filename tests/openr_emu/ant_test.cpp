// Tests libantMCOOP, the program's side of the ANT network stack: the sizes and
// values robot code relies on, and that where no stack object runs every
// request fails with the stack's own failure code, logs once and does not crash.
// (The stack itself is tested in ip_stack_test.cpp.)
#include <DNSEndpointMsg.h>
#include <EndpointTypes.h>
#include <OPENR/OSyslog.h>
#include <TCPEndpointMsg.h>
#include <UDPEndpointMsg.h>
#include <ant.h>

#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "aperios/kernel.h"

namespace {

// The byte offset of a message's first own field past the antEnvMsg header.
template <typename Msg, typename Field>
size_t OffsetFromHeader(Msg& msg, Field& field) {
    return static_cast<size_t>(reinterpret_cast<char*>(&field) - reinterpret_cast<char*>(&msg)) -
           sizeof(antEnvMsg);
}

TEST(AntLayoutTest, ScalarsHaveTheRobotsSizes) {
    EXPECT_EQ(sizeof(int32), 4u);
    EXPECT_EQ(sizeof(uint32), 4u);
    EXPECT_EQ(sizeof(int16), 2u);
    EXPECT_EQ(sizeof(boolean), 4u);
    EXPECT_EQ(sizeof(antError), 4u);
    EXPECT_EQ(sizeof(IPAddress), 4u);
    EXPECT_EQ(sizeof(Port), 2u);
    EXPECT_EQ(sizeof(Protocol), 2u);
}

TEST(AntLayoutTest, ErrorFieldFollowsTheHeader) {
    TCPEndpointBaseMsg tcp;
    UDPEndpointBaseMsg udp;
    DNSEndpointBaseMsg dns;
    antEnvCreateEndpointMsg create;
    EXPECT_EQ(OffsetFromHeader(tcp, tcp.error), 0u);
    EXPECT_EQ(OffsetFromHeader(udp, udp.error), 0u);
    EXPECT_EQ(OffsetFromHeader(dns, dns.error), 0u);
    EXPECT_EQ(OffsetFromHeader(create, create.error), 0u);
    // paramType, a 32-byte key and a 32-byte value come before error.
    antEnvInitSetParamMsg param;
    EXPECT_EQ(OffsetFromHeader(param, param.error), 4u + 32u + 32u);
}

TEST(AntLayoutTest, CodesHaveTheSdkValues) {
    EXPECT_EQ(ANT_SUCCESS, 0);
    EXPECT_EQ(ANT_FAIL, 1);
    EXPECT_EQ(ANT_INITIALIZING, 29);
    EXPECT_EQ(TCP_FAIL, 1);
    EXPECT_EQ(TCP_OPERATION_UNKNOWN, 18);
    EXPECT_EQ(UDP_FAIL, 1);
    EXPECT_EQ(UDP_WOULDBLOCK, 16);
    EXPECT_EQ(DNS_FAIL, 1);
    EXPECT_EQ(DNS_OPERATION_UNKNOWN, 11);
    EXPECT_EQ(EndpointType_TCP, 1);
    EXPECT_EQ(EndpointType_UDP, 2);
    EXPECT_EQ(TCPEndpoint_Operation_Listen, 2);
    EXPECT_EQ(TCPEndpoint_Operation_Address, 13);
    EXPECT_EQ(UDPEndpoint_Operation_SetBlockingMode, 9);
    EXPECT_EQ(antEnv_Operation_CreateSharedBuffer, -2);
    EXPECT_EQ(MAXDNAME, 100);
    EXPECT_EQ(MAXNS, 3);
}

TEST(AntAddressTest, PrintsAndParsesDottedDecimal) {
    IPAddress address(10, 0, 1, 2);
    EXPECT_EQ(address.Address(), 0x0a000102u);
    EXPECT_EQ(IPAddress("10.0.1.2"), address);
    EXPECT_EQ(IPAddress("10.0.1.256").Address(), 0u);
    EXPECT_EQ(IPAddress("not an address").Address(), 0u);
    char buffer[16];
    EXPECT_STREQ(IPAddress(255, 255, 255, 255).GetAsString(buffer), "255.255.255.255");
    std::ostringstream text;
    text << address << " " << ANT_FAIL;
    EXPECT_EQ(text.str(), "10.0.1.2 ANT_FAIL");
    EXPECT_TRUE(IP_ADDR_BROADCAST.InBroadcast());
    EXPECT_TRUE(IPAddress(127, 0, 0, 1).InLoop());
}

class AntStackTest : public ::testing::Test {
protected:
    void SetUp() override {
        aperios::SetActiveKernel(&kernel);
        kernel.SetConsole([this](std::string_view text) { console += text; });
        kernel.SetCurrent(kernel.AddObject("networker", "<test>"));
    }
    void TearDown() override { aperios::SetActiveKernel(nullptr); }

    aperios::Kernel kernel;
    std::string console;
};

// Each call names itself once, however often it fails. (The first test of
// the stack: the log's memory of what it said is the process's.)
TEST_F(AntStackTest, ARequestWithoutAStackLogsOncePerCall) {
    antStackRef stack;
    antEnvCreateEndpointMsg create(EndpointType_UDP);
    EXPECT_EQ(create.Call(stack, sizeof(create)), ANT_FAIL);
    EXPECT_EQ(create.Call(stack, sizeof(create)), ANT_FAIL);
    const std::string line = "antEnvMsg::Call: no network stack (IPStack) is running\n";
    size_t first = console.find(line);
    ASSERT_NE(first, std::string::npos) << console;
    EXPECT_EQ(console.find(line, first + 1), std::string::npos) << console;
    antSharedBuffer buffer = antSharedBuffer();
    EXPECT_EQ(buffer.UnMap(), ANT_FAIL);
}

TEST_F(AntStackTest, CreatingAnEndpointFails) {
    antStackRef stack(const_cast<char*>("IPStack"));
    EXPECT_FALSE(stack.IsValid());
    antEnvCreateEndpointMsg create(EndpointType_TCP, 4096);
    create.error = ANT_SUCCESS;
    EXPECT_EQ(create.Call(stack, sizeof(create)), ANT_FAIL);
    EXPECT_EQ(create.error, ANT_FAIL);
    EXPECT_EQ(create.moduleRef, antModuleRef());
}

TEST_F(AntStackTest, SharedBufferFailsAndIsEmpty) {
    antStackRef stack;
    antEnvCreateSharedBufferMsg create(2048);
    EXPECT_EQ(create.Call(stack, sizeof(create)), ANT_FAIL);
    EXPECT_EQ(create.error, ANT_FAIL);
    EXPECT_EQ(create.buffer.GetAddress(), static_cast<void*>(0));
    EXPECT_EQ(create.buffer.GetSize(), 0u);
    EXPECT_EQ(create.buffer.Map(), ANT_INVALIDPTR);
}

TEST_F(AntStackTest, EndpointMessagesFailWithTheirOwnCode) {
    antStackRef stack;
    OID self;
    antModuleRef endpoint;
    TCPEndpointListenMsg listen(endpoint, IP_ADDR_ANY, 21);
    listen.error = TCP_SUCCESS;
    EXPECT_EQ(listen.Send(stack, self, 3, sizeof(listen)), ANT_FAIL);
    EXPECT_EQ(listen.error, TCP_FAIL);
    UDPEndpointBindMsg bind(endpoint, IP_ADDR_ANY, 7);
    bind.error = UDP_SUCCESS;
    EXPECT_EQ(bind.Call(stack, sizeof(bind)), ANT_FAIL);
    EXPECT_EQ(bind.error, UDP_FAIL);
    DNSEndpointGetHostByNameMsg lookup(endpoint, "aibo.example");
    lookup.error = DNS_SUCCESS;
    EXPECT_EQ(lookup.Call(stack, sizeof(lookup)), ANT_FAIL);
    EXPECT_EQ(lookup.error, DNS_FAIL);
    antEnvInitSetParamMsg param("IP_ADDRESS", "10.0.1.2");
    param.error = ANT_SUCCESS;
    EXPECT_EQ(param.Call(stack, sizeof(param)), ANT_FAIL);
    EXPECT_EQ(param.error, ANT_FAIL);
}

TEST_F(AntStackTest, AMessageShorterThanItsHeaderIsLeftAlone) {
    antStackRef stack;
    antModuleRef endpoint;
    TCPEndpointCloseMsg close(endpoint);
    close.error = TCP_SUCCESS;
    EXPECT_EQ(close.Call(stack, 4), ANT_FAIL);
    EXPECT_EQ(close.error, TCP_SUCCESS);
}

}  // namespace
