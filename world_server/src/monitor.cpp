// The web monitor's server (monitor.h) on Boost.Beast: an acceptor, an HTTP session per
// connection that serves the page, /state, /info and the camera images, and a WebSocket
// session per browser that the push timer feeds with snapshots. As in server.cpp, every
// handler holds its session through shared_from_this(), and every session holds the Impl,
// so that a handler that runs after Stop() finds its objects alive and the stopped flag set.
#include "world/monitor.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "accept_backoff.h"

namespace world {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

namespace {

// A browser keeps an idle page's connection open; a connection that sends nothing for this
// long is closed, so that forgotten ones do not pile up.
constexpr std::chrono::seconds HTTP_IDLE_TIMEOUT{30};
// Commands are a few dozen bytes; anything much larger is not one.
constexpr size_t MAX_COMMAND_BYTES = 4096;
// Answers to commands are never dropped, but a client that sends commands without reading
// the answers is closed once this many messages wait beyond the snapshot bound.
constexpr size_t MAX_QUEUED_REPLIES = 64;
// Speed factors the backend is asked for; outside this the world would stand or race.
constexpr double MIN_SPEED = 0.01;
constexpr double MAX_SPEED = 100.0;

std::string ContentType(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    if (ext == ".html") return "text/html; charset=utf-8";
    if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
    if (ext == ".css") return "text/css; charset=utf-8";
    if (ext == ".png") return "image/png";
    if (ext == ".svg") return "image/svg+xml";
    if (ext == ".json") return "application/json";
    return "application/octet-stream";
}

// A page file's name is plain: letters, digits, '.', '-', '_' and '/' between them, no
// "..", so that a request cannot leave web_root.
bool SafeWebPath(const std::string& path) {
    if (path.empty() || path.find("..") != std::string::npos || path.front() == '/') {
        return false;
    }
    for (char c : path) {
        bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                  c == '.' || c == '-' || c == '_' || c == '/';
        if (!ok) return false;
    }
    return true;
}

std::optional<std::string> ReadWholeFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

using Json = nlohmann::json;
// What the monitor writes keeps its members in the order given, as the format above lists them.
using OrderedJson = nlohmann::ordered_json;

// Deep enough for any message of ours; a deeper text is refused.
constexpr int MAX_JSON_DEPTH = 32;

// A message as text. Every string in it is UTF-8 by then (Displayable, or parsed JSON); the
// replacement is only a guard, so that an encoding slip can never end the process.
std::string Text(const OrderedJson& message) {
    return message.dump(-1, ' ', false, OrderedJson::error_handler_t::replace);
}

// A browser drops a WebSocket whose text is not UTF-8, so a name in some other encoding (a
// robot names itself) is shown with its non-ASCII bytes as '?' instead.
std::string Displayable(std::string text) {
    bool ascii = true;
    for (const char c : text) ascii = ascii && static_cast<unsigned char>(c) < 0x80;
    if (ascii) return text;  // the common case, and valid UTF-8 as it is
    try {
        (void)Json(text).dump();
    } catch (const Json::type_error&) {
        for (char& c : text) {
            if (static_cast<unsigned char>(c) >= 0x80) c = '?';
        }
    }
    return text;
}

// A number as the monitor writes it: nine significant digits, enough for a millimetre pose
// and a heading, so that a snapshot stays short. Not finite stays so, and is written as null
// (JSON has no NaN), so that one bad value cannot make the whole line unreadable.
double Rounded(double value) {
    if (!std::isfinite(value)) return value;
    char buffer[32];
    const auto written =
        std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 9);
    double rounded = value;
    std::from_chars(buffer, written.ptr, rounded);
    return rounded;
}

std::string ErrorJson(const std::string& message) {
    OrderedJson error;
    error["type"] = "error";
    error["message"] = message;
    return Text(error);
}

// A number member that must be there and finite.
std::optional<double> NumberMember(const Json& command, const std::string& key,
                                   std::string& error) {
    auto value = command.find(key);
    if (value == command.end()) {
        error = "missing \"" + key + "\"";
        return std::nullopt;
    }
    if (!value->is_number() || !std::isfinite(value->get<double>())) {
        error = "\"" + key + "\" must be a number";
        return std::nullopt;
    }
    return value->get<double>();
}

}  // namespace

