// TCP over the radio: see radio_tcp.h.
#include "net/radio_tcp.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>
#include <vector>

#include "net/ip_stack.h"

namespace openr::net {

namespace {

using aperios::Micros;

constexpr std::uint8_t FIN = 1;
constexpr std::uint8_t SYN = 2;
constexpr std::uint8_t RST = 4;
constexpr std::uint8_t ACK = 16;

constexpr Micros MAX_TIMEOUT = 4'000'000;
// A closed connection whose FIN the peer acknowledged waits this long for the peer's FIN.
constexpr Micros LINGER = 10'000'000;
constexpr double MAX_WINDOW = 65535.0;
// The shortest tail-loss probe: a round trip on the radio is a few 8 ms frames.
constexpr Micros MIN_PROBE = 20'000;

// Sequence numbers wrap: a is before b when b - a is less than half the space.
bool Before(std::uint32_t a, std::uint32_t b) { return static_cast<std::int32_t>(a - b) < 0; }

struct Segment {
    std::uint8_t flags = 0;
    std::uint16_t window = 0;
    std::uint32_t seq = 0;
    std::uint32_t ack = 0;
    std::string data;
};

std::optional<Segment> Parse(const std::string& payload) {
    if (payload.size() < RadioTcp::HEADER) return std::nullopt;
    const auto* b = reinterpret_cast<const std::uint8_t*>(payload.data());
    auto u32 = [b](std::size_t at) {
        return static_cast<std::uint32_t>(b[at]) << 24 | static_cast<std::uint32_t>(b[at + 1]) << 16 |
               static_cast<std::uint32_t>(b[at + 2]) << 8 | b[at + 3];
    };
    Segment s;
    s.flags = b[0];
    s.window = static_cast<std::uint16_t>(b[2] << 8 | b[3]);
    s.seq = u32(4);
    s.ack = u32(8);
    s.data = payload.substr(RadioTcp::HEADER);
    return s;
}

std::string Encode(const Segment& s) {
    std::string out(RadioTcp::HEADER, '\0');
    auto put32 = [&out](std::size_t at, std::uint32_t v) {
        for (int i = 0; i < 4; ++i) out[at + i] = static_cast<char>(v >> (24 - 8 * i));
    };
    out[0] = static_cast<char>(s.flags);
    out[2] = static_cast<char>(s.window >> 8);
    out[3] = static_cast<char>(s.window & 0xff);
    put32(4, s.seq);
    put32(8, s.ack);
    out += s.data;
    return out;
}

}  // namespace

struct Connection {
    RadioTcp::Id id = 0;
    RadioTcp::State state = RadioTcp::State::SYN_SENT;
    Ip4 peer = 0;
    std::uint16_t peer_port = 0;
    std::uint16_t local_port = 0;
    bool detached = false;  // the program closed it
    // Sending: sendq holds the bytes from sequence number sendq_seq on, sent or not.
    std::uint32_t iss = 0;
    std::uint32_t snd_una = 0;
    std::uint32_t snd_nxt = 0;
    std::uint32_t snd_max = 0;  // the highest sent (snd_nxt goes back after a timeout)
    std::uint32_t sendq_seq = 0;
    std::string sendq;
    std::uint32_t peer_window = 0;
    bool fin_queued = false;
    bool fin_acked = false;
    double cwnd = 0;
    double ssthresh = MAX_WINDOW;
    int dupacks = 0;
    bool recovering = false;     // after a fast retransmit, until `recover` is acknowledged
    std::uint32_t recover = 0;
    Micros timer_due = -1;
    bool probe = false;  // the timer is the tail-loss probe, not the retransmission timeout
    // The round trip, measured on one segment at a time (never a retransmitted one).
    double srtt = 0;
    double rttvar = 0;
    std::uint32_t rtt_seq = 0;
    Micros rtt_start = -1;
    Micros timeout = RadioTcp::BASE_TIMEOUT;
    int tries = 0;
    bool lingering = false;
    // Receiving.
    std::uint32_t rcv_nxt = 0;
    std::string recvq;
    // Segments that came past a gap, by sequence number, held (within the window) until
    // the gap fills.
    std::map<std::uint32_t, std::string> out_of_order;
    std::optional<std::uint32_t> fin_at;  // where the peer's FIN is, once one came
    bool fin_received = false;
};

struct RadioTcp::Impl {
    Ip4 address;
    std::size_t mss;
    std::function<void(const RadioDatagram&)> out;
    std::function<Listen(std::uint16_t)> listening;
    std::function<void(std::uint16_t, Id)> accepted;
    std::map<Id, Connection> connections;
    std::map<std::tuple<std::uint16_t, Ip4, std::uint16_t>, Id> by_key;
    Id next_id = 1;
    std::uint32_t next_iss = 0;
    std::uint16_t next_port = 0;
    std::uint64_t retransmissions = 0;

