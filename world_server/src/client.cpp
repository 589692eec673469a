// A blocking client built from Asio's asynchronous operations, each run on the client's own
// io_context for at most its timeout (the shape of Asio's blocking_tcp_client example):
// Asio's synchronous calls have no timeout, and a robot must not hang on a silent world.
#include "world/client.h"

#include <algorithm>
#include <array>

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/write.hpp>

namespace world {

namespace asio = boost::asio;
using asio::ip::tcp;

struct Client::Impl {
    asio::io_context io;
    tcp::socket socket{io};
    Decoder decoder;
    std::array<uint8_t, 8192> read_buffer{};
    bool connected = false;

    // Runs the io_context until the operation's handler has run or the timeout passes.
    // On timeout the operation is cancelled (the connection stays usable) and run to its
    // end, so no handler is left referring to the caller's locals; false is returned.
    bool RunFor(std::chrono::milliseconds timeout, const bool& done) {
        io.restart();
        io.run_for(timeout);
        if (done) return true;
        boost::system::error_code ignored;
        socket.cancel(ignored);
        io.restart();
        io.run();
        return false;
    }

    void Abort() {
        boost::system::error_code ignored;
        socket.shutdown(tcp::socket::shutdown_both, ignored);
        socket.close(ignored);
        connected = false;
    }
};

Client::Client() : m_impl(std::make_unique<Impl>()) {}

Client::~Client() = default;

std::optional<Welcome> Client::Connect(const std::string& host, uint16_t port, const Hello& hello,
                                       std::chrono::milliseconds timeout) {
    Impl& impl = *m_impl;
    impl.Abort();
    impl.socket = tcp::socket(impl.io);
    impl.decoder = Decoder();
    m_error.clear();
    m_nobody_listened = false;
    auto deadline = std::chrono::steady_clock::now() + timeout;

    boost::system::error_code ec;
    tcp::resolver resolver(impl.io);
    auto endpoints = resolver.resolve(host, std::to_string(port), ec);
    if (ec) {
        m_error = "resolving " + host + ": " + ec.message();
        return std::nullopt;
    }
    bool done = false;
    boost::system::error_code connect_ec;
    asio::async_connect(impl.socket, endpoints,
                        [&](const boost::system::error_code& e, const tcp::endpoint&) {
                            connect_ec = e;
                            done = true;
                        });
    if (!impl.RunFor(timeout, done)) {
        m_error = "connecting to " + host + ":" + std::to_string(port) + ": timed out";
        impl.Abort();
        return std::nullopt;
    }
    if (connect_ec) {
        m_nobody_listened = connect_ec == asio::error::connection_refused;
        m_error =
            "connecting to " + host + ":" + std::to_string(port) + ": " + connect_ec.message();
        impl.Abort();
        return std::nullopt;
    }
    impl.socket.set_option(tcp::no_delay(true), ec);
    impl.connected = true;
    if (!Send(Message{hello})) return std::nullopt;
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    std::optional<Message> answer = Receive(std::max(left, std::chrono::milliseconds(1)));
    if (!answer) return std::nullopt;
    if (auto* welcome = std::get_if<Welcome>(&*answer)) return *welcome;
    if (auto* reject = std::get_if<Reject>(&*answer)) {
        m_error = "refused: " + reject->reason;
    } else {
        m_error =
            std::string("expected Welcome, got ") + TypeName(static_cast<uint8_t>(TypeOf(*answer)));
    }
    impl.Abort();
    return std::nullopt;
}

bool Client::Send(const RobotTick& tick) { return Send(Message{tick}); }

bool Client::Send(const Message& message) { return SendRaw(EncodeFrame(message)); }

bool Client::SendRaw(const std::vector<uint8_t>& bytes) {
    Impl& impl = *m_impl;
    if (!impl.connected) {
        if (m_error.empty()) m_error = "not connected";
        return false;
    }
    // Frames are small and the world reads continuously, so a plain blocking write is
    // bounded in practice; a world that stops reading shows up as a receive timeout.
    boost::system::error_code ec;
    asio::write(impl.socket, asio::buffer(bytes), ec);
    if (ec) {
        m_error = "sending: " + ec.message();
        impl.Abort();
        return false;
    }
    return true;
}

std::optional<Message> Client::Receive(std::chrono::milliseconds timeout) {
    Impl& impl = *m_impl;
    auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
        if (std::optional<Message> message = impl.decoder.Next()) return message;
        if (impl.decoder.Failed()) {
            m_error = "from the world: " + impl.decoder.Error()->reason;
            impl.Abort();
            return std::nullopt;
        }
        if (!impl.connected) {
            if (m_error.empty()) m_error = "not connected";
            return std::nullopt;
        }
        auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0) {
            m_error = "timed out waiting for the world";
            return std::nullopt;
        }
        bool done = false;
        boost::system::error_code read_ec;
        size_t length = 0;
        impl.socket.async_read_some(asio::buffer(impl.read_buffer),
                                    [&](const boost::system::error_code& e, size_t n) {
                                        read_ec = e;
                                        length = n;
                                        done = true;
                                    });
        impl.RunFor(left, done);
        if (read_ec == asio::error::operation_aborted) {
            m_error = "timed out waiting for the world";
            return std::nullopt;
        }
        if (read_ec) {
            m_error = read_ec == asio::error::eof ? "the world closed the connection"
                                                  : "receiving: " + read_ec.message();
            impl.Abort();
            // Frames that came before the close still count.
            continue;
        }
        impl.decoder.Feed(impl.read_buffer.data(), length);
    }
}

std::optional<WorldTick> Client::ReceiveTick(std::chrono::milliseconds timeout) {
    auto deadline = std::chrono::steady_clock::now() + timeout;
    std::optional<Message> message = Receive(timeout);
    while (message && (std::holds_alternative<CameraRequest>(*message) ||
                       std::holds_alternative<RadioPacket>(*message))) {
        if (auto* radio = std::get_if<RadioPacket>(&*message)) {
            // Bounded by the world, which sends a robot only what its link carries.
            m_radio.push_back(std::move(*radio));
        } else {
            m_camera_request = std::get<CameraRequest>(*message);
        }
        auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        message = Receive(std::max(left, std::chrono::milliseconds(0)));
    }
    if (!message) return std::nullopt;
    if (auto* tick = std::get_if<WorldTick>(&*message)) return std::move(*tick);
    if (auto* bye = std::get_if<Bye>(&*message)) {
        m_error = "the world said Bye: " + bye->reason;
    } else if (auto* reject = std::get_if<Reject>(&*message)) {
        m_error = "refused: " + reject->reason;
    } else {
        m_error = std::string("expected WorldTick, got ") +
                  TypeName(static_cast<uint8_t>(TypeOf(*message)));
    }
    m_impl->Abort();
    return std::nullopt;
}

void Client::Leave(const std::string& reason) {
    if (m_impl->connected) Send(Message{Bye{reason.substr(0, MAX_REASON_LENGTH)}});
    Close();
}

void Client::Close() { m_impl->Abort(); }

bool Client::IsConnected() const { return m_impl->connected; }

std::vector<RadioPacket> Client::TakeRadio() {
    std::vector<RadioPacket> out;
    out.swap(m_radio);
    return out;
}

std::optional<CameraRequest> Client::TakeCameraRequest() {
    std::optional<CameraRequest> request = m_camera_request;
    m_camera_request.reset();
    return request;
}

}  // namespace world