class WsSession;
class HttpSession;

class Monitor::Impl : public std::enable_shared_from_this<Impl> {
public:
    Impl(asio::io_context& io, MonitorOptions options, MonitorBackend* backend)
        : m_options(std::move(options)), m_backend(backend), m_acceptor(io), m_timer(io),
          m_accept_timer(io), m_start(std::chrono::steady_clock::now()) {
        tcp::endpoint endpoint(asio::ip::make_address(m_options.bind_address), m_options.port);
        m_acceptor.open(endpoint.protocol());
        m_acceptor.set_option(asio::socket_base::reuse_address(true));
        m_acceptor.bind(endpoint);
        m_acceptor.listen();
        if (m_backend && m_options.record_path) {
            m_record.open(*m_options.record_path, std::ios::out | std::ios::trunc);
            if (!m_record) {
                throw std::runtime_error(m_options.record_path->string() +
                                         ": cannot open the recording for writing");
            }
        }
    }

    void LoadReplay(const std::filesystem::path& recording) {
        std::optional<std::string> text = ReadWholeFile(recording);
        if (!text) throw std::runtime_error(recording.string() + ": cannot read the recording");
        // Every line must be a snapshot, so that the page never meets a broken one.
        std::istringstream lines(*text);
        std::string line;
        int number = 0;
        while (std::getline(lines, line)) {
            ++number;
            if (line.empty()) continue;
            std::string error;
            std::optional<Json> value = ParseJson(line, &error);
            if (!value) {
                throw std::runtime_error(recording.string() + ":" + std::to_string(number) +
                                         ": error: not JSON: " + error);
            }
            auto type = value->find("type");
            if (type == value->end() || *type != "snapshot" || !value->contains("robots")) {
                throw std::runtime_error(recording.string() + ":" + std::to_string(number) +
                                         ": error: not a monitor snapshot");
            }
            ++m_replay_frames;
        }
        m_replay = std::move(*text);
    }

    void Start() {
        Accept();
        if (m_backend) ArmTimer();
    }

    void Stop();

    uint16_t Port() const {
        boost::system::error_code ec;
        tcp::endpoint endpoint = m_acceptor.local_endpoint(ec);
        return ec ? 0 : endpoint.port();
    }

    MonitorStats Stats() const {
        MonitorStats stats = m_stats;
        stats.clients = m_clients.size();
        return stats;
    }

    bool Stopped() const { return m_stopped; }

    // Why a WebSocket upgrade may not control the world: its Origin is another site's. A
    // browser sends the Origin of the page that opens the socket, so any page open on this
    // machine could otherwise pause the world or move robots; a request without one comes
    // from a program, not a page. The monitor's own origins are http://127.0.0.1, localhost
    // or [::1] and the bound address, at its port; MonitorOptions::allowed_origins adds
    // others ("*": any).
    std::optional<std::string> OriginRefusal(const http::request<http::string_body>& request) const {
        const auto field = request.find(http::field::origin);
        if (field == request.end()) return std::nullopt;
        const std::string origin(field->value());
        const std::string port = ":" + std::to_string(Port());
        for (const std::string& host :
             {std::string("127.0.0.1"), std::string("localhost"), std::string("[::1]"),
              m_options.bind_address}) {
            if (origin == "http://" + host + port) return std::nullopt;
        }
        for (const std::string& allowed : m_options.allowed_origins) {
            if (allowed == "*" || allowed == origin) return std::nullopt;
        }
        std::string shown = origin.substr(0, 200);
        for (char& c : shown) {
            if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
        }
        return "origin " + shown + " is not the monitor's own (http://127.0.0.1" + port +
               "); allow it with --monitor-origin " + shown;
    }
    const MonitorOptions& Options() const { return m_options; }

