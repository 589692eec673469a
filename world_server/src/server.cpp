// Sessions and the acceptor, shaped as Asio's chat server: each session owns its socket,
// a decoder fed by its reads and a queue of frames to write; every handler holds the session
// through shared_from_this(), so a session lives exactly as long as an operation needs it.
#include "world/server.h"

#include <array>
#include <deque>
#include <future>
#include <iostream>
#include <stdexcept>
#include <utility>
#include <vector>

#include <boost/asio/post.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>

#include "accept_backoff.h"

namespace world {

namespace asio = boost::asio;
using asio::ip::tcp;

// How long a closing session waits for its last frames to be written.
constexpr std::chrono::milliseconds CLOSE_LINGER{500};

class Session : public std::enable_shared_from_this<Session> {
public:
    Session(tcp::socket socket, Server& server, std::shared_ptr<size_t> live_counter)
        : m_socket(std::move(socket)), m_handshake_timer(m_socket.get_executor()), m_server(server),
          m_live_counter(std::move(live_counter)) {
        ++*m_live_counter;
        boost::system::error_code ec;
        tcp::endpoint remote = m_socket.remote_endpoint(ec);
        m_peer = ec ? std::string("unknown peer")
                    : remote.address().to_string() + ":" + std::to_string(remote.port());
    }
    ~Session() { --*m_live_counter; }

    void Start() {
        auto self = shared_from_this();
        m_handshake_timer.expires_after(m_server.m_options.handshake_timeout);
        m_handshake_timer.async_wait([this, self](const boost::system::error_code& ec) {
            if (!ec && !m_joined) Close("no Hello within the handshake timeout", false);
        });
        Read();
    }

    void Send(const Message& message) {
        if (m_closed) return;
        std::vector<uint8_t> frame;
        try {
            frame = EncodeFrame(message);
        } catch (const std::length_error& error) {
            // The host let through something that does not fit a frame: this peer loses its
            // session, the world and every other robot go on.
            Close(std::string("cannot send ") + TypeName(static_cast<uint8_t>(TypeOf(message))) +
                      ": " + error.what(),
                  false);
            return;
        }
        m_queued_bytes += frame.size();
        if (m_queued_bytes > m_server.m_options.max_write_queue_bytes) {
            Close("not reading: " + std::to_string(m_queued_bytes) + " bytes queued", false);
            return;
        }
        bool idle = m_write_queue.empty();
        m_write_queue.push_back(std::move(frame));
        if (idle) Write();
    }

    // Closes the connection after sending what is queued plus, if given, a last message.
    // The server and host forget the session now; the socket closes once the write is done.
    void Close(const std::string& reason, bool say_bye, std::optional<Message> last = {}) {
        if (m_closed) return;
        // The server lets go of this session below; it must last until this call returns.
        auto self = shared_from_this();
        if (last) Send(*last);
        if (say_bye) Send(Bye{reason.substr(0, MAX_REASON_LENGTH)});
        m_closed = true;
        m_handshake_timer.cancel();
        m_server.Closed(self, reason);
        if (m_write_queue.empty()) {
            Shutdown();
            return;
        }
        // A peer that reads nothing must not keep a closed session alive: give the last
        // frames a moment, then close regardless.
        m_handshake_timer.expires_after(CLOSE_LINGER);
        m_handshake_timer.async_wait([this, self](const boost::system::error_code& ec) {
            if (!ec) Shutdown();
        });
    }

    // Closes at once, with nothing more written: the server is stopping.
    void Abort() {
        m_closed = true;
        m_handshake_timer.cancel();
        m_write_queue.clear();
        m_queued_bytes = 0;
        Shutdown();
    }

    const std::string& Peer() const { return m_peer; }
    const std::string& Name() const { return m_name; }
    uint32_t RobotId() const { return m_robot_id; }
    bool IsJoined() const { return m_joined; }
    size_t BufferedBytes() const { return m_decoder.Buffered() + m_queued_bytes; }
    std::string Describe() const { return m_name.empty() ? m_peer : m_peer + " (" + m_name + ")"; }

private:
    void Read() {
        auto self = shared_from_this();
        m_socket.async_read_some(
            asio::buffer(m_read_buffer), [this, self](boost::system::error_code ec, size_t length) {
                if (m_closed) return;
                if (ec) {
                    Close(ec == asio::error::eof ? "closed the connection"
                                                 : "read failed: " + ec.message(),
                          false);
                    return;
                }
                m_decoder.Feed(m_read_buffer.data(), length);
                while (!m_closed) {
                    std::optional<Message> message = m_decoder.Next();
                    if (!message) break;
                    Handle(std::move(*message));
                }
                if (m_closed) return;
                if (m_decoder.Failed()) {
                    const DecodeError& error = *m_decoder.Error();
                    std::string reason =
                        std::string(DecodeErrorKindName(error.kind)) + ": " + error.reason;
                    if (!m_joined) {
                        Close(reason, false, Message{Reject{reason.substr(0, MAX_REASON_LENGTH)}});
                    } else {
                        Close(reason, true);
                    }
                    return;
                }
                Read();
            });
    }

