// The robot's end of the protocol: a blocking client with timeouts, for aibo-robot (one
// world connection per robot process) and for tests and benchmarks.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "world/protocol.h"

namespace world {

class Client {
public:
    Client();
    ~Client();
    Client(const Client&) = delete;
    Client& operator=(const Client&) = delete;

    // Connects, sends hello and waits for the world's answer. Returns the Welcome, or
    // nothing with Error() saying why (refused: the world's reason; timeout; network).
    std::optional<Welcome> Connect(const std::string& host, uint16_t port, const Hello& hello,
                                   std::chrono::milliseconds timeout);

    // Sends one tick's input; false (and Error()) if the connection is gone.
    bool Send(const RobotTick& tick);
    bool Send(const Message& message);
    // Sends bytes as they are, framed or not: for tests of what the world does with garbage.
    bool SendRaw(const std::vector<uint8_t>& bytes);

    // Waits for the next message from the world.
    std::optional<Message> Receive(std::chrono::milliseconds timeout);
    // Waits for the next WorldTick; a Bye, a Reject, a closed connection or a timeout yields
    // nothing, with Error() saying which. A CameraRequest that arrives meanwhile does not
    // break the lock-step: it is kept for TakeCameraRequest.
    std::optional<WorldTick> ReceiveTick(std::chrono::milliseconds timeout);
    // The latest CameraRequest ReceiveTick met and nobody took yet, once. The world asks at
    // most once per robot until answered, so keeping only the latest loses nothing.
    std::optional<CameraRequest> TakeCameraRequest();
    // The RadioPackets ReceiveTick met since the last call, in the order they came.
    std::vector<RadioPacket> TakeRadio();

    // Says Bye (if connected) and closes.
    void Leave(const std::string& reason);
    // Closes the socket at once, as a crashed robot would.
    void Close();

    bool IsConnected() const;
    const std::string& Error() const { return m_error; }
    // The last Connect failed because nobody listened there (the world has not started yet).
    bool NobodyListened() const { return m_nobody_listened; }

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
    std::string m_error;
    bool m_nobody_listened = false;
    std::optional<CameraRequest> m_camera_request;
    std::vector<RadioPacket> m_radio;
};

}  // namespace world