    void Log(const std::string& line) const {
        if (m_options.log) {
            m_options.log(line);
        } else {
            std::cerr << "aibo-monitor: " << line << std::endl;
        }
    }

    http::response<http::string_body> Handle(const http::request<http::string_body>& request);
    // A command from a WebSocket client: the answer for it, and whether the world changed.
    std::string Command(const std::string& text, bool& changed);
    void Broadcast();
    void RecordTick(uint64_t tick);
    void WriteRecord(const std::string& line);

    void AddClient(const std::shared_ptr<WsSession>& session) { m_clients.insert(session); }
    void RemoveClient(const std::shared_ptr<WsSession>& session) { m_clients.erase(session); }
    void AddHttp(HttpSession* session) { m_http.insert(session); }
    void RemoveHttp(HttpSession* session) { m_http.erase(session); }
    void CountDropped() { ++m_stats.frames_dropped; }
    std::string CurrentSnapshot() const;

private:
    void Accept();
    void ArmTimer() {
        m_timer.expires_after(m_options.push_interval);
        m_timer.async_wait([self = shared_from_this()](const boost::system::error_code& ec) {
            if (ec || self->m_stopped) return;
            // Snapshots nobody sees and nobody records would only cost time.
            if (!self->m_clients.empty() || self->m_record.is_open()) self->Broadcast();
            self->ArmTimer();
        });
    }
    std::string InfoJson() const;

    MonitorOptions m_options;
    MonitorBackend* m_backend;  // null in replay mode
    tcp::acceptor m_acceptor;
    asio::steady_timer m_timer;
    asio::steady_timer m_accept_timer;  // the next accept after a failed one
    detail::AcceptBackoff m_accept_backoff;
    std::chrono::steady_clock::time_point m_start;
    std::ofstream m_record;
    std::string m_replay;
    size_t m_replay_frames = 0;
    std::set<std::shared_ptr<WsSession>> m_clients;
    std::set<HttpSession*> m_http;
    MonitorStats m_stats;
    bool m_stopped = false;
};

class WsSession : public std::enable_shared_from_this<WsSession> {
public:
    WsSession(tcp::socket socket, std::shared_ptr<Monitor::Impl> impl)
        : m_ws(std::move(socket)), m_impl(std::move(impl)) {}

    void Start(http::request<http::string_body> request) {
        // The HTTP session's deadline no longer applies; the WebSocket keeps its own.
        beast::get_lowest_layer(m_ws).expires_never();
        m_ws.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
        m_ws.read_message_max(MAX_COMMAND_BYTES);
        // Known from the handshake on, so that Stop() closes a client still shaking hands.
        m_impl->AddClient(shared_from_this());
        m_ws.async_accept(request, [self = shared_from_this()](beast::error_code ec) {
            if (ec || self->m_impl->Stopped() || self->m_closed) {
                self->Close();
                return;
            }
            self->m_open = true;
            // A new page draws the world at once, not after the next push.
            std::string snapshot = self->m_impl->CurrentSnapshot();
            if (!snapshot.empty()) {
                self->Send(std::make_shared<const std::string>(std::move(snapshot)), true);
            }
            self->Read();
        });
    }

    // Queues a message; a snapshot (droppable) is dropped while the client is behind.
    void Send(std::shared_ptr<const std::string> message, bool droppable) {
        if (!m_open) return;
        size_t bound = m_impl->Options().max_queued_messages;
        if (droppable && m_queue.size() >= bound) {
            m_impl->CountDropped();
            return;
        }
        if (m_queue.size() >= bound + MAX_QUEUED_REPLIES) {
            m_impl->Log("closing a WebSocket client that reads no answers");
            Close();
            return;
        }
        m_queue.push_back(std::move(message));
        if (m_queue.size() == 1) Write();
    }

