// IPStack: the robot's network stack (ANT) as a system object, over the
// host's sockets.
//
// Programs reach it as on the robot: antStackRef("IPStack"), then
// antEnvMsg::Call (the entry runs at once and answers in place) or Send (the
// message comes back, results filled in, to the sender's selector through
// the scheduler, so object code sees the robot's message order). It serves
// shared buffers (antEnvCreateSharedBufferMsg, Map/UnMap), TCP endpoints
// (listen, connect, send, receive, close, abort), UDP endpoints (bind,
// connect, send, receive, close, broadcast), the name service from the
// robot's host table, and the registry parameters (ETHER_IP, ...).
//
// Every failure is answered with the code Sony's headers give for it
// (TCP_CONNECTION_CLOSED, TCP_BUFFER_INVALID, TCP_CONNECTION_BUSY, ...) and
// one notice line naming the object; the robot runs on.
//
// The robot's port P is the host's port P + port_offset on the bind
// address; each listen or bind prints "net: tcp P -> ADDR:HOSTPORT" (udp for
// UDP) once. Host I/O runs only inside Poll(), which the runner calls between
// messages, so no object code ever runs on another thread.
#pragma once

#include <OID.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "aperios/kernel.h"
#include "net/net_config.h"

namespace openr::net {

// One robot port served on the host.
struct PortMapping {
    std::string protocol;  // "tcp" or "udp"
    int robot_port = 0;
    std::string host_address;
    int host_port = 0;
};

// The IP protocol numbers a RadioDatagram carries.
constexpr std::uint8_t RADIO_UDP = 17;
constexpr std::uint8_t RADIO_TCP = 6;  // a segment of RadioTcp (radio_tcp.h)

// A datagram between robots, on the robots' wireless LAN (the world's
// radio): UDP, or a segment of TCP between robots. Addresses are the robots'
// own, in host order.
struct RadioDatagram {
    Ip4 src_address = 0;
    std::uint16_t src_port = 0;
    Ip4 dst_address = 0;  // 255.255.255.255 or the subnet's broadcast: every robot
    std::uint16_t dst_port = 0;
    std::string payload;
    std::uint8_t protocol = RADIO_UDP;
};

class IpStack {
public:
    IpStack(aperios::Kernel& kernel, NetConfig config);
    ~IpStack();
    IpStack(const IpStack&) = delete;
    IpStack& operator=(const IpStack&) = delete;

    // Adds the IPStack object to the kernel; returns its OID.
    OID Install();

    // Runs the host I/O that is ready; with max_wait > 0, first waits up to
    // that long (wall clock) for some to be.
    void Poll(aperios::Micros max_wait);

    // Where notices go (the port map lines, refused requests); default stderr.
    void SetNoticeSink(std::function<void(const std::string&)> sink);
    // Checked while a Call waits for the network (a blocking listen, say):
    // true ends the wait with the request failed.
    void SetInterruptCheck(std::function<bool()> interrupted);

    // With a radio (the robot plays in a world), UDP datagrams to the robot's
    // subnet (broadcasts, and unicasts to addresses no --net-route sends to
    // the host) go to `send` instead of the host's sockets, and so does TCP
    // to such an address (RadioTcp's segments); a listen takes connections
    // from the radio as well as from the host. The world's datagrams for this
    // robot come in through RadioIn; RadioTick runs TCP's timers (the runner
    // calls it every frame).
    void SetRadio(std::function<void(const RadioDatagram&)> send);
    void RadioIn(const RadioDatagram& datagram);
    void RadioTick();
    // Radio TCP connections open or closing, and segments it sent again.
    std::size_t RadioConnections() const;
    std::uint64_t RadioRetransmissions() const;
    std::uint64_t RadioSent() const;
    std::uint64_t RadioReceived() const;

    const NetConfig& Config() const;
    const std::vector<PortMapping>& Mappings() const;
    std::size_t EndpointCount() const;
    std::size_t BufferCount() const;

    struct Impl;

private:
    std::unique_ptr<Impl> m_impl;
};

}  // namespace openr::net