    void Handle(Message message) {
        if (!m_joined) {
            auto* hello = std::get_if<Hello>(&message);
            if (!hello) {
                std::string reason = std::string("expected Hello, got ") +
                                     TypeName(static_cast<uint8_t>(TypeOf(message)));
                Close(reason, false, Message{Reject{reason}});
                return;
            }
            if (hello->model != MODEL_ERS210) {
                std::string reason = "model \"" + hello->model + "\" is not " + MODEL_ERS210;
                Close(reason, false, Message{Reject{reason}});
                return;
            }
            WorldHost::JoinResult result = m_server.m_host.OnJoin(*hello, m_peer);
            if (!result.welcome) {
                Close("refused: " + result.reject_reason, false,
                      Message{Reject{result.reject_reason.substr(0, MAX_REASON_LENGTH)}});
                return;
            }
            // Named only once the host accepted the name: until then it may hold anything,
            // a newline included, and it goes into log lines.
            m_name = hello->robot_name;
            m_joined = true;
            m_robot_id = result.welcome->robot_id;
            m_handshake_timer.cancel();
            m_server.Joined(shared_from_this(), m_robot_id);
            Send(*result.welcome);
            return;
        }
        if (auto* tick = std::get_if<RobotTick>(&message)) {
            m_server.m_host.OnInput(m_robot_id, *tick);
        } else if (auto* image = std::get_if<CameraImage>(&message)) {
            m_server.m_host.OnCameraImage(m_robot_id, *image);
        } else if (auto* radio = std::get_if<RadioPacket>(&message)) {
            m_server.m_host.OnRadio(m_robot_id, *radio);
        } else if (auto* cpu = std::get_if<CpuReport>(&message)) {
            m_server.m_host.OnCpuReport(m_robot_id, *cpu);
        } else if (auto* bye = std::get_if<Bye>(&message)) {
            Close("said Bye: " + bye->reason, false);
        } else {
            Close(std::string("unexpected ") + TypeName(static_cast<uint8_t>(TypeOf(message))) +
                      " from a robot",
                  true);
        }
    }

    void Write() {
        auto self = shared_from_this();
        asio::async_write(m_socket, asio::buffer(m_write_queue.front()),
                          [this, self](boost::system::error_code ec, size_t) {
                              if (m_write_queue.empty()) return;  // aborted
                              m_queued_bytes -= m_write_queue.front().size();
                              m_write_queue.pop_front();
                              if (ec) {
                                  m_write_queue.clear();
                                  m_queued_bytes = 0;
                                  if (!m_closed) Close("write failed: " + ec.message(), false);
                                  Shutdown();
                                  return;
                              }
                              if (!m_write_queue.empty()) {
                                  Write();
                              } else if (m_closed) {
                                  Shutdown();
                              }
                          });
    }

    void Shutdown() {
        m_handshake_timer.cancel();
        boost::system::error_code ignored;
        m_socket.shutdown(tcp::socket::shutdown_both, ignored);
        m_socket.close(ignored);
    }