    void Close() {
        if (m_closed) return;
        m_open = false;
        m_closed = true;
        // The queue stays: a write in flight still reads its front; the write's handler,
        // aborted by the close below, lets go of it.
        m_impl->RemoveClient(shared_from_this());
        boost::system::error_code ignored;
        beast::get_lowest_layer(m_ws).socket().shutdown(tcp::socket::shutdown_both, ignored);
        beast::get_lowest_layer(m_ws).socket().close(ignored);
    }

private:
    void Read() {
        m_ws.async_read(m_buffer, [self = shared_from_this()](beast::error_code ec, size_t) {
            if (ec) {
                // A message over the size bound ends the connection (Beast fails the
                // stream); everything else that is bad is answered in OnMessage.
                self->Close();
                return;
            }
            if (self->m_impl->Stopped()) return;
            std::string text = beast::buffers_to_string(self->m_buffer.data());
            self->m_buffer.consume(self->m_buffer.size());
            bool changed = false;
            std::string answer = self->m_impl->Command(text, changed);
            self->Send(std::make_shared<const std::string>(std::move(answer)), false);
            if (changed) self->m_impl->Broadcast();
            if (self->m_open) self->Read();
        });
    }

    void Write() {
        m_ws.text(true);
        m_ws.async_write(asio::buffer(*m_queue.front()),
                         [self = shared_from_this()](beast::error_code ec, size_t) {
                             self->m_queue.pop_front();
                             if (ec || self->m_closed) {
                                 self->m_queue.clear();
                                 self->Close();
                                 return;
                             }
                             if (!self->m_queue.empty()) self->Write();
                         });
    }

    websocket::stream<beast::tcp_stream> m_ws;
    std::shared_ptr<Monitor::Impl> m_impl;
    beast::flat_buffer m_buffer;
    std::deque<std::shared_ptr<const std::string>> m_queue;
    bool m_open = false;
    bool m_closed = false;
};

class HttpSession : public std::enable_shared_from_this<HttpSession> {
public:
    HttpSession(tcp::socket socket, std::shared_ptr<Monitor::Impl> impl)
        : m_stream(std::move(socket)), m_impl(std::move(impl)) {
        m_impl->AddHttp(this);
    }
    ~HttpSession() { m_impl->RemoveHttp(this); }

    void Start() { Read(); }

    void Close() {
        boost::system::error_code ignored;
        m_stream.socket().shutdown(tcp::socket::shutdown_both, ignored);
        m_stream.socket().close(ignored);
    }

private:
    void Read() {
        m_parser.emplace();
        m_parser->body_limit(MAX_COMMAND_BYTES);
        m_stream.expires_after(HTTP_IDLE_TIMEOUT);
        http::async_read(
            m_stream, m_buffer, *m_parser,
            [self = shared_from_this()](beast::error_code ec, size_t) { self->OnRead(ec); });
    }

    void OnRead(beast::error_code ec) {
        if (ec || m_impl->Stopped()) {
            Close();
            return;
        }
        http::request<http::string_body> request = m_parser->release();
        if (websocket::is_upgrade(request)) {
            std::string target(request.target());
            if ((target == "/ws" || target.rfind("/ws?", 0) == 0) &&
                !m_impl->OriginRefusal(request)) {
                std::make_shared<WsSession>(m_stream.release_socket(), m_impl)
                    ->Start(std::move(request));
                return;
            }
        }
        auto response =
            std::make_shared<http::response<http::string_body>>(m_impl->Handle(request));
        m_stream.expires_after(HTTP_IDLE_TIMEOUT);
        http::async_write(
            m_stream, *response,
            [self = shared_from_this(), response](beast::error_code write_ec, size_t) {
                if (write_ec || response->need_eof() || self->m_impl->Stopped()) {
                    self->Close();
                    return;
                }
                self->Read();
            });
    }

    beast::tcp_stream m_stream;
    std::shared_ptr<Monitor::Impl> m_impl;
    beast::flat_buffer m_buffer;
    std::optional<http::request_parser<http::string_body>> m_parser;
};