    Impl(Ip4 a, std::size_t mtu, std::function<void(const RadioDatagram&)> o)
        : address(a), mss(mtu - HEADER), out(std::move(o)) {
        // Deterministic, and different per robot, as a stack's clock-driven ISS would be.
        next_iss = a * 2654435761u;
    }

    Connection* Find(Id id) {
        auto it = connections.find(id);
        return it == connections.end() ? nullptr : &it->second;
    }
    const Connection* Find(Id id) const {
        auto it = connections.find(id);
        return it == connections.end() ? nullptr : &it->second;
    }

    Connection& Create(std::uint16_t local_port, Ip4 peer, std::uint16_t peer_port) {
        Id id = next_id++;
        Connection& c = connections[id];
        c.id = id;
        c.peer = peer;
        c.peer_port = peer_port;
        c.local_port = local_port;
        next_iss += 64000;
        c.iss = next_iss;
        c.snd_una = c.iss;
        c.snd_nxt = c.iss + 1;
        c.snd_max = c.snd_nxt;
        c.sendq_seq = c.iss + 1;
        c.cwnd = 2.0 * static_cast<double>(mss);
        by_key[{local_port, peer, peer_port}] = id;
        return c;
    }

    void Erase(Id id) {
        auto it = connections.find(id);
        if (it == connections.end()) return;
        by_key.erase({it->second.local_port, it->second.peer, it->second.peer_port});
        connections.erase(it);
    }

    std::uint16_t Window(const Connection& c) const {
        if (c.detached) return static_cast<std::uint16_t>(RECEIVE_BUFFER);
        return static_cast<std::uint16_t>(RECEIVE_BUFFER - c.recvq.size());
    }

    // One segment from local_port to peer:peer_port, onto the radio.
    void Emit(std::uint16_t local_port, Ip4 peer, std::uint16_t peer_port, const Segment& s) {
        RadioDatagram d;
        d.src_address = address;
        d.src_port = local_port;
        d.dst_address = peer;
        d.dst_port = peer_port;
        d.payload = Encode(s);
        d.protocol = RADIO_TCP;
        out(d);
    }

    void Send(const Connection& c, std::uint8_t flags, std::uint32_t seq, std::string data = {}) {
        Segment s;
        s.flags = flags;
        s.window = Window(c);
        s.seq = seq;
        s.ack = (flags & ACK) ? c.rcv_nxt : 0;
        s.data = std::move(data);
        Emit(c.local_port, c.peer, c.peer_port, s);
    }

    // An RST for a segment that belongs to no connection (RFC 793's reset generation).
    void Reset(const RadioDatagram& to, const Segment& s) {
        Segment r;
        if (s.flags & ACK) {
            r.flags = RST;
            r.seq = s.ack;
        } else {
            r.flags = RST | ACK;
            r.ack = s.seq + static_cast<std::uint32_t>(s.data.size()) + ((s.flags & SYN) ? 1 : 0) +
                    ((s.flags & FIN) ? 1 : 0);
        }
        Emit(to.dst_port, to.src_address, to.src_port, r);
    }

    // The timer for what is in flight: first the tail-loss probe, two round trips, which
    // finds a loss at the end of a window (nothing after it makes duplicate ACKs); after it,
    // and before any round trip is measured, the retransmission timeout.
    void Arm(Connection& c, Micros now) {
        if (c.timer_due >= 0) return;
        c.probe = c.state == State::ESTABLISHED && c.srtt > 0 && c.tries == 0;
        const Micros pto = std::max<Micros>(static_cast<Micros>(2.0 * c.srtt), MIN_PROBE);
        c.timer_due = now + (c.probe ? std::min(pto, c.timeout) : c.timeout);
    }

