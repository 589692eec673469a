// TCPGateway: the system object of Sony's Remote Processing OPEN-R, which
// carries subject-observer connections between the robot and a PC over TCP.
//
// Each line of the memory stick's gateway file names one service of the
// gateway and its port: on the robot side (ROBOTGW.CFG) the gateway listens
// on the port, on the PC side (HOSTGW.CFG, with the robot's address) it
// connects to it. A gateway observer (".O") takes what a local subject
// notifies and sends it down the link; the gateway subject (".S") at the far
// end notifies it to its observers. Readiness travels back the same way: an
// observer's ASSERT_READY on one side becomes the gateway observer's
// ASSERT_READY to its subject on the other, so the robot's flow control holds
// across the link. Each subject-observer connection needs a line, and a TCP
// connection, of its own (Sony's rule; the runner refuses a CONNECT.CFG that
// connects one gateway service twice).
//
// On the emulator both sides are aibo-robot processes; the gateway talks to
// the IPStack through ANT messages, as an OPEN-R object would, so its ports
// follow the same port map. Lines for the Aperios message proxy
// ("TCPGateway.Proxy.AperiosMessage.P", "!ROBOT_PROXY") are accepted and
// their port opened, but no Aperios message is carried over them.
#pragma once

#include <OID.h>

#include <memory>
#include <string>
#include <vector>

#include "aperios/kernel.h"

namespace openr::net {

struct GatewayLine {
    int line = 0;
    std::string service;  // "TCPGateway.SendString1.char.S"; "" for a proxy line
    int port = 0;
    std::string address;  // where to connect; empty: listen
};

// Reads a ROBOTGW.CFG or HOSTGW.CFG text; errors as FILE:LINE: error: ...
std::vector<GatewayLine> ParseGatewayConfig(const std::string& text, const std::string& file,
                                            std::vector<std::string>* errors);

class TcpGateway {
public:
    explicit TcpGateway(aperios::Kernel& kernel);
    ~TcpGateway();
    TcpGateway(const TcpGateway&) = delete;
    TcpGateway& operator=(const TcpGateway&) = delete;

    // Adds the TCPGateway object with a service per line; returns its OID,
    // which gets the lifecycle hooks (the links open at DoStart).
    OID Install(const std::vector<GatewayLine>& lines);

    struct Impl;

private:
    std::unique_ptr<Impl> m_impl;
};

}  // namespace openr::net
