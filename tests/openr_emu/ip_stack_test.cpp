// Tests the IPStack system object (openr_emu/src/net): shared buffers, the
// registry, TCP and UDP endpoints against real host sockets on loopback, the
// name service from the host table, the port map, and the codes Sony's
// headers give for a program's mistakes. A test object plays the program:
// it calls the stack synchronously (Call) or sends to it and collects the
// replies at an entry of its own, as robot code does.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "net/host_inet_first.h"

#include <DNSEndpointMsg.h>
#include <EndpointTypes.h>
#include <TCPEndpointMsg.h>
#include <UDPEndpointMsg.h>
#include <ant.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "aperios/kernel.h"
#include "net/ip_stack.h"
#include "net/radio_tcp.h"
#include "net/net_config.h"

namespace {

using openr::net::IpStack;
using openr::net::NetConfig;

const Selector REPLY = 10;
std::vector<std::vector<std::uint8_t>> g_replies;

void OnReply(void* msg) {
    const antEnvMsg* head = static_cast<const antEnvMsg*>(msg);
    const std::uint8_t* bytes = static_cast<const std::uint8_t*>(msg);
    g_replies.emplace_back(bytes, bytes + head->msgSize);
}

// A loopback socket of the host's, the robot's peer.
struct HostSocket {
    int fd = -1;
    explicit HostSocket(int type) : fd(socket(AF_INET, type, 0)) {}
    ~HostSocket() {
        if (fd >= 0) close(fd);
    }
    static sockaddr_in Loopback(int port) {
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(static_cast<uint16_t>(port));
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        return a;
    }
    bool Connect(int port) {
        sockaddr_in a = Loopback(port);
        return connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0;
    }
    bool Bind(int port) {
        sockaddr_in a = Loopback(port);
        return bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0;
    }
    int Port() const {
        sockaddr_in a{};
        socklen_t n = sizeof(a);
        getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n);
        return ntohs(a.sin_port);
    }
    void Write(const std::string& s) const { ASSERT_EQ(send(fd, s.data(), s.size(), 0), (ssize_t)s.size()); }
    std::string Read(size_t n) const {
        timeval tv{5, 0};
        setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
        std::string out(n, '\0');
        size_t got = 0;
        while (got < n) {
            ssize_t r = recv(fd, &out[got], n - got, 0);
            if (r <= 0) break;
            got += static_cast<size_t>(r);
        }
        out.resize(got);
        return out;
    }
};

class IpStackTest : public ::testing::Test {
protected:
    void SetUp() override {
        aperios::SetActiveKernel(&kernel);
        kernel.SetConsole([](std::string_view) {});
        program = kernel.AddObject("Program", "<test>");
        kernel.SetEntry(program, REPLY, OnReply, "Reply");
        NetConfig config;
        // A port range of this test's own, so that parallel runs do not meet, and below
        // the host's ephemeral ports (32768 up), which other connections take at random.
        std::random_device rd;
        config.port_offset = 1000 + static_cast<int>(rd() % 24000);
        std::vector<std::string> errors;
        openr::net::ParseHosts("10.0.1.2 pc.lab pc  # the PC\n", "HOSTS", &config, &errors);
        config.domain = "lab";
        stack = std::make_unique<IpStack>(kernel, config);
        stack->SetNoticeSink([this](const std::string& line) { notices.push_back(line); });
        stack->Install();
        ref = antStackRef(const_cast<char*>("IPStack"));
        kernel.SetCurrent(program);
        g_replies.clear();
    }
    void TearDown() override {
        stack.reset();
        aperios::SetActiveKernel(nullptr);
    }

    int Offset() const { return stack->Config().port_offset; }

    // Runs host I/O and the kernel until a reply has come (or 5 s passed).
    template <typename Msg>
    Msg AwaitReply() {
        auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
        while (g_replies.empty() && std::chrono::steady_clock::now() < until) {
            stack->Poll(2000);
            kernel.Drain(100);
        }
        Msg m;
        EXPECT_FALSE(g_replies.empty()) << "no reply from the stack";
        if (g_replies.empty()) return m;
        EXPECT_EQ(g_replies.front().size(), sizeof(Msg));
        std::memcpy(static_cast<void*>(&m), g_replies.front().data(), sizeof(Msg));
        g_replies.erase(g_replies.begin());
        return m;
    }

    antSharedBuffer Buffer(uint32 size, byte** data) {
        antEnvCreateSharedBufferMsg create(size);
        create.Call(ref, sizeof(create));
        EXPECT_EQ(create.error, ANT_SUCCESS);
        create.buffer.Map();
        *data = static_cast<byte*>(create.buffer.GetAddress());
        return create.buffer;
    }

    antModuleRef Endpoint(int type) {
        antEnvCreateEndpointMsg create(type, 4096);
        create.Call(ref, sizeof(create));
        EXPECT_EQ(create.error, ANT_SUCCESS);
        return create.moduleRef;
    }