void Monitor::Impl::Accept() {
    m_acceptor.async_accept(
        [self = shared_from_this()](boost::system::error_code ec, tcp::socket socket) {
            if (self->m_stopped) return;
            if (!ec) {
                self->m_accept_backoff.OnSuccess();
                std::make_shared<HttpSession>(std::move(socket), self)->Start();
            } else if (ec == asio::error::operation_aborted) {
                return;
            } else {
                const std::string line =
                    self->m_accept_backoff.OnFailure(ec.message(), std::chrono::steady_clock::now());
                if (!line.empty()) self->Log(line);
                // Out of descriptors the same connection fails again at once: wait, do not spin.
                self->m_accept_timer.expires_after(detail::AcceptBackoff::RETRY);
                self->m_accept_timer.async_wait([self](const boost::system::error_code& timer_ec) {
                    if (!timer_ec && !self->m_stopped) self->Accept();
                });
                return;
            }
            self->Accept();
        });
}

void Monitor::Impl::Stop() {
    if (m_stopped) return;
    m_stopped = true;
    boost::system::error_code ignored;
    m_acceptor.close(ignored);
    m_timer.cancel();
    m_accept_timer.cancel();
    // Close() removes the session from the set: iterate over copies.
    std::set<std::shared_ptr<WsSession>> clients = m_clients;
    for (const auto& client : clients) client->Close();
    std::set<HttpSession*> sessions = m_http;
    for (HttpSession* session : sessions) session->Close();
    if (m_record.is_open()) m_record.close();
}

std::string Monitor::Impl::CurrentSnapshot() const {
    if (!m_backend) return {};
    auto t_ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                    std::chrono::steady_clock::now() - m_start)
                    .count();
    return SnapshotJson(m_backend->Snapshot(), m_backend->RobotInfo(), m_backend->Paused(),
                        m_backend->Speed(), static_cast<uint64_t>(t_ms));
}

void Monitor::Impl::Broadcast() {
    if (!m_backend || m_stopped) return;
    auto snapshot = std::make_shared<const std::string>(CurrentSnapshot());
    ++m_stats.snapshots_pushed;
    if (m_options.record_every_ticks == 0) WriteRecord(*snapshot);
    std::set<std::shared_ptr<WsSession>> clients = m_clients;
    for (const auto& client : clients) client->Send(snapshot, true);
}

void Monitor::Impl::WriteRecord(const std::string& line) {
    if (!m_record.is_open()) return;
    // Flushed per line, so that a recording cut short by a crash is still readable.
    m_record << line << '\n' << std::flush;
    if (!m_record) {
        Log(m_options.record_path->string() + ": write failed; recording stopped");
        m_record.close();
    }
}

void Monitor::Impl::RecordTick(uint64_t tick) {
    if (!m_backend || m_stopped || m_options.record_every_ticks == 0) return;
    if (tick % m_options.record_every_ticks != 0) return;
    const uint64_t world_ms = tick * 8;
    WriteRecord(SnapshotJson(m_backend->Snapshot(), m_backend->RobotInfo(), m_backend->Paused(),
                             m_backend->Speed(), world_ms));
}

std::string Monitor::Impl::InfoJson() const {
    const FieldSpec& f = m_options.field;
    OrderedJson info;
    info["mode"] = m_backend ? "live" : "replay";
    if (!m_backend) info["frames"] = m_replay_frames;
    info["push_interval_ms"] = m_options.push_interval.count();
    info["field"] = {{"field_length", Rounded(f.field_length)},
                     {"field_width", Rounded(f.field_width)},
                     {"wall_margin", Rounded(f.wall_margin)},
                     {"goal_width", Rounded(f.goal_width)},
                     {"goal_depth", Rounded(f.goal_depth)},
                     {"goal_post_radius", Rounded(f.goal_post_radius)},
                     {"ball_radius", Rounded(f.ball_radius)}};
    return Text(info);
}

