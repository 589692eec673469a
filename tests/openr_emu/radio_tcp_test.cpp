// RadioTcp, the TCP between robots over the world's radio, on a link of our
// own: datagrams delayed by whole 8 ms frames, lost at a seeded rate or over
// a byte budget per frame, as the world's link model does. Two robots'
// stacks, A (10.0.1.1) and B (10.0.1.2), run frame by frame.
#include "net/radio_tcp.h"

#include <gtest/gtest.h>

#include <deque>
#include <random>
#include <string>

#include "net/ip_stack.h"

namespace {

using openr::net::Ip4;
using openr::net::RadioDatagram;
using openr::net::RadioTcp;
using State = RadioTcp::State;

constexpr Ip4 A_ADDRESS = 0x0a000101;  // 10.0.1.1
constexpr Ip4 B_ADDRESS = 0x0a000102;  // 10.0.1.2
constexpr aperios::Micros FRAME = 8000;
constexpr std::size_t MTU = 1472;

// Both ways share one link. What it cannot carry in a frame waits in a queue of `queue`
// datagrams, as the world's radio_queue; beyond that it is lost.
struct Link {
    double loss = 0;
    int delay_frames = 1;
    std::size_t bytes_per_frame = 0;  // 0: no cap
    std::size_t queue = 16;
    std::mt19937 rng{42};
    struct Flight {
        int due;
        RadioDatagram d;
    };
    std::deque<Flight> flights;
    std::deque<RadioDatagram> waiting;
    int frame = 0;
    std::size_t sent_this_frame = 0;
    std::uint64_t carried = 0, lost = 0;

    void Send(const RadioDatagram& d) {
        EXPECT_EQ(d.protocol, openr::net::RADIO_TCP);
        EXPECT_LE(d.payload.size(), MTU);
        if (bytes_per_frame && (sent_this_frame + d.payload.size() > bytes_per_frame ||
                                !waiting.empty())) {
            if (waiting.size() >= queue) {
                ++lost;
            } else {
                waiting.push_back(d);
            }
            return;
        }
        Carry(d);
    }
    void Carry(const RadioDatagram& d) {
        sent_this_frame += d.payload.size();
        if (std::uniform_real_distribution<double>(0, 1)(rng) < loss) {
            ++lost;
            return;
        }
        ++carried;
        flights.push_back(Flight{frame + delay_frames, d});
    }
    void NextFrame() {
        ++frame;
        sent_this_frame = 0;
        while (!waiting.empty() && sent_this_frame + waiting.front().payload.size() <= bytes_per_frame) {
            RadioDatagram d = waiting.front();
            waiting.pop_front();
            Carry(d);
        }
    }
};

class RadioTcpTest : public ::testing::Test {
protected:
    Link link;
    RadioTcp a{A_ADDRESS, MTU, [this](const RadioDatagram& d) { link.Send(d); }};
    RadioTcp b{B_ADDRESS, MTU, [this](const RadioDatagram& d) { link.Send(d); }};
    aperios::Micros now = 0;
    // What B's listener on port 80 does with a SYN, and the connection it took.
    RadioTcp::Listen b_listen = RadioTcp::Listen::ACCEPT;
    RadioTcp::Id b_conn = 0;

    void SetUp() override {
        b.SetListener(
            [this](std::uint16_t port) { return port == 80 ? b_listen : RadioTcp::Listen::NOBODY; },
            [this](std::uint16_t, RadioTcp::Id id) {
                b_conn = id;
                b_listen = RadioTcp::Listen::BUSY;  // one listening endpoint, now taken
            });
    }

