// TCP between robots over the world's radio.
//
// A robot's TCP to another robot's address (one the radio reaches, see
// IpStack) cannot use the host's sockets: it must travel through the world,
// in lock-step, lost, delayed and capped as the link model says, like the
// robots' UDP. RadioTcp is the transport for that: a small TCP over the
// radio's datagrams (protocol 6 on the wire), with what a connection needs on
// a lossy link and nothing more:
//
// - the three-way handshake; a SYN to a port nobody listens on is answered
//   with RST (the connect sees "port unreachable"), one to a port whose
//   listeners are all busy is dropped (the peer's retry finds the next one),
//   one to nobody times out;
// - cumulative acknowledgements, a receive window (flow control: a reader
//   that stops holds its sender back, bounded memory on both sides),
//   retransmission from the first unacknowledged byte on a timeout (200 ms,
//   doubling, 8 tries) or on three duplicate acknowledgements;
// - a congestion window (slow start, then one segment per round trip;
//   halved on a fast retransmit, one segment after a timeout), so that a
//   sender finds the link's bandwidth instead of flooding it;
// - FIN for a close (after the data queued before it), RST for an abort and
//   for anything that arrives for a connection that is gone.
//
// No out-of-order queue (what arrives past a gap is dropped and sent again),
// no RTT estimate (a fixed base timeout; the radio's round trip is tens of
// milliseconds), no urgent data, no options. All time is the robot's virtual
// time, so a lock-step match repeats exactly.
//
// Segment header, 12 bytes, big-endian, before the data: flags (u8: 1 FIN,
// 2 SYN, 4 RST, 16 ACK), 0 (u8), window (u16, bytes), seq (u32), ack (u32).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "aperios/kernel.h"
#include "net/net_config.h"

namespace openr::net {

struct RadioDatagram;

class RadioTcp {
public:
    using Id = std::uint32_t;
    enum class State {
        SYN_SENT,
        SYN_RECEIVED,
        ESTABLISHED,
        REFUSED,    // the peer answered the SYN with RST
        RESET,      // the peer reset an open connection
        TIMED_OUT,  // the peer stopped answering
        GONE,       // no such connection
    };
    // What a SYN to a port finds.
    enum class Listen { ACCEPT, BUSY, NOBODY };

    static constexpr std::size_t HEADER = 12;
    static constexpr std::size_t RECEIVE_BUFFER = 32 * 1024;
    static constexpr aperios::Micros BASE_TIMEOUT = 200'000;
    static constexpr int TRIES = 8;

    // `out` sends one datagram (protocol 6) over the radio; `mtu` is the most
    // a datagram's payload may hold, header included.
    RadioTcp(Ip4 address, std::size_t mtu, std::function<void(const RadioDatagram&)> out);
    ~RadioTcp();
    RadioTcp(const RadioTcp&) = delete;
    RadioTcp& operator=(const RadioTcp&) = delete;

    // Asked for every SYN that opens a connection to a local port; after
    // ACCEPT, `accepted` names the new connection (still in SYN_RECEIVED).
    void SetListener(std::function<Listen(std::uint16_t port)> listening,
                     std::function<void(std::uint16_t port, Id id)> accepted);

    // A new connection to address:port from a fresh local port.
    Id Connect(Ip4 address, std::uint16_t port, aperios::Micros now);
    // A datagram of protocol 6 for this robot.
    void Input(const RadioDatagram& datagram, aperios::Micros now);
    // Runs the timers that are due.
    void Tick(aperios::Micros now);

    State StateOf(Id id) const;
    std::uint16_t LocalPort(Id id) const;
    Ip4 PeerAddress(Id id) const;
    std::uint16_t PeerPort(Id id) const;

    // Queues bytes to send (the caller bounds a connection's queue with Queued).
    void Write(Id id, const std::uint8_t* data, std::size_t size, aperios::Micros now);
    // Bytes written and not yet acknowledged.
    std::size_t Queued(Id id) const;
    // Bytes arrived in order and not yet read; up to `max` of them read.
    std::size_t Available(Id id) const;
    std::size_t Read(Id id, std::uint8_t* to, std::size_t max, aperios::Micros now);
    // The peer has closed its side (its FIN arrived; bytes before it may be unread).
    bool PeerClosed(Id id) const;

    // The program is done with the connection: a FIN after the queued bytes
    // (the connection lives on, detached, until the FIN is acknowledged or
    // the peer stops answering), or at once an RST.
    void Close(Id id, aperios::Micros now);
    void Abort(Id id);

    std::size_t Connections() const;
    // Segments sent again (timeouts and fast retransmits), for tests and the
    // benchmark.
    std::uint64_t Retransmissions() const;

    struct Impl;

private:
    std::unique_ptr<Impl> m_impl;
};

}  // namespace openr::net