    // A TCP connection from a host client to the robot's port.
    antModuleRef Accept(int port, HostSocket& client) {
        antModuleRef ep = Endpoint(EndpointType_TCP);
        TCPEndpointListenMsg listen(ep, IP_ADDR_ANY, static_cast<Port>(port));
        listen.continuation = reinterpret_cast<void*>(7);
        EXPECT_EQ(listen.Send(ref, program, REPLY, sizeof(listen)), ANT_SUCCESS);
        kernel.Drain(10);
        EXPECT_TRUE(client.Connect(port + Offset()));
        TCPEndpointListenMsg done = AwaitReply<TCPEndpointListenMsg>();
        EXPECT_EQ(done.error, TCP_SUCCESS);
        // A continuation cast from an int comes back as that int.
        EXPECT_EQ(static_cast<int>(reinterpret_cast<intptr_t>(done.continuation)), 7);
        return ep;
    }

    aperios::Kernel kernel;
    OID program;
    std::unique_ptr<IpStack> stack;
    antStackRef ref;
    std::vector<std::string> notices;
};

TEST_F(IpStackTest, TheStackIsFoundByName) { EXPECT_TRUE(ref.IsValid()); }

TEST_F(IpStackTest, SharedBuffersMapOnceAndGoBack) {
    byte* data = nullptr;
    antSharedBuffer buffer = Buffer(512, &data);
    ASSERT_NE(data, nullptr);
    EXPECT_EQ(buffer.GetSize(), 512u);
    std::memset(data, 0xab, 512);  // the whole buffer is the program's
    EXPECT_EQ(buffer.Map(), ANT_FAIL);  // mapped already
    EXPECT_EQ(stack->BufferCount(), 1u);
    antEnvDestroySharedBufferMsg destroy(buffer);
    destroy.Call(ref, sizeof(destroy));
    EXPECT_EQ(destroy.error, ANT_SUCCESS);
    EXPECT_EQ(stack->BufferCount(), 0u);
    antEnvDestroySharedBufferMsg again(buffer);
    again.Call(ref, sizeof(again));
    EXPECT_EQ(again.error, ANT_INVALIDPTR);
    antEnvCreateSharedBufferMsg none(0);
    none.Call(ref, sizeof(none));
    EXPECT_EQ(none.error, ANT_NOMEMORY);
    antEnvCreateSharedBufferMsg huge(64u << 20);
    huge.Call(ref, sizeof(huge));
    EXPECT_EQ(huge.error, ANT_NOMEMORY);
}

TEST_F(IpStackTest, TheRegistryGivesTheRobotsAddress) {
    antEnvInitGetParamMsg ip("ETHER_IP");
    ip.Call(ref, sizeof(ip));
    EXPECT_EQ(ip.error, ANT_SUCCESS);
    EXPECT_EQ(ip.paramType, antEnv_InitParam_String);
    EXPECT_STREQ(ip.value.str, "10.0.1.100");
    antEnvInitGetParamMsg unknown("NO_SUCH_KEY");
    unknown.Call(ref, sizeof(unknown));
    EXPECT_EQ(unknown.error, ANT_REGISTRY_NO_KEY);
}

TEST_F(IpStackTest, UnknownEndpointKindsHaveNoFactory) {
    antEnvCreateEndpointMsg create(EndpointType_SMTP);
    create.Call(ref, sizeof(create));
    EXPECT_EQ(create.error, ANT_ENDPOINT_NOFACTORY);
}

TEST_F(IpStackTest, TcpEchoWithAHostClient) {
    byte* data = nullptr;
    Buffer(256, &data);
    HostSocket client(SOCK_STREAM);
    antModuleRef ep = Accept(7007, client);
    ASSERT_EQ(stack->Mappings().size(), 1u);
    EXPECT_EQ(stack->Mappings()[0].robot_port, 7007);
    EXPECT_EQ(stack->Mappings()[0].host_port, 7007 + Offset());
    EXPECT_EQ(notices.at(0), "net: tcp 7007 -> 127.0.0.1:" + std::to_string(7007 + Offset()));

    client.Write("ping");
    TCPEndpointReceiveMsg receive(ep, data, 4, 256);
    receive.Send(ref, program, REPLY, sizeof(receive));
    TCPEndpointReceiveMsg got = AwaitReply<TCPEndpointReceiveMsg>();
    EXPECT_EQ(got.error, TCP_SUCCESS);
    ASSERT_EQ(got.sizeMin, 4);
    EXPECT_EQ(std::string(reinterpret_cast<char*>(data), 4), "ping");

    std::memcpy(data, "pong", 4);
    TCPEndpointSendMsg send(ep, data, 4);
    send.Send(ref, program, REPLY, sizeof(send));
    EXPECT_EQ(AwaitReply<TCPEndpointSendMsg>().error, TCP_SUCCESS);
    EXPECT_EQ(client.Read(4), "pong");

    // The client goes: the next receive says the connection closed.
    shutdown(client.fd, SHUT_WR);
    TCPEndpointReceiveMsg after(ep, data, 1, 256);
    after.Send(ref, program, REPLY, sizeof(after));
    EXPECT_EQ(AwaitReply<TCPEndpointReceiveMsg>().error, TCP_CONNECTION_CLOSED);

    TCPEndpointCloseMsg close(ep);
    close.Call(ref, sizeof(close));
    EXPECT_EQ(close.error, TCP_SUCCESS);
    EXPECT_EQ(stack->EndpointCount(), 0u);

    // A send on the closed endpoint: the code, one line naming the program.
    TCPEndpointSendMsg late(ep, data, 4);
    late.Call(ref, sizeof(late));
    EXPECT_EQ(late.error, TCP_CONNECTION_CLOSED);
    late.Call(ref, sizeof(late));
    int lines = 0;
    for (const std::string& n : notices) lines += n.find("Program: request 4 on closed endpoint") == 5;
    EXPECT_EQ(lines, 1);
}