    void Frame() {
        link.NextFrame();
        now += FRAME;
        std::deque<Link::Flight> later;
        std::deque<Link::Flight> due;
        for (Link::Flight& f : link.flights) (f.due <= link.frame ? due : later).push_back(f);
        link.flights.swap(later);
        for (Link::Flight& f : due) (f.d.dst_address == A_ADDRESS ? a : b).Input(f.d, now);
        a.Tick(now);
        b.Tick(now);
    }
    void Frames(int n) {
        for (int i = 0; i < n; ++i) Frame();
    }
    template <typename Done>
    bool RunUntil(Done done, int max_frames) {
        for (int i = 0; i < max_frames; ++i) {
            if (done()) return true;
            Frame();
        }
        return done();
    }
    RadioTcp::Id Open() {
        RadioTcp::Id id = a.Connect(B_ADDRESS, 80, now);
        EXPECT_TRUE(RunUntil([&] { return a.StateOf(id) == State::ESTABLISHED && b_conn &&
                                          b.StateOf(b_conn) == State::ESTABLISHED; },
                             500));
        return id;
    }
    static std::string Pattern(std::size_t n, unsigned seed) {
        std::mt19937 rng(seed);
        std::string s(n, '\0');
        for (char& c : s) c = static_cast<char>(rng());
        return s;
    }
    // Moves `data` from one side to the other, writing as the sender's queue allows and reading
    // all that arrives; true when every byte came, in order.
    bool Transfer(RadioTcp& from, RadioTcp::Id from_id, RadioTcp& to, RadioTcp::Id to_id,
                  const std::string& data, std::string* got, int max_frames) {
        std::size_t written = 0;
        std::uint8_t buffer[4096];
        for (int i = 0; i < max_frames && got->size() < data.size(); ++i) {
            while (written < data.size() && from.Queued(from_id) < 64 * 1024) {
                std::size_t n = std::min<std::size_t>(8192, data.size() - written);
                from.Write(from_id, reinterpret_cast<const std::uint8_t*>(data.data()) + written, n,
                           now);
                written += n;
            }
            while (std::size_t n = to.Read(to_id, buffer, sizeof buffer, now)) {
                got->append(reinterpret_cast<char*>(buffer), n);
            }
            Frame();
        }
        return *got == data;
    }
};

TEST_F(RadioTcpTest, AHandshakeOpensAConnectionBothWays) {
    RadioTcp::Id id = Open();
    EXPECT_EQ(a.PeerAddress(id), B_ADDRESS);
    EXPECT_EQ(a.PeerPort(id), 80);
    EXPECT_GE(a.LocalPort(id), 49152);
    EXPECT_EQ(b.PeerAddress(b_conn), A_ADDRESS);
    EXPECT_EQ(b.PeerPort(b_conn), a.LocalPort(id));
    EXPECT_EQ(b.LocalPort(b_conn), 80);
    EXPECT_EQ(a.Retransmissions(), 0u);
}

TEST_F(RadioTcpTest, BytesArriveWholeAndInOrderBothWays) {
    RadioTcp::Id id = Open();
    const std::string there = Pattern(200 * 1024, 1);
    const std::string back = Pattern(150 * 1024, 2);
    std::string got_there, got_back;
    EXPECT_TRUE(Transfer(a, id, b, b_conn, there, &got_there, 5000));
    EXPECT_TRUE(Transfer(b, b_conn, a, id, back, &got_back, 5000));
    EXPECT_EQ(got_there.size(), there.size());
    EXPECT_EQ(got_back.size(), back.size());
}

TEST_F(RadioTcpTest, ALossyLinkLosesNothingTheProgramSees) {
    link.loss = 0.2;
    RadioTcp::Id id = Open();
    const std::string data = Pattern(100 * 1024, 3);
    std::string got;
    EXPECT_TRUE(Transfer(a, id, b, b_conn, data, &got, 20000)) << got.size() << " of " << data.size();
    EXPECT_GT(a.Retransmissions(), 0u);
    EXPECT_GT(link.lost, 0u);
}

// Over a link that carries 3 kB a frame (375 kB/s) and queues 16 datagrams, the congestion
// window keeps the sender near what the link carries: most of what it sends arrives, and
// the transfer takes less than twice the link's own time.
TEST_F(RadioTcpTest, ASenderFindsTheLinksBandwidth) {
    link.bytes_per_frame = 3000;
    RadioTcp::Id id = Open();
    const std::string data = Pattern(300 * 1024, 4);
    std::string got;
    const int start = link.frame;
    EXPECT_TRUE(Transfer(a, id, b, b_conn, data, &got, 20000)) << got.size();
    const int frames = link.frame - start;
    EXPECT_LT(frames, 2 * static_cast<int>(data.size() / 3000)) << frames << " frames";
    EXPECT_LT(link.lost * 10, link.carried) << link.lost << " lost, " << link.carried << " carried";
}

TEST_F(RadioTcpTest, AClosedPortRefusesAndAMissingRobotTimesOut) {
    RadioTcp::Id refused = a.Connect(B_ADDRESS, 81, now);
    EXPECT_TRUE(RunUntil([&] { return a.StateOf(refused) == State::REFUSED; }, 50));
    RadioTcp::Id nobody = a.Connect(0x0a000109, 80, now);  // no robot has 10.0.1.9
    Frames(100);
    EXPECT_EQ(a.StateOf(nobody), State::SYN_SENT);  // still trying after 0.8 s
    EXPECT_TRUE(RunUntil([&] { return a.StateOf(nobody) == State::TIMED_OUT; }, 10000));
    EXPECT_GE(a.Retransmissions(), static_cast<std::uint64_t>(RadioTcp::TRIES));
    a.Abort(refused);
    a.Abort(nobody);
    EXPECT_EQ(a.Connections(), 0u);
}

TEST_F(RadioTcpTest, ABusyListenerIsTriedAgainUntilItListens) {
    b_listen = RadioTcp::Listen::BUSY;
    RadioTcp::Id id = a.Connect(B_ADDRESS, 80, now);
    Frames(50);
    EXPECT_EQ(a.StateOf(id), State::SYN_SENT);
    EXPECT_EQ(b_conn, 0u);
    b_listen = RadioTcp::Listen::ACCEPT;
    EXPECT_TRUE(RunUntil([&] { return a.StateOf(id) == State::ESTABLISHED; }, 1000));
    EXPECT_NE(b_conn, 0u);
}

// A reader that stops holds its sender back: B holds no more than its window, A keeps the
// rest, the connection stays up through a minute of not reading, and then everything comes.
TEST_F(RadioTcpTest, AReaderThatStopsHoldsItsSenderBack) {
    RadioTcp::Id id = Open();
    const std::string data = Pattern(200 * 1024, 5);
    a.Write(id, reinterpret_cast<const std::uint8_t*>(data.data()), data.size(), now);
    Frames(60 * 125);
    EXPECT_EQ(b.Available(b_conn), RadioTcp::RECEIVE_BUFFER);
    EXPECT_EQ(a.Queued(id), data.size() - RadioTcp::RECEIVE_BUFFER);
    EXPECT_EQ(a.StateOf(id), State::ESTABLISHED);
    std::string got;
    std::uint8_t buffer[4096];
    for (int i = 0; i < 5000 && got.size() < data.size(); ++i) {
        while (std::size_t n = b.Read(b_conn, buffer, sizeof buffer, now)) {
            got.append(reinterpret_cast<char*>(buffer), n);
        }
        Frame();
    }
    EXPECT_EQ(got, data);
}

TEST_F(RadioTcpTest, ACloseDeliversWhatCameBeforeItThenTheEnd) {
    link.loss = 0.1;
    RadioTcp::Id id = Open();
    const std::string data = Pattern(20000, 6);
    a.Write(id, reinterpret_cast<const std::uint8_t*>(data.data()), data.size(), now);
    a.Close(id, now);
    std::string got;
    std::uint8_t buffer[4096];
    EXPECT_TRUE(RunUntil(
        [&] {
            while (std::size_t n = b.Read(b_conn, buffer, sizeof buffer, now)) {
                got.append(reinterpret_cast<char*>(buffer), n);
            }
            return b.PeerClosed(b_conn) && b.Available(b_conn) == 0;
        },
        5000));
    EXPECT_EQ(got, data);
    b.Close(b_conn, now);
    EXPECT_TRUE(RunUntil([&] { return a.Connections() == 0 && b.Connections() == 0; }, 5000))
        << a.Connections() << " " << b.Connections();
}

TEST_F(RadioTcpTest, AnAbortResetsThePeerAndDataAfterACloseIsRefused) {
    RadioTcp::Id id = Open();
    a.Abort(id);
    EXPECT_TRUE(RunUntil([&] { return b.StateOf(b_conn) == State::RESET; }, 50));
    b.Abort(b_conn);

    b_listen = RadioTcp::Listen::ACCEPT;
    b_conn = 0;
    id = Open();
    b.Close(b_conn, now);  // B's program is done; A writes on
    Frames(10);
    const std::string more = "anyone there?";
    a.Write(id, reinterpret_cast<const std::uint8_t*>(more.data()), more.size(), now);
    EXPECT_TRUE(RunUntil([&] { return a.StateOf(id) == State::RESET; }, 50));
    EXPECT_TRUE(a.PeerClosed(id));  // B's FIN came first
}

// The same seed gives the same run: two connections over links of one seed lose the same
// segments and end at the same frame.
TEST(RadioTcpRepeat, TheSameSeedGivesTheSameRun) {
    auto run = [](unsigned seed) {
        Link link;
        link.loss = 0.15;
        link.rng.seed(seed);
        std::string log;
        RadioTcp a{A_ADDRESS, MTU, [&](const RadioDatagram& d) {
                       link.Send(d);
                       log += std::to_string(link.frame) + ":" + std::to_string(d.payload.size()) + " ";
                   }};
        RadioTcp b{B_ADDRESS, MTU, [&](const RadioDatagram& d) { link.Send(d); }};
        RadioTcp::Id b_conn = 0;
        b.SetListener([](std::uint16_t) { return RadioTcp::Listen::ACCEPT; },
                      [&](std::uint16_t, RadioTcp::Id id) { b_conn = id; });
        aperios::Micros now = 0;
        RadioTcp::Id id = a.Connect(B_ADDRESS, 80, now);
        const std::string data(50000, 'x');
        bool written = false;
        std::size_t got = 0;
        std::uint8_t buffer[4096];
        for (int frame = 1; frame < 5000 && got < data.size(); ++frame) {
            link.frame = frame;
            now += FRAME;
            std::deque<Link::Flight> later, due;
            for (Link::Flight& f : link.flights) (f.due <= frame ? due : later).push_back(f);
            link.flights.swap(later);
            for (Link::Flight& f : due) (f.d.dst_address == A_ADDRESS ? a : b).Input(f.d, now);
            a.Tick(now);
            b.Tick(now);
            if (!written && a.StateOf(id) == State::ESTABLISHED) {
                a.Write(id, reinterpret_cast<const std::uint8_t*>(data.data()), data.size(), now);
                written = true;
            }
            if (b_conn) {
                while (std::size_t n = b.Read(b_conn, buffer, sizeof buffer, now)) got += n;
            }
        }
        EXPECT_EQ(got, data.size());
        return log;
    };
    const std::string first = run(9);
    EXPECT_EQ(first, run(9));
    EXPECT_NE(first, run(10));
}

}  // namespace