    void Measure(Connection& c, std::uint32_t ack, Micros now) {
        if (c.rtt_start < 0 || Before(ack, c.rtt_seq)) return;
        const double r = static_cast<double>(now - c.rtt_start);
        c.rtt_start = -1;
        if (c.srtt == 0) {
            c.srtt = r;
            c.rttvar = r / 2.0;
        } else {
            c.rttvar = 0.75 * c.rttvar + 0.25 * std::abs(c.srtt - r);
            c.srtt = 0.875 * c.srtt + 0.125 * r;
        }
    }

    Micros Timeout(const Connection& c) const {
        return std::max<Micros>(BASE_TIMEOUT, static_cast<Micros>(c.srtt + 4.0 * c.rttvar));
    }

    std::uint32_t FinSeq(const Connection& c) const {
        return c.sendq_seq + static_cast<std::uint32_t>(c.sendq.size());
    }

    void Sent(Connection& c, std::uint32_t n) {
        c.snd_nxt += n;
        if (Before(c.snd_max, c.snd_nxt)) c.snd_max = c.snd_nxt;
    }

    // Sends what the windows allow from snd_nxt on; with `force`, at least one
    // segment (a retransmission, or a probe of a closed window).
    void Push(Connection& c, Micros now, bool force = false) {
        if (c.state != State::ESTABLISHED) return;
        const std::uint32_t window = static_cast<std::uint32_t>(
            std::min(static_cast<double>(c.peer_window), c.cwnd));
        while (true) {
            const std::uint32_t in_flight = c.snd_nxt - c.snd_una;
            const std::uint32_t offset = c.snd_nxt - c.sendq_seq;
            if (Before(c.snd_nxt, FinSeq(c))) {
                std::uint32_t room = window > in_flight ? window - in_flight : 0;
                if (room == 0 && force) room = 1;
                if (room == 0) break;
                const std::size_t n =
                    std::min({mss, static_cast<std::size_t>(room), c.sendq.size() - offset});
                if (c.snd_nxt == c.snd_max && c.rtt_start < 0) {
                    c.rtt_start = now;
                    c.rtt_seq = c.snd_nxt + static_cast<std::uint32_t>(n);
                }
                Send(c, ACK, c.snd_nxt, c.sendq.substr(offset, n));
                Sent(c, static_cast<std::uint32_t>(n));
                Arm(c, now);
                force = false;
                continue;
            }
            if (c.fin_queued && c.snd_nxt == FinSeq(c)) {
                Send(c, FIN | ACK, c.snd_nxt);
                Sent(c, 1);
                Arm(c, now);
            }
            break;
        }
        // A window closed with bytes waiting: probe it when the timer runs out.
        if (c.snd_nxt == c.snd_una && Before(c.snd_nxt, FinSeq(c))) Arm(c, now);
    }

    // The first unacknowledged segment, once more (a fast retransmit).
    void SendFirst(Connection& c) {
        ++retransmissions;
        c.rtt_start = -1;
        if (Before(c.snd_una, FinSeq(c))) {
            const std::size_t offset = c.snd_una - c.sendq_seq;
            const std::size_t n = std::min(mss, c.sendq.size() - offset);
            Send(c, ACK, c.snd_una, c.sendq.substr(offset, n));
        } else if (c.fin_queued && c.snd_una == FinSeq(c)) {
            Send(c, FIN | ACK, c.snd_una);
        }
    }

    void GoBack(Connection& c) {
        c.snd_nxt = c.snd_una;
        c.recovering = false;
        c.rtt_start = -1;
        ++retransmissions;
    }

    void Expire(Connection& c, Micros now) {
        c.timer_due = -1;
        if (c.lingering) return Erase(c.id);
        if (c.probe && c.snd_max != c.snd_una) {
            // No ACK for two round trips: the end of the window was lost. Send it again from
            // the first byte unacknowledged (the peer keeps what came past a gap), with the
            // window halved, as for a fast retransmit; the timeout proper comes next.
            c.probe = false;
            const double flight = static_cast<double>(c.snd_max - c.snd_una);
            c.ssthresh = std::max(flight / 2.0, 2.0 * static_cast<double>(mss));
            c.cwnd = c.ssthresh;
            GoBack(c);
            Push(c, now, true);
            c.timer_due = now + c.timeout;
            return;
        }
        c.probe = false;
        if (++c.tries > TRIES) {
            if (c.state == State::SYN_SENT || c.state == State::SYN_RECEIVED ||
                c.state == State::ESTABLISHED) {
                Send(c, RST, c.snd_nxt);
            }
            c.state = State::TIMED_OUT;
            c.sendq.clear();
            if (c.detached) Erase(c.id);
            return;
        }
        c.timeout = std::min(c.timeout * 2, MAX_TIMEOUT);
        switch (c.state) {
            case State::SYN_SENT:
                ++retransmissions;
                Send(c, SYN, c.iss);
                Arm(c, now);
                return;
            case State::SYN_RECEIVED:
                ++retransmissions;
                Send(c, SYN | ACK, c.iss);
                Arm(c, now);
                return;
            case State::ESTABLISHED:
                if (c.snd_max != c.snd_una) {
                    const double flight = static_cast<double>(c.snd_max - c.snd_una);
                    c.ssthresh = std::max(flight / 2.0, 2.0 * static_cast<double>(mss));
                    c.cwnd = static_cast<double>(mss);
                    GoBack(c);
                }
                Push(c, now, true);
                return;
            default:
                return;
        }
    }