// Sony's TinyFTPD sends its last reply and closes without waiting for the
// send's answer: a graceful close delivers all of it first, answers the send
// with success, then the close.
TEST_F(IpStackTest, AGracefulCloseDeliversTheSendInFlight) {
    byte* data = nullptr;
    const uint32 size = 1 << 20;
    Buffer(size, &data);
    for (uint32 i = 0; i < size; ++i) data[i] = static_cast<byte>(i * 7);
    HostSocket client(SOCK_STREAM);
    int small = 4096;  // so that the send cannot all be in the kernel's buffers at once
    setsockopt(client.fd, SOL_SOCKET, SO_RCVBUF, &small, sizeof(small));
    antModuleRef ep = Accept(7011, client);
    TCPEndpointSendMsg send(ep, data, static_cast<int>(size));
    send.Send(ref, program, REPLY, sizeof(send));
    TCPEndpointCloseMsg close(ep);
    close.Send(ref, program, REPLY, sizeof(close));
    std::string got;
    bool eof = false;
    auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while ((!eof || g_replies.size() < 2) && std::chrono::steady_clock::now() < until) {
        stack->Poll(1000);
        kernel.Drain(100);
        char chunk[65536];
        ssize_t n = recv(client.fd, chunk, sizeof(chunk), MSG_DONTWAIT);
        if (n > 0) got.append(chunk, static_cast<size_t>(n));
        if (n == 0) eof = true;
    }
    ASSERT_TRUE(eof);
    ASSERT_EQ(got.size(), size);
    EXPECT_EQ(static_cast<byte>(got[size - 1]), static_cast<byte>((size - 1) * 7));
    ASSERT_EQ(g_replies.size(), 2u);
    TCPEndpointSendMsg sent = AwaitReply<TCPEndpointSendMsg>();
    EXPECT_EQ(sent.dstOperation, TCPEndpoint_Operation_Send);
    EXPECT_EQ(sent.error, TCP_SUCCESS);
    TCPEndpointCloseMsg closed = AwaitReply<TCPEndpointCloseMsg>();
    EXPECT_EQ(closed.dstOperation, TCPEndpoint_Operation_Close);
    EXPECT_EQ(closed.error, TCP_SUCCESS);
    EXPECT_EQ(stack->EndpointCount(), 0u);
}

TEST_F(IpStackTest, ReceiveWaitsForSizeMinAcrossSegments) {
    byte* data = nullptr;
    Buffer(64, &data);
    HostSocket client(SOCK_STREAM);
    antModuleRef ep = Accept(7010, client);
    TCPEndpointReceiveMsg receive(ep, data, 6, 64);
    receive.Send(ref, program, REPLY, sizeof(receive));
    client.Write("abc");
    for (int i = 0; i < 20; ++i) {
        stack->Poll(1000);
        kernel.Drain(10);
    }
    EXPECT_TRUE(g_replies.empty()) << "replied before sizeMin bytes";
    client.Write("def");
    TCPEndpointReceiveMsg got = AwaitReply<TCPEndpointReceiveMsg>();
    EXPECT_EQ(got.error, TCP_SUCCESS);
    EXPECT_EQ(got.sizeMin, 6);
    EXPECT_EQ(std::string(reinterpret_cast<char*>(data), 6), "abcdef");
}