http::response<http::string_body> Monitor::Impl::Handle(
    const http::request<http::string_body>& request) {
    auto respond = [&](http::status status, const std::string& type, std::string body) {
        http::response<http::string_body> response{status, request.version()};
        response.set(http::field::server, "aibo-monitor");
        response.set(http::field::content_type, type);
        response.set(http::field::cache_control, "no-store");
        response.keep_alive(request.keep_alive());
        response.body() = std::move(body);
        response.prepare_payload();
        if (request.method() == http::verb::head) response.body().clear();
        return response;
    };
    auto not_found = [&](const std::string& what) {
        return respond(http::status::not_found, "text/plain; charset=utf-8", what + "\n");
    };

    if (request.method() != http::verb::get && request.method() != http::verb::head) {
        return respond(http::status::method_not_allowed, "text/plain; charset=utf-8",
                       "only GET and HEAD\n");
    }
    std::string target(request.target());
    std::string path = target.substr(0, target.find('?'));

    if (path == "/ws") {
        if (std::optional<std::string> refused = OriginRefusal(request)) {
            Log("refused a WebSocket: " + *refused);
            return respond(http::status::forbidden, "text/plain; charset=utf-8", *refused + "\n");
        }
    }
    if (path == "/state") {
        if (!m_backend) return not_found("replay mode: no live world (see /recording.jsonl)");
        return respond(http::status::ok, "application/json", CurrentSnapshot());
    }
    if (path == "/info") return respond(http::status::ok, "application/json", InfoJson());
    if (path == "/recording.jsonl") {
        if (m_backend) return not_found("live mode: no recording is being replayed");
        return respond(http::status::ok, "application/x-ndjson", m_replay);
    }
    if (path == "/ws") {
        return respond(http::status::upgrade_required, "text/plain; charset=utf-8",
                       "/ws is a WebSocket\n");
    }
    const std::string camera_prefix = "/camera/";
    if (path.rfind(camera_prefix, 0) == 0) {
        std::string rest = path.substr(camera_prefix.size());
        size_t digits = 0;
        while (digits < rest.size() && rest[digits] >= '0' && rest[digits] <= '9') ++digits;
        if (digits == 0 || digits > 9 || rest.substr(digits) != ".png") {
            return not_found("camera images are /camera/<robot id>.png");
        }
        int id = std::stoi(rest.substr(0, digits));
        std::optional<std::string> png;
        if (m_options.camera_png) png = m_options.camera_png(id);
        if (!png) return not_found("no camera image from robot " + std::to_string(id));
        return respond(http::status::ok, "image/png", std::move(*png));
    }

    std::string file = path == "/" ? "index.html" : path.substr(1);
    if (!SafeWebPath(file)) return not_found("no such page");
    std::filesystem::path full = m_options.web_root / file;
    std::optional<std::string> body = ReadWholeFile(full);
    if (!body || std::filesystem::is_directory(full)) return not_found("no such page: " + file);
    return respond(http::status::ok, ContentType(full), std::move(*body));
}