    void OnAck(Connection& c, const Segment& s, Micros now) {
        const double m = static_cast<double>(mss);
        if (Before(c.snd_una, s.ack) && !Before(c.snd_max, s.ack)) {
            c.snd_una = s.ack;
            if (Before(c.snd_nxt, c.snd_una)) c.snd_nxt = c.snd_una;
            if (Before(c.sendq_seq, s.ack)) {
                const std::size_t n =
                    std::min(static_cast<std::size_t>(s.ack - c.sendq_seq), c.sendq.size());
                c.sendq.erase(0, n);
                c.sendq_seq += static_cast<std::uint32_t>(n);
            }
            if (c.fin_queued && s.ack == FinSeq(c) + 1) c.fin_acked = true;
            if (c.recovering && Before(s.ack, c.recover)) {
                SendFirst(c);  // a partial acknowledgement: the next hole, at once
            } else {
                if (c.recovering) c.cwnd = c.ssthresh;
                c.recovering = false;
                c.cwnd = std::min(MAX_WINDOW, c.cwnd < c.ssthresh ? c.cwnd + m : c.cwnd + m * m / c.cwnd);
            }
            Measure(c, s.ack, now);
            c.dupacks = 0;
            c.tries = 0;
            c.timeout = Timeout(c);
            c.timer_due = -1;
            if (c.snd_max != c.snd_una) Arm(c, now);
            c.peer_window = s.window;
        } else if (s.ack == c.snd_una) {
            const bool window_moved = s.window != c.peer_window;
            c.peer_window = s.window;
            // A peer that answers a probe of its closed window is there: it only reads slowly.
            if (s.window == 0) c.tries = 0;
            if (s.data.empty() && !(s.flags & FIN) && c.snd_max != c.snd_una && !window_moved) {
                if (++c.dupacks == 3 && !c.recovering) {
                    const double flight = static_cast<double>(c.snd_max - c.snd_una);
                    c.ssthresh = std::max(flight / 2.0, 2.0 * m);
                    c.cwnd = c.ssthresh;
                    c.recovering = true;
                    c.recover = c.snd_max;
                    SendFirst(c);
                    c.timer_due = -1;
                    Arm(c, now);
                }
            }
        }
    }

    // Takes the peer's bytes at rcv_nxt, as far as the window goes, then what waited past
    // the gap they filled.
    void Accept(Connection& c, std::uint32_t seq, const std::string& data) {
        auto take = [&c](std::uint32_t at, const std::string& bytes) {
            const std::uint32_t skip = c.rcv_nxt - at;  // already here
            if (skip >= bytes.size()) return;
            const std::size_t room = c.detached ? bytes.size() : RECEIVE_BUFFER - c.recvq.size();
            const std::size_t n = std::min(room, bytes.size() - skip);
            if (!c.detached) c.recvq.append(bytes, skip, n);
            c.rcv_nxt += static_cast<std::uint32_t>(n);
        };
        if (!Before(c.rcv_nxt, seq)) {
            take(seq, data);
            for (bool more = true; more;) {
                more = false;
                for (auto it = c.out_of_order.begin(); it != c.out_of_order.end(); ++it) {
                    if (Before(c.rcv_nxt, it->first)) continue;
                    take(it->first, it->second);
                    c.out_of_order.erase(it);
                    more = true;
                    break;
                }
            }
        } else if (!c.detached && !data.empty() &&
                   seq - c.rcv_nxt + data.size() <= RECEIVE_BUFFER - c.recvq.size()) {
            c.out_of_order.emplace(seq, data);
        }
        if (c.fin_at && c.rcv_nxt == *c.fin_at && !c.fin_received) {
            c.fin_received = true;
            c.rcv_nxt += 1;
            c.out_of_order.clear();
        }
    }