TEST_F(IpStackTest, ClosePendingReceiveAndAbortResetsThePeer) {
    byte* data = nullptr;
    Buffer(64, &data);
    HostSocket client(SOCK_STREAM);
    antModuleRef ep = Accept(7011, client);
    TCPEndpointReceiveMsg receive(ep, data, 1, 64);
    receive.Send(ref, program, REPLY, sizeof(receive));
    kernel.Drain(10);
    TCPEndpointCloseMsg close(ep, false, 0, true);  // abort
    close.Call(ref, sizeof(close));
    EXPECT_EQ(close.error, TCP_SUCCESS);
    EXPECT_EQ(AwaitReply<TCPEndpointReceiveMsg>().error, TCP_CONNECTION_RESET);
    char byte_read;
    timeval tv{5, 0};
    setsockopt(client.fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
    EXPECT_EQ(recv(client.fd, &byte_read, 1, 0), -1);
    EXPECT_EQ(errno, ECONNRESET);
}

TEST_F(IpStackTest, OneReceiveAtATime) {
    byte* data = nullptr;
    Buffer(64, &data);
    HostSocket client(SOCK_STREAM);
    antModuleRef ep = Accept(7012, client);
    TCPEndpointReceiveMsg first(ep, data, 1, 64);
    first.Send(ref, program, REPLY, sizeof(first));
    kernel.Drain(10);
    TCPEndpointReceiveMsg second(ep, data, 1, 64);
    second.Call(ref, sizeof(second));
    EXPECT_EQ(second.error, TCP_CONNECTION_BUSY);
}

TEST_F(IpStackTest, DataOutsideASharedBufferIsRefused) {
    byte* data = nullptr;
    Buffer(64, &data);
    HostSocket client(SOCK_STREAM);
    antModuleRef ep = Accept(7013, client);
    byte own[16] = {};
    TCPEndpointSendMsg send(ep, own, sizeof(own));
    send.Call(ref, sizeof(send));
    EXPECT_EQ(send.error, TCP_BUFFER_INVALID);
    TCPEndpointSendMsg overrun(ep, data + 60, 8);  // runs past the buffer's end
    overrun.Call(ref, sizeof(overrun));
    EXPECT_EQ(overrun.error, TCP_BUFFER_INVALID);
    TCPEndpointSendMsg fits(ep, data + 56, 8);
    fits.Call(ref, sizeof(fits));
    EXPECT_EQ(fits.error, TCP_SUCCESS);
}

// The robot's port is the robot's: one another program on the PC holds still listens, on a
// host port of the host's choosing that the port map and a line name, and a PC client there
// reaches it; what the program sees does not depend on what else runs on the PC. A port
// another endpoint of the same robot holds is in use on the robot itself.
TEST_F(IpStackTest, AHostPortInUseGivesTheRobotAnotherHostPort) {
    HostSocket squatter(SOCK_STREAM);
    ASSERT_TRUE(squatter.Bind(7020 + Offset()));
    ASSERT_EQ(listen(squatter.fd, 1), 0);
    antModuleRef ep = Endpoint(EndpointType_TCP);
    TCPEndpointListenMsg listen_msg(ep, IP_ADDR_ANY, 7020);
    ASSERT_EQ(listen_msg.Send(ref, program, REPLY, sizeof(listen_msg)), ANT_SUCCESS);
    kernel.Drain(10);
    const std::string prefix = "net: tcp 7020 -> 127.0.0.1:";
    ASSERT_EQ(notices.back().rfind(prefix, 0), 0u) << notices.back();
    const int host_port = std::stoi(notices.back().substr(prefix.size()));
    EXPECT_NE(host_port, 7020 + Offset());
    EXPECT_NE(notices[notices.size() - 2].find("Address already in use; the PC reaches it on "
                                               "another port"),
              std::string::npos)
        << notices[notices.size() - 2];
    HostSocket client(SOCK_STREAM);
    ASSERT_TRUE(client.Connect(host_port));
    EXPECT_EQ(AwaitReply<TCPEndpointListenMsg>().error, TCP_SUCCESS);

    antModuleRef first = Endpoint(EndpointType_UDP);
    UDPEndpointBindMsg bind_first(first, IP_ADDR_ANY, 7021);
    bind_first.Call(ref, sizeof(bind_first));
    ASSERT_EQ(bind_first.error, UDP_SUCCESS);
    antModuleRef second = Endpoint(EndpointType_UDP);
    UDPEndpointBindMsg bind_second(second, IP_ADDR_ANY, 7021);
    bind_second.Call(ref, sizeof(bind_second));
    EXPECT_EQ(bind_second.error, UDP_ADDRESSINUSE);
}

TEST_F(IpStackTest, ConnectReachesAHostServerAndARefusalIsPortUnreachable) {
    HostSocket server(SOCK_STREAM);
    ASSERT_TRUE(server.Bind(0));
    ASSERT_EQ(listen(server.fd, 1), 0);
    antModuleRef ep = Endpoint(EndpointType_TCP);
    // The PC's address on the robot's network goes to the host.
    TCPEndpointConnectMsg connect_msg(ep, IP_ADDR_ANY, 0, IPAddress(10, 0, 1, 2),
                                      static_cast<Port>(server.Port()));
    connect_msg.Send(ref, program, REPLY, sizeof(connect_msg));
    EXPECT_EQ(AwaitReply<TCPEndpointConnectMsg>().error, TCP_SUCCESS);

    HostSocket closed(SOCK_STREAM);
    ASSERT_TRUE(closed.Bind(0));
    int dead_port = closed.Port();
    close(closed.fd);
    closed.fd = -1;
    antModuleRef ep2 = Endpoint(EndpointType_TCP);
    TCPEndpointConnectMsg refused(ep2, IP_ADDR_ANY, 0, IPAddress(10, 0, 1, 2),
                                  static_cast<Port>(dead_port));
    refused.Send(ref, program, REPLY, sizeof(refused));
    EXPECT_EQ(AwaitReply<TCPEndpointConnectMsg>().error, TCP_PORT_UNREACHABLE);
}

TEST_F(IpStackTest, UdpEchoWithAHostClient) {
    byte* data = nullptr;
    Buffer(128, &data);
    antModuleRef ep = Endpoint(EndpointType_UDP);
    UDPEndpointBindMsg bind_msg(ep, IP_ADDR_ANY, 7030);
    bind_msg.Call(ref, sizeof(bind_msg));
    ASSERT_EQ(bind_msg.error, UDP_SUCCESS);
    EXPECT_EQ(notices.back(), "net: udp 7030 -> 127.0.0.1:" + std::to_string(7030 + Offset()));

    UDPEndpointReceiveMsg receive(ep, data, 128);
    receive.Send(ref, program, REPLY, sizeof(receive));
    kernel.Drain(10);
    HostSocket client(SOCK_DGRAM);
    ASSERT_TRUE(client.Bind(0));
    sockaddr_in to = HostSocket::Loopback(7030 + Offset());
    ASSERT_EQ(sendto(client.fd, "hello", 5, 0, reinterpret_cast<sockaddr*>(&to), sizeof(to)), 5);
    UDPEndpointReceiveMsg got = AwaitReply<UDPEndpointReceiveMsg>();
    ASSERT_EQ(got.error, UDP_SUCCESS);
    EXPECT_EQ(got.size, 5);
    EXPECT_EQ(got.port, client.Port());
    EXPECT_EQ(got.address, IPAddress(127, 0, 0, 1));

    UDPEndpointSendMsg send(ep, got.address, got.port, data, got.size);
    send.Send(ref, program, REPLY, sizeof(send));
    EXPECT_EQ(AwaitReply<UDPEndpointSendMsg>().error, UDP_SUCCESS);
    EXPECT_EQ(client.Read(5), "hello");

    byte own[4] = {};
    UDPEndpointSendMsg bad(ep, got.address, got.port, own, 4);
    bad.Call(ref, sizeof(bad));
    EXPECT_EQ(bad.error, UDP_BUFFER_INVALID);
}

TEST_F(IpStackTest, TheNameServiceAnswersFromTheHostTable) {
    antModuleRef ep = Endpoint(EndpointType_DNS);
    DNSEndpointGetHostByNameMsg byName(ep, "pc");
    byName.Call(ref, sizeof(byName));
    ASSERT_EQ(byName.error, DNS_SUCCESS);
    EXPECT_EQ(byName.host_address, IPAddress(10, 0, 1, 2));
    EXPECT_STREQ(byName.name, "pc.lab");
    EXPECT_EQ(byName.n_alias, 1);
    DNSEndpointGetAliasMsg alias(ep, 0);
    alias.Call(ref, sizeof(alias));
    EXPECT_STREQ(alias.name, "pc");
    DNSEndpointGetAliasMsg past(ep, 1);
    past.Call(ref, sizeof(past));
    EXPECT_EQ(past.error, DNS_INDEX_INVALID);
    DNSEndpointGetHostByNameMsg self(ep, "AIBO");
    self.Call(ref, sizeof(self));
    EXPECT_EQ(self.host_address, IPAddress(10, 0, 1, 100));
    DNSEndpointGetHostByNameMsg unknown(ep, "www.example.com");
    unknown.Call(ref, sizeof(unknown));
    EXPECT_EQ(unknown.error, DNS_HOST_NOT_FOUND);
    DNSEndpointGetHostByAddrMsg byAddr(ep, IPAddress(10, 0, 1, 2));
    byAddr.Call(ref, sizeof(byAddr));
    EXPECT_EQ(byAddr.error, DNS_SUCCESS);
    EXPECT_STREQ(byAddr.name, "pc.lab");
    DNSEndpointGetDefaultDomainNameMsg domain(ep);
    domain.Call(ref, sizeof(domain));
    EXPECT_STREQ(domain.name, "lab");
}

// Sony's DNSLookUp adds a '.' to every name with a dot in it and tests
// n_address, not the error, on the reply.
TEST_F(IpStackTest, FullyQualifiedNamesEndInADotAndFailuresHaveNoAddress) {
    antModuleRef ep = Endpoint(EndpointType_DNS);
    DNSEndpointGetHostByNameMsg fqdn(ep, "pc.lab.");
    fqdn.Call(ref, sizeof(fqdn));
    ASSERT_EQ(fqdn.error, DNS_SUCCESS);
    EXPECT_EQ(fqdn.host_address, IPAddress(10, 0, 1, 2));
    EXPECT_STREQ(fqdn.name, "pc.lab");
    DNSEndpointGetHostByNameMsg unknown(ep, "www.lab.");
    unknown.n_address = 7;
    unknown.Call(ref, sizeof(unknown));
    EXPECT_EQ(unknown.error, DNS_HOST_NOT_FOUND);
    EXPECT_EQ(unknown.n_address, 0);
    EXPECT_STREQ(unknown.name, "www.lab.");
    DNSEndpointGetHostByAddrMsg byAddr(ep, IPAddress(10, 0, 1, 99));
    byAddr.n_address = 7;
    byAddr.Call(ref, sizeof(byAddr));
    EXPECT_EQ(byAddr.error, DNS_HOST_NOT_FOUND);
    EXPECT_EQ(byAddr.n_address, 0);
    EXPECT_EQ(byAddr.host_address, IPAddress(10, 0, 1, 99));
}

TEST_F(IpStackTest, AWrongSizeIsRefusedWithOneLine) {
    antEnvCreateEndpointMsg create(EndpointType_TCP);
    create.error = ANT_SUCCESS;
    create.Call(ref, sizeof(antEnvMsg) + 4);  // too short for its fields
    EXPECT_EQ(create.error, ANT_FAIL);
    ASSERT_FALSE(notices.empty());
    EXPECT_NE(notices.back().find("Program: antEnvCreateEndpointMsg of"), std::string::npos)
        << notices.back();
    EXPECT_EQ(stack->EndpointCount(), 0u);
}

TEST_F(IpStackTest, AnEndpointTheStackNeverMadeFails) {
    antModuleRef forged(reinterpret_cast<void*>(0x1234), 3);
    TCPEndpointCloseMsg close(forged);
    close.error = TCP_SUCCESS;
    close.Call(ref, sizeof(close));
    EXPECT_EQ(close.error, TCP_FAIL);
}

// In a world, datagrams for the robot's subnet go over the radio, and the
// radio's come in as any datagram does.
TEST_F(IpStackTest, TheRadioCarriesTheSubnetAndDeliversToTheBoundPort) {
    std::vector<openr::net::RadioDatagram> sent;
    stack->SetRadio([&](const openr::net::RadioDatagram& d) { sent.push_back(d); });
    byte* data = nullptr;
    Buffer(2048, &data);
    antModuleRef ep = Endpoint(EndpointType_UDP);
    UDPEndpointBindMsg bind_msg(ep, IP_ADDR_ANY, 7040);
    bind_msg.Call(ref, sizeof(bind_msg));
    ASSERT_EQ(bind_msg.error, UDP_SUCCESS);
    std::memcpy(data, "ball at 1200 -300", 17);
    UDPEndpointSendMsg broadcast(ep, IP_ADDR_BROADCAST, 7040, data, 17);
    broadcast.Call(ref, sizeof(broadcast));
    EXPECT_EQ(broadcast.error, UDP_SUCCESS);
    UDPEndpointSendMsg mate(ep, IPAddress(10, 0, 1, 101), 7040, data, 4);
    mate.Call(ref, sizeof(mate));
    EXPECT_EQ(mate.error, UDP_SUCCESS);
    UDPEndpointSendMsg huge(ep, IPAddress(10, 0, 1, 101), 7040, data, 1600);
    huge.Call(ref, sizeof(huge));
    EXPECT_EQ(huge.error, UDP_MESSAGE_TOO_LONG);
    ASSERT_EQ(sent.size(), 2u);
    EXPECT_EQ(sent[0].dst_address, 0xffffffffu);
    EXPECT_EQ(sent[0].src_address, 0x0a000164u);
    EXPECT_EQ(sent[0].src_port, 7040);
    EXPECT_EQ(sent[0].payload, "ball at 1200 -300");
    EXPECT_EQ(sent[1].dst_address, 0x0a000165u);
    EXPECT_EQ(stack->RadioSent(), 2u);

    UDPEndpointReceiveMsg receive(ep, data, 2048);
    receive.Send(ref, program, REPLY, sizeof(receive));
    kernel.Drain(10);
    stack->RadioIn({0x0a000165, 7040, 0xffffffff, 7040, "keeper here"});
    stack->RadioIn({0x0a000165, 7040, 0xffffffff, 9999, "nobody listens"});
    UDPEndpointReceiveMsg got = AwaitReply<UDPEndpointReceiveMsg>();
    EXPECT_EQ(got.error, UDP_SUCCESS);
    EXPECT_EQ(got.size, 11);
    EXPECT_EQ(got.address, IPAddress(10, 0, 1, 101));
    EXPECT_EQ(std::string(reinterpret_cast<char*>(data), 11), "keeper here");
    EXPECT_EQ(stack->RadioReceived(), 2u);
}

// In a world the robot's ports are the robot's: one that another program on the PC holds still
// binds (the PC reaching it on a port of the host's choosing, said in the map) and still gets
// the radio's datagrams; without a world the same bind is refused (AHostPortInUseIsRefused).
TEST_F(IpStackTest, InAWorldAHostPortInUseStillServesTheRadio) {
    stack->SetRadio([](const openr::net::RadioDatagram&) {});
    HostSocket udp_squatter(SOCK_DGRAM);
    ASSERT_TRUE(udp_squatter.Bind(7045 + Offset()));
    HostSocket tcp_squatter(SOCK_STREAM);
    ASSERT_TRUE(tcp_squatter.Bind(7046 + Offset()));
    ASSERT_EQ(listen(tcp_squatter.fd, 1), 0);
    byte* data = nullptr;
    Buffer(64, &data);
    antModuleRef ep = Endpoint(EndpointType_UDP);
    UDPEndpointBindMsg bind_msg(ep, IP_ADDR_ANY, 7045);
    bind_msg.Call(ref, sizeof(bind_msg));
    ASSERT_EQ(bind_msg.error, UDP_SUCCESS);
    ASSERT_GE(notices.size(), 2u);
    EXPECT_EQ(notices[notices.size() - 2].rfind("net: ", 0), 0u);
    EXPECT_NE(notices[notices.size() - 2].find(
                  "bind udp 7045 (host 127.0.0.1:" + std::to_string(7045 + Offset()) +
                  "): Address already in use; the PC reaches it on another port"),
              std::string::npos)
        << notices[notices.size() - 2];
    EXPECT_EQ(notices.back().rfind("net: udp 7045 -> 127.0.0.1:", 0), 0u) << notices.back();
    EXPECT_NE(notices.back(), "net: udp 7045 -> 127.0.0.1:" + std::to_string(7045 + Offset()));

    UDPEndpointReceiveMsg receive(ep, data, 64);
    receive.Send(ref, program, REPLY, sizeof(receive));
    kernel.Drain(10);
    stack->RadioIn({0x0a000165, 7045, 0xffffffff, 7045, "keeper here"});
    UDPEndpointReceiveMsg got = AwaitReply<UDPEndpointReceiveMsg>();
    EXPECT_EQ(got.error, UDP_SUCCESS);
    EXPECT_EQ(std::string(reinterpret_cast<char*>(data), static_cast<size_t>(got.size)),
              "keeper here");

    antModuleRef listener = Endpoint(EndpointType_TCP);
    TCPEndpointListenMsg listen_msg(listener, IP_ADDR_ANY, 7046);
    listen_msg.Send(ref, program, REPLY, sizeof(listen_msg));
    kernel.Drain(10);
    EXPECT_EQ(notices.back().rfind("net: tcp 7046 -> 127.0.0.1:", 0), 0u) << notices.back();
    EXPECT_NE(notices.back(), "net: tcp 7046 -> 127.0.0.1:" + std::to_string(7046 + Offset()));
}

// TCP to a teammate's address goes over the radio as RadioTcp's segments, never to the host;
// the teammate's RST comes back to the program as Sony's "port unreachable". A Call that
// would wait for the radio is refused with one line (the robot's frames would stop with it).
TEST_F(IpStackTest, TcpToATeammateGoesOverTheRadio) {
    std::vector<openr::net::RadioDatagram> sent;
    stack->SetRadio([&](const openr::net::RadioDatagram& d) { sent.push_back(d); });
    antModuleRef ep = Endpoint(EndpointType_TCP);
    TCPEndpointConnectMsg connect_msg(ep, IP_ADDR_ANY, 0, IPAddress(10, 0, 1, 101), 80);
    connect_msg.Send(ref, program, REPLY, sizeof(connect_msg));
    kernel.Drain(10);
    ASSERT_EQ(sent.size(), 1u);
    const openr::net::RadioDatagram syn = sent[0];
    EXPECT_EQ(syn.protocol, openr::net::RADIO_TCP);
    EXPECT_EQ(syn.dst_address, 0x0a000165u);
    EXPECT_EQ(syn.dst_port, 80);
    ASSERT_EQ(syn.payload.size(), openr::net::RadioTcp::HEADER);
    EXPECT_EQ(syn.payload[0], 2);  // SYN
    EXPECT_TRUE(g_replies.empty());
    EXPECT_EQ(stack->RadioConnections(), 1u);

    antModuleRef ep2 = Endpoint(EndpointType_TCP);
    TCPEndpointConnectMsg blocking(ep2, IP_ADDR_ANY, 0, IPAddress(10, 0, 1, 101), 80);
    blocking.Call(ref, sizeof(blocking));
    EXPECT_EQ(blocking.error, TCP_OPERATION_INVALID);
    ASSERT_EQ(notices.size(), 1u);
    EXPECT_NE(notices[0].find("use Send"), std::string::npos) << notices[0];

    // The teammate listens on no port 80: RST, acknowledging the SYN.
    std::string rst(openr::net::RadioTcp::HEADER, '\0');
    rst[0] = 4 | 16;
    std::uint32_t ack = (static_cast<std::uint8_t>(syn.payload[4]) << 24 |
                         static_cast<std::uint8_t>(syn.payload[5]) << 16 |
                         static_cast<std::uint8_t>(syn.payload[6]) << 8 |
                         static_cast<std::uint8_t>(syn.payload[7])) + 1;
    for (int i = 0; i < 4; ++i) rst[8 + i] = static_cast<char>(ack >> (24 - 8 * i));
    stack->RadioIn({0x0a000165, 80, 0x0a000164, syn.src_port, rst, openr::net::RADIO_TCP});
    EXPECT_EQ(AwaitReply<TCPEndpointConnectMsg>().error, TCP_PORT_UNREACHABLE);
    EXPECT_EQ(stack->RadioConnections(), 0u);
}

TEST(NetConfigTest, WlanConfAndHostsAreReadWithTheirLines) {
    NetConfig config;
    std::vector<std::string> errors;
    openr::net::ParseWlanConf(
        "# robot 3\nHOSTNAME=red3\nETHER_IP=10.0.1.13\nETHER_NETMASK=255.255.255.0\n"
        "DNS_SERVER_1=10.0.1.1\nESSID=RoboCup\nIP_GATEWAY=10.0.1.300\nnonsense\n",
        "WLANCONF.TXT", &config, &errors);
    EXPECT_EQ(config.hostname, "red3");
    EXPECT_EQ(config.address, 0x0a00010du);
    EXPECT_EQ(config.Param("ETHER_IP"), "10.0.1.13");
    EXPECT_EQ(config.Param("ESSID"), "RoboCup");
    EXPECT_EQ(config.Broadcast(), 0x0a0001ffu);
    ASSERT_EQ(config.name_servers.size(), 1u);
    ASSERT_EQ(errors.size(), 2u);
    EXPECT_EQ(errors[0], "WLANCONF.TXT:7: error: IP_GATEWAY: not an IPv4 address: \"10.0.1.300\"");
    EXPECT_EQ(errors[1], "WLANCONF.TXT:8: error: expected KEY=VALUE, found \"nonsense\"");
    errors.clear();
    openr::net::ParseHosts("10.0.1.2 pc\n\n10.0.1.x box\n10.0.1.3\n", "HOSTS", &config, &errors);
    ASSERT_EQ(config.hosts.size(), 1u);
    ASSERT_EQ(errors.size(), 2u);
    EXPECT_EQ(errors[0], "HOSTS:3: error: not an IPv4 address: \"10.0.1.x\"");
    EXPECT_EQ(errors[1], "HOSTS:4: error: 10.0.1.3 has no host name");
}

TEST(NetConfigTest, TheCardsSettingsAreReadAndCheckedWithTheirLines) {
    NetConfig config;
    EXPECT_EQ(config.ap_mode, 2);  // WLANDFLT.TXT's values until a file says otherwise
    EXPECT_EQ(config.channel, 3);
    EXPECT_TRUE(config.wep_enable);
    std::vector<std::string> errors;
    openr::net::ParseWlanConf(
        "APMODE = 0\nCHANNEL=11\nWEPENABLE=0\nWEPKEY=0x414924f32\n"
        "CHANNEL=15\nAPMODE=x\n",
        "WLANCONF.TXT", &config, &errors);
    EXPECT_EQ(config.ap_mode, 0);
    EXPECT_EQ(config.channel, 11);
    EXPECT_FALSE(config.wep_enable);
    EXPECT_EQ(config.wep_key, "0x414924f32");
    ASSERT_EQ(errors.size(), 2u);
    EXPECT_EQ(errors[0],
              "WLANCONF.TXT:5: error: CHANNEL: expected a number from 1 to 14, found \"15\"");
    EXPECT_EQ(errors[1],
              "WLANCONF.TXT:6: error: APMODE: expected a number from 0 to 2, found \"x\"");
}

// The robot reads WLANDFLT.TXT when the stick has no WLANCONF.TXT, and only then.
TEST(NetConfigTest, WlanDfltIsReadWhenThereIsNoWlanConf) {
    const std::filesystem::path ms =
        std::filesystem::temp_directory_path() / ("ip_stack_test_ms_" + std::to_string(getpid()));
    const std::filesystem::path conf = ms / "OPEN-R" / "SYSTEM" / "CONF";
    std::filesystem::create_directories(conf);
    std::ofstream(conf / "wlandflt.txt") << "ETHER_IP=10.0.1.21\nCHANNEL=6\n";
    std::vector<std::string> errors;
    NetConfig config = openr::net::LoadNetConfig(ms, &errors);
    EXPECT_TRUE(errors.empty());
    EXPECT_EQ(config.address, 0x0a000115u);
    EXPECT_EQ(config.channel, 6);
    std::ofstream(conf / "WLANCONF.TXT") << "ETHER_IP=10.0.1.22\n";
    config = openr::net::LoadNetConfig(ms, &errors);
    EXPECT_EQ(config.address, 0x0a000116u);
    EXPECT_EQ(config.channel, 3);
    std::filesystem::remove_all(ms);
}

TEST(NetConfigTest, RoutesSendTheRobotsOwnAddressToTheBindAddress) {
    NetConfig config;
    config.bind_address = "127.0.0.2";
    config.routes[0x0a000105] = "192.0.2.7";
    EXPECT_EQ(config.RouteTo(config.address), "127.0.0.2");
    EXPECT_EQ(config.RouteTo(0x0a000105), "192.0.2.7");
    EXPECT_EQ(config.RouteTo(0x0a000102), "127.0.0.1");
    EXPECT_EQ(config.RouteTo(0x7f000005), "127.0.0.5");
}

}  // namespace