std::string Monitor::Impl::Command(const std::string& text, bool& changed) {
    changed = false;
    auto reject = [&](const std::string& message) {
        ++m_stats.commands_rejected;
        return ErrorJson(message);
    };
    std::string error;
    std::optional<Json> command = ParseJson(text, &error);
    if (!command) return reject("not JSON: " + error);
    if (!command->is_object()) return reject("a command is a JSON object");
    auto cmd = command->find("cmd");
    if (cmd == command->end() || !cmd->is_string()) {
        return reject("a command needs \"cmd\" (a string)");
    }
    const std::string name = cmd->get<std::string>();
    if (!m_backend) return reject("replay mode: the recording cannot be changed");

    if (name == "pause" || name == "resume") {
        m_backend->SetPaused(name == "pause");
    } else if (name == "step") {
        if (!m_backend->Paused()) return reject("step: pause the world first");
        m_backend->StepOnce();
    } else if (name == "speed") {
        std::optional<double> value = NumberMember(*command, "value", error);
        if (!value) return reject("speed: " + error);
        if (*value < MIN_SPEED || *value > MAX_SPEED) {
            return reject("speed: the factor must lie in [0.01, 100]");
        }
        m_backend->SetSpeed(*value);
    } else if (name == "place_robot") {
        std::optional<double> id = NumberMember(*command, "id", error);
        if (!id) return reject("place_robot: " + error);
        if (*id != std::floor(*id) || std::fabs(*id) > 1e9) {
            return reject("place_robot: \"id\" must be an integer");
        }
        std::optional<double> x = NumberMember(*command, "x", error);
        if (!x) return reject("place_robot: " + error);
        std::optional<double> y = NumberMember(*command, "y", error);
        if (!y) return reject("place_robot: " + error);
        int robot_id = static_cast<int>(*id);
        WorldState state = m_backend->Snapshot();
        const Robot* robot = FindRobot(state, robot_id);
        if (!robot) return reject("place_robot: no robot " + std::to_string(robot_id));
        double heading = robot->heading;
        if (command->contains("heading")) {
            std::optional<double> given = NumberMember(*command, "heading", error);
            if (!given) return reject("place_robot: " + error);
            heading = *given;
        }
        if (!m_backend->PlaceRobot(robot_id, *x, *y, heading)) {
            const std::string why = m_backend->PlaceRefusal();
            return reject("place_robot: " +
                          (why.empty() ? "robot " + std::to_string(robot_id) + " cannot stand there"
                                       : why));
        }
    } else if (name == "place_ball") {
        std::optional<double> x = NumberMember(*command, "x", error);
        if (!x) return reject("place_ball: " + error);
        std::optional<double> y = NumberMember(*command, "y", error);
        if (!y) return reject("place_ball: " + error);
        if (!m_backend->PlaceBall(*x, *y)) {
            const std::string why = m_backend->PlaceRefusal();
            return reject("place_ball: " + (why.empty() ? "the ball cannot lie there" : why));
        }
    } else {
        return reject("unknown command \"" + name +
                      "\" (pause, resume, step, speed, place_robot, place_ball)");
    }
    ++m_stats.commands_ok;
    changed = true;
    OrderedJson ok;
    ok["type"] = "ok";
    ok["cmd"] = name;
    return Text(ok);
}

Monitor::Monitor(asio::io_context& io, MonitorOptions options, MonitorBackend& backend)
    : m_impl(std::make_shared<Impl>(io, std::move(options), &backend)) {
    m_impl->Start();
}

Monitor::Monitor(asio::io_context& io, MonitorOptions options,
                 const std::filesystem::path& recording)
    : m_impl(std::make_shared<Impl>(io, std::move(options), nullptr)) {
    m_impl->LoadReplay(recording);
    m_impl->Start();
}

Monitor::~Monitor() { m_impl->Stop(); }

uint16_t Monitor::Port() const { return m_impl->Port(); }

void Monitor::OnWorldStep(uint64_t tick) { m_impl->RecordTick(tick); }
MonitorStats Monitor::Stats() const { return m_impl->Stats(); }
void Monitor::Stop() { m_impl->Stop(); }

std::optional<nlohmann::json> ParseJson(std::string_view text, std::string* error) {
    // The parser's callback sees the depth of every value as it opens; a text that nests
    // too deeply is refused there, before its values are built.
    struct TooDeep {};
    auto depth_check = [](int depth, Json::parse_event_t, Json&) {
        if (depth > MAX_JSON_DEPTH) throw TooDeep{};
        return true;
    };
    std::string why;
    try {
        return Json::parse(text.begin(), text.end(), depth_check);
    } catch (const Json::parse_error& e) {
        // what() is "[json.exception.parse_error.N] parse error at line L, column C: REASON";
        // a message is one line, so the byte says where.
        const std::string what = e.what();
        const size_t reason = what.find(": ");
        why = "at byte " + std::to_string(e.byte) + ": " +
              (reason == std::string::npos ? what : what.substr(reason + 2));
    } catch (const Json::exception& e) {
        // A number too large for a double ("number overflow parsing '1e999'").
        const std::string what = e.what();
        const size_t reason = what.find("] ");
        why = reason == std::string::npos ? what : what.substr(reason + 2);
    } catch (const TooDeep&) {
        why = "nested too deeply (more than " + std::to_string(MAX_JSON_DEPTH) + " levels)";
    }
    if (error) *error = why;
    return std::nullopt;
}