    void Input(const RadioDatagram& d, Micros now) {
        std::optional<Segment> parsed = Parse(d.payload);
        if (!parsed) return;
        const Segment& s = *parsed;
        auto key = by_key.find({d.dst_port, d.src_address, d.src_port});
        if (key == by_key.end()) {
            if (s.flags & RST) return;
            if ((s.flags & SYN) && !(s.flags & ACK)) {
                const Listen l = listening ? listening(d.dst_port) : Listen::NOBODY;
                if (l == Listen::BUSY) return;  // the peer's retry finds a listener
                if (l == Listen::NOBODY) return Reset(d, s);
                Connection& c = Create(d.dst_port, d.src_address, d.src_port);
                c.state = State::SYN_RECEIVED;
                c.rcv_nxt = s.seq + 1;
                c.peer_window = s.window;
                Send(c, SYN | ACK, c.iss);
                Arm(c, now);
                if (accepted) accepted(d.dst_port, c.id);
                return;
            }
            return Reset(d, s);
        }
        Connection& c = connections.at(key->second);
        if (s.flags & RST) {
            if (c.state == State::SYN_SENT) {
                if (!(s.flags & ACK) || s.ack != c.iss + 1) return;
                c.state = State::REFUSED;
            } else if (c.state == State::SYN_RECEIVED || c.state == State::ESTABLISHED) {
                c.state = State::RESET;
            }
            c.timer_due = -1;
            c.sendq.clear();
            if (c.detached) Erase(c.id);
            return;
        }
        switch (c.state) {
            case State::SYN_SENT:
                if ((s.flags & SYN) && (s.flags & ACK) && s.ack == c.iss + 1) {
                    c.snd_una = c.iss + 1;
                    c.rcv_nxt = s.seq + 1;
                    c.peer_window = s.window;
                    c.state = State::ESTABLISHED;
                    c.tries = 0;
                    c.timeout = BASE_TIMEOUT;
                    c.timer_due = -1;
                    Send(c, ACK, c.snd_nxt);
                    Push(c, now);
                } else if (s.flags & ACK) {
                    Reset(d, s);
                }
                return;
            case State::SYN_RECEIVED:
                if ((s.flags & SYN) && !(s.flags & ACK)) {
                    Send(c, SYN | ACK, c.iss);  // our SYN-ACK was lost
                    return;
                }
                if (!(s.flags & ACK) || s.ack != c.iss + 1) return;
                c.state = State::ESTABLISHED;
                c.snd_una = c.iss + 1;
                c.peer_window = s.window;
                c.tries = 0;
                c.timeout = BASE_TIMEOUT;
                c.timer_due = -1;
                break;
            case State::ESTABLISHED:
                break;
            default:
                return;  // a connection that ended: the program has yet to close it
        }
        if (s.flags & SYN) {
            Send(c, ACK, c.snd_nxt);  // our ACK of the peer's SYN-ACK was lost
            return;
        }
        if (s.flags & ACK) OnAck(c, s, now);
        if (c.detached && !s.data.empty() && Before(c.rcv_nxt, s.seq + s.data.size())) {
            // New data for a program that closed: nobody will read it.
            Send(c, RST, c.snd_nxt);
            return Erase(c.id);
        }
        const bool must_ack = !s.data.empty() || (s.flags & FIN);
        if (!c.fin_received) {
            if (s.flags & FIN) c.fin_at = s.seq + static_cast<std::uint32_t>(s.data.size());
            Accept(c, s.seq, s.data);
        }
        if (must_ack) Send(c, ACK, c.snd_nxt);
        Push(c, now);
        if (c.detached && c.fin_acked) {
            if (c.fin_received) return Erase(c.id);
            if (!c.lingering) {
                c.lingering = true;
                c.timer_due = now + LINGER;
            }
        }
    }
};

RadioTcp::RadioTcp(Ip4 address, std::size_t mtu, std::function<void(const RadioDatagram&)> out)
    : m_impl(std::make_unique<Impl>(address, mtu, std::move(out))) {}

RadioTcp::~RadioTcp() = default;

void RadioTcp::SetListener(std::function<Listen(std::uint16_t)> listening,
                           std::function<void(std::uint16_t, Id)> accepted) {
    m_impl->listening = std::move(listening);
    m_impl->accepted = std::move(accepted);
}

RadioTcp::Id RadioTcp::Connect(Ip4 address, std::uint16_t port, Micros now) {
    Impl& m = *m_impl;
    std::uint16_t local = 0;
    for (int i = 0; i < 16384; ++i) {
        local = static_cast<std::uint16_t>(49152 + m.next_port++ % 16384);
        if (m.by_key.count({local, address, port}) == 0) break;
    }
    Connection& c = m.Create(local, address, port);
    c.state = State::SYN_SENT;
    m.Send(c, SYN, c.iss);
    m.Arm(c, now);
    return c.id;
}

void RadioTcp::Input(const RadioDatagram& datagram, Micros now) { m_impl->Input(datagram, now); }

void RadioTcp::Tick(Micros now) {
    std::vector<Id> due;
    for (const auto& [id, c] : m_impl->connections) {
        if (c.timer_due >= 0 && c.timer_due <= now) due.push_back(id);
    }
    for (Id id : due) {
        if (Connection* c = m_impl->Find(id)) m_impl->Expire(*c, now);
    }
}

RadioTcp::State RadioTcp::StateOf(Id id) const {
    const Connection* c = m_impl->Find(id);
    return c ? c->state : State::GONE;
}

std::uint16_t RadioTcp::LocalPort(Id id) const {
    const Connection* c = m_impl->Find(id);
    return c ? c->local_port : 0;
}

Ip4 RadioTcp::PeerAddress(Id id) const {
    const Connection* c = m_impl->Find(id);
    return c ? c->peer : 0;
}

std::uint16_t RadioTcp::PeerPort(Id id) const {
    const Connection* c = m_impl->Find(id);
    return c ? c->peer_port : 0;
}

void RadioTcp::Write(Id id, const std::uint8_t* data, std::size_t size, Micros now) {
    Connection* c = m_impl->Find(id);
    if (c == nullptr || c->detached || c->fin_queued) return;
    c->sendq.append(reinterpret_cast<const char*>(data), size);
    m_impl->Push(*c, now);
}

std::size_t RadioTcp::Queued(Id id) const {
    const Connection* c = m_impl->Find(id);
    return c ? c->sendq.size() : 0;
}

std::size_t RadioTcp::Available(Id id) const {
    const Connection* c = m_impl->Find(id);
    return c ? c->recvq.size() : 0;
}

std::size_t RadioTcp::Read(Id id, std::uint8_t* to, std::size_t max, Micros now) {
    (void)now;
    Connection* c = m_impl->Find(id);
    if (c == nullptr) return 0;
    const std::size_t free_before = RECEIVE_BUFFER - c->recvq.size();
    const std::size_t n = std::min(max, c->recvq.size());
    std::copy(c->recvq.begin(), c->recvq.begin() + static_cast<std::ptrdiff_t>(n), to);
    c->recvq.erase(0, n);
    // Tell a sender held back by a small window that it has room again.
    const std::size_t half = RECEIVE_BUFFER / 2;
    if (c->state == State::ESTABLISHED && free_before < half && free_before + n >= half) {
        m_impl->Send(*c, ACK, c->snd_nxt);
    }
    return n;
}

bool RadioTcp::PeerClosed(Id id) const {
    const Connection* c = m_impl->Find(id);
    return c != nullptr && c->fin_received;
}

void RadioTcp::Close(Id id, Micros now) {
    Impl& m = *m_impl;
    Connection* c = m.Find(id);
    if (c == nullptr) return;
    c->detached = true;
    c->recvq.clear();
    if (c->state == State::ESTABLISHED) {
        c->fin_queued = true;
        m.Push(*c, now);
        return;
    }
    if (c->state == State::SYN_SENT || c->state == State::SYN_RECEIVED) m.Send(*c, RST, c->snd_nxt);
    m.Erase(id);
}

void RadioTcp::Abort(Id id) {
    Impl& m = *m_impl;
    Connection* c = m.Find(id);
    if (c == nullptr) return;
    if (c->state == State::SYN_SENT || c->state == State::SYN_RECEIVED ||
        c->state == State::ESTABLISHED) {
        m.Send(*c, RST, c->snd_nxt);
    }
    m.Erase(id);
}

std::size_t RadioTcp::Connections() const { return m_impl->connections.size(); }

std::uint64_t RadioTcp::Retransmissions() const { return m_impl->retransmissions; }

}  // namespace openr::net
