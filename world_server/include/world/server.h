// The world's network side on Boost.Asio: an acceptor, a session per robot, and the
// WorldHost interface through which the world itself (or a stand-in) hears about robots
// and answers them. Everything runs on the one thread that runs the io_context; the host's
// callbacks are called there too, so the host needs no locks of its own.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>

#include "world/protocol.h"

namespace world {

class Server;
class Session;
namespace detail {
class AcceptBackoff;
}

// What the server needs from the world. The server calls these on its io_context thread.
class WorldHost {
public:
    virtual ~WorldHost() = default;

    // What OnJoin decides: a Welcome (its robot_id is the robot's id from now on), or a
    // reason to refuse the robot, sent to it in a Reject.
    struct JoinResult {
        std::optional<Welcome> welcome;
        std::string reject_reason;
    };

    // Called once, by the Server's constructor, before any robot can connect.
    virtual void Attach(Server& server) {}
    // A robot said Hello. peer is "address:port".
    virtual JoinResult OnJoin(const Hello& hello, const std::string& peer) = 0;
    // A joined robot sent its input for a tick.
    virtual void OnInput(uint32_t robot_id, const RobotTick& tick) = 0;
    // A joined robot answered a CameraRequest. A host that never asks ignores it.
    virtual void OnCameraImage(uint32_t robot_id, const CameraImage& image) {}
    // A UDP datagram a robot's program sent to other robots (the radio).
    virtual void OnRadio(uint32_t robot_id, const RadioPacket& packet) {}
    // A robot run with --cpu reported its objects' CPU (protocol.h). A host that does not
    // show it ignores it.
    virtual void OnCpuReport(uint32_t robot_id, const CpuReport& report) {}
    // A joined robot is gone: it closed, its frames were garbled, or the server dropped it.
    // Its id is no longer valid for Send. Not called for a robot that never joined.
    virtual void OnLeave(uint32_t robot_id, const std::string& reason) = 0;
    // The server stopped: no more calls follow. A host cancels its timers here, so that the
    // io_context can run out of work and return.
    virtual void OnStop() {}
};

struct ServerOptions {
    // Loopback unless told otherwise: serving other machines is a deliberate choice.
    std::string bind_address = "127.0.0.1";
    // 0 picks a free port (tests); Port() tells which.
    uint16_t port = 5210;
    // A connection that has not said Hello by then is closed.
    std::chrono::milliseconds handshake_timeout{2000};
    // A robot whose unsent frames pile up past this is not reading; it is closed, so that a
    // stuck peer cannot make the server's memory grow.
    size_t max_write_queue_bytes = 1024 * 1024;
    // Where log lines go (one line per call, no newline); stderr when empty.
    std::function<void(const std::string&)> log;
};

// What the server holds, for tests and monitoring of its memory.
struct ServerStats {
    size_t sessions = 0;              // connections open, joined or not
    size_t joined = 0;                // robots joined
    size_t live_session_objects = 0;  // Session objects not yet destroyed
    size_t buffered_bytes = 0;        // bytes in read and write buffers over all sessions
    uint64_t accepted_total = 0;      // connections accepted since start
};

class Server {
public:
    // Binds and listens at once (a bad address or a port in use throws
    // boost::system::system_error); accepts once the io_context runs.
    Server(boost::asio::io_context& io, ServerOptions options, WorldHost& host);
    ~Server();
    Server(const Server&) = delete;
    Server& operator=(const Server&) = delete;

    uint16_t Port() const { return m_port; }
    boost::asio::io_context& Context() { return m_io; }

    // Queues a message for a joined robot; false if no such robot is joined.
    bool Send(uint32_t robot_id, const Message& message);
    // Calls make for every joined robot and sends what it returns (nothing: sends nothing).
    void Broadcast(const std::function<std::optional<WorldTick>(uint32_t robot_id)>& make);
    // Sends the robot a Bye with the reason, closes it and logs the reason with its peer.
    // The host's OnLeave is called for it as for any robot that leaves.
    void Drop(uint32_t robot_id, const std::string& reason);
    // "address:port (name)" for a joined robot, for the host's own log lines.
    std::string Describe(uint32_t robot_id) const;
    void Log(const std::string& line) const;

    // Stops accepting and closes every session. Call on the io_context thread (post it).
    void Stop();

    // Call on the io_context thread.
    ServerStats Stats() const;
    // The same from any other thread, while the io_context runs on its own thread.
    ServerStats StatsFromOtherThread();

private:
    friend class Session;

    void Accept();
    // A session finished its handshake: it is now the robot with this id.
    void Joined(const std::shared_ptr<Session>& session, uint32_t robot_id);
    // A session closed; if it had joined, the host hears of it.
    void Closed(const std::shared_ptr<Session>& session, const std::string& reason);

    boost::asio::io_context& m_io;
    ServerOptions m_options;
    WorldHost& m_host;
    boost::asio::ip::tcp::acceptor m_acceptor;
    // After a failed accept (out of descriptors) the next waits on this timer.
    boost::asio::steady_timer m_accept_timer;
    std::unique_ptr<detail::AcceptBackoff> m_accept_backoff;
    uint16_t m_port = 0;
    bool m_stopped = false;
    std::set<std::shared_ptr<Session>> m_sessions;
    std::map<uint32_t, std::shared_ptr<Session>> m_robots;
    // Shared with the sessions, which may outlive the server by their pending handlers.
    std::shared_ptr<size_t> m_live_session_objects;
    uint64_t m_accepted_total = 0;
};

}  // namespace world