nlohmann::ordered_json CpuReportJson(const CpuReport& report) {
    OrderedJson objects = OrderedJson::array();
    for (const CpuObjectLine& o : report.objects) {
        objects.push_back({{"object", Displayable(o.object)},
                           {"handlers", o.handlers},
                           {"cpu_percent", Rounded(o.cpu_percent)},
                           {"p50_us", o.p50_us},
                           {"p90_us", o.p90_us},
                           {"p99_us", o.p99_us},
                           {"max_us", o.max_us},
                           {"images_skipped", o.images_skipped},
                           {"effector_underruns", o.effector_underruns}});
    }
    return {{"model", Displayable(report.model)},
            {"factor", Rounded(report.factor)},
            {"virtual_s", Rounded(report.virtual_s)},
            {"last", report.last},
            {"objects", std::move(objects)}};
}

std::string SnapshotJson(const WorldState& state, const std::vector<MonitorRobotInfo>& info,
                         bool paused, double speed, uint64_t t_ms) {
    OrderedJson snapshot;
    snapshot["type"] = "snapshot";
    snapshot["t_ms"] = t_ms;
    snapshot["tick"] = state.tick;
    snapshot["paused"] = paused;
    snapshot["speed"] = Rounded(speed);
    snapshot["score"] = {state.score[0], state.score[1]};
    snapshot["last_touch"] = state.last_touch_id;
    snapshot["ball"] = {{"x", Rounded(state.ball.x)},
                        {"y", Rounded(state.ball.y)},
                        {"vx", Rounded(state.ball.vx)},
                        {"vy", Rounded(state.ball.vy)}};
    OrderedJson robots = OrderedJson::array();
    for (const Robot& robot : state.robots) {
        double head_pan = 0.0;
        std::string name = robot.name;
        const MonitorRobotInfo* radio = nullptr;
        for (const MonitorRobotInfo& extra : info) {
            if (extra.id != robot.id) continue;
            head_pan = extra.head_pan_rad;
            if (!extra.name.empty()) name = extra.name;
            radio = &extra;
        }
        OrderedJson r;
        r["id"] = robot.id;
        r["name"] = Displayable(name);
        r["team"] = robot.team == Team::Red ? "red" : "blue";
        r["x"] = Rounded(robot.x);
        r["y"] = Rounded(robot.y);
        r["heading"] = Rounded(robot.heading);
        r["head_pan"] = Rounded(head_pan);
        r["length"] = Rounded(robot.length);
        r["width"] = Rounded(robot.width);
        r["frozen"] = robot.frozen;
        if (radio != nullptr) {
            r["radio"] = {{"sent", radio->radio_sent},
                          {"received", radio->radio_received},
                          {"lost", radio->radio_lost}};
            OrderedJson ports = OrderedJson::array();
            for (const MonitorRobotInfo::Port& port : radio->ports) {
                ports.push_back({{"protocol", Displayable(port.protocol)},
                                 {"robot", port.robot_port},
                                 {"host", port.host_port}});
            }
            r["ports"] = std::move(ports);
            if (radio->cpu) r["cpu"] = CpuReportJson(*radio->cpu);
        }
        r["off_field"] = robot.off_field;
        robots.push_back(std::move(r));
    }
    snapshot["robots"] = std::move(robots);
    return Text(snapshot);
}

}  // namespace world