    tcp::socket m_socket;
    asio::steady_timer m_handshake_timer;
    Server& m_server;
    std::shared_ptr<size_t> m_live_counter;
    std::string m_peer;
    std::string m_name;
    uint32_t m_robot_id = 0;
    bool m_joined = false;
    bool m_closed = false;
    Decoder m_decoder;
    std::array<uint8_t, 4096> m_read_buffer{};
    std::deque<std::vector<uint8_t>> m_write_queue;
    size_t m_queued_bytes = 0;
};

Server::Server(asio::io_context& io, ServerOptions options, WorldHost& host)
    : m_io(io), m_options(std::move(options)), m_host(host), m_acceptor(io), m_accept_timer(io),
      m_accept_backoff(std::make_unique<detail::AcceptBackoff>()),
      m_live_session_objects(std::make_shared<size_t>(0)) {
    tcp::endpoint endpoint(asio::ip::make_address(m_options.bind_address), m_options.port);
    m_acceptor.open(endpoint.protocol());
    m_acceptor.set_option(tcp::acceptor::reuse_address(true));
    m_acceptor.bind(endpoint);
    m_acceptor.listen();
    m_port = m_acceptor.local_endpoint().port();
    m_host.Attach(*this);
    Accept();
}

Server::~Server() {
    m_accept_timer.cancel();
    // Sessions still referenced by pending handlers must not call back into a dead server.
    for (const auto& session : m_sessions) session->Abort();
}

void Server::Accept() {
    m_acceptor.async_accept([this](boost::system::error_code ec, tcp::socket socket) {
        if (m_stopped) return;
        if (!ec) {
            m_accept_backoff->OnSuccess();
            ++m_accepted_total;
            // Lock-step frames are small and each waits for an answer: do not let Nagle's
            // algorithm hold them back.
            boost::system::error_code ignored;
            socket.set_option(tcp::no_delay(true), ignored);
            auto session =
                std::make_shared<Session>(std::move(socket), *this, m_live_session_objects);
            m_sessions.insert(session);
            session->Start();
        } else if (ec == asio::error::operation_aborted) {
            return;
        } else {
            const std::string line =
                m_accept_backoff->OnFailure(ec.message(), std::chrono::steady_clock::now());
            if (!line.empty()) Log("world: " + line);
            // Out of descriptors the same connection fails again at once: wait, do not spin.
            m_accept_timer.expires_after(detail::AcceptBackoff::RETRY);
            m_accept_timer.async_wait([this](const boost::system::error_code& timer_ec) {
                if (!timer_ec && !m_stopped) Accept();
            });
            return;
        }
        Accept();
    });
}

void Server::Joined(const std::shared_ptr<Session>& session, uint32_t robot_id) {
    m_robots[robot_id] = session;
    Log("world: " + session->Describe() + " joined as robot " + std::to_string(robot_id));
}

void Server::Closed(const std::shared_ptr<Session>& session, const std::string& reason) {
    m_sessions.erase(session);
    Log("world: " + session->Describe() + " closed: " + reason);
    if (session->IsJoined()) {
        auto it = m_robots.find(session->RobotId());
        if (it != m_robots.end() && it->second == session) {
            m_robots.erase(it);
            if (!m_stopped) m_host.OnLeave(session->RobotId(), reason);
        }
    }
}

bool Server::Send(uint32_t robot_id, const Message& message) {
    auto it = m_robots.find(robot_id);
    if (it == m_robots.end()) return false;
    // A send that overflows the queue closes the session, which removes it from m_robots.
    std::shared_ptr<Session> session = it->second;
    session->Send(message);
    return true;
}

void Server::Broadcast(const std::function<std::optional<WorldTick>(uint32_t robot_id)>& make) {
    // Copy the ids: a send that overflows a queue closes that robot and edits m_robots.
    std::vector<uint32_t> ids;
    ids.reserve(m_robots.size());
    for (const auto& entry : m_robots) ids.push_back(entry.first);
    for (uint32_t id : ids) {
        if (std::optional<WorldTick> tick = make(id)) Send(id, *tick);
    }
}

void Server::Drop(uint32_t robot_id, const std::string& reason) {
    auto it = m_robots.find(robot_id);
    if (it == m_robots.end()) return;
    std::shared_ptr<Session> session = it->second;
    session->Close("dropped: " + reason, true);
}

std::string Server::Describe(uint32_t robot_id) const {
    auto it = m_robots.find(robot_id);
    if (it == m_robots.end()) return "robot " + std::to_string(robot_id);
    return it->second->Describe();
}

void Server::Log(const std::string& line) const {
    if (m_options.log) {
        m_options.log(line);
    } else {
        std::cerr << line << '\n';
    }
}

void Server::Stop() {
    if (m_stopped) return;
    m_stopped = true;
    boost::system::error_code ignored;
    m_acceptor.close(ignored);
    m_accept_timer.cancel();
    std::set<std::shared_ptr<Session>> sessions;
    sessions.swap(m_sessions);
    m_robots.clear();
    for (const auto& session : sessions) session->Abort();
    m_host.OnStop();
}

ServerStats Server::Stats() const {
    ServerStats stats;
    stats.sessions = m_sessions.size();
    stats.joined = m_robots.size();
    stats.live_session_objects = *m_live_session_objects;
    stats.accepted_total = m_accepted_total;
    for (const auto& session : m_sessions) stats.buffered_bytes += session->BufferedBytes();
    return stats;
}

ServerStats Server::StatsFromOtherThread() {
    std::promise<ServerStats> promise;
    std::future<ServerStats> future = promise.get_future();
    asio::post(m_io, [this, &promise] { promise.set_value(Stats()); });
    return future.get();
}

}  // namespace world
