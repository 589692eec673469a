// IPStack over Boost.Asio: endpoints, shared buffers, the name service.
//
// The host's socket headers (through Asio) come before Sony's: see
// host_inet_first.h.
#include <boost/asio/connect.hpp>
#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/ip/udp.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>

#include "net/host_inet_first.h"

#include "net/ip_stack.h"
#include "net/radio_tcp.h"

#include <DNSEndpointMsg.h>
#include <EndpointTypes.h>
#include <TCPEndpointMsg.h>
#include <UDPEndpointMsg.h>
#include <ant.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

// The stack's own view of a shared-buffer descriptor (antSharedBufferDef.h
// names this class its friend, as Sony's stack-side manager).
class antSharedBufferManager {
public:
    static void Fill(antSharedBuffer& b, MemoryRegionID region, uint32 size) {
        b.region = region;
        b.base = 0;
        b.size = size;
        b.cookie = 0;
    }
    static MemoryRegionID Region(const antSharedBuffer& b) { return b.region; }
};

namespace openr::net {
namespace {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using udp = asio::ip::udp;
using boost::system::error_code;

// antModuleRef's two private words, which the stack that made them reads back.
struct ModuleRefBits {
    void* module;
    uint32 index;
};
static_assert(sizeof(ModuleRefBits) == sizeof(antModuleRef), "antModuleRef layout");

ModuleRefBits Bits(const antModuleRef& ref) {
    ModuleRefBits bits;
    std::memcpy(&bits, &ref, sizeof(bits));
    return bits;
}

// Requests larger than this are no message a program builds.
const int MAX_MESSAGE = 64 * 1024;
// What one robot may hold: the ERS-210 has 32 MB in all.
const uint32 MAX_BUFFER = 1 << 20;
const std::size_t MAX_BUFFER_TOTAL = 16u << 20;
const std::size_t MAX_ENDPOINTS = 256;
const std::size_t CLOSED_REMEMBERED = 4096;
const int UDP_MAX_DATAGRAM = 65507;
// Datagrams an endpoint holds for its program before the oldest is dropped.
const std::size_t UDP_INBOX = 64;
// The most one radio datagram carries (a UDP datagram in one 1500-byte frame).
const std::size_t RADIO_MTU = 1472;
// Bytes a radio TCP connection holds unacknowledged before a send waits for room.
const std::size_t RADIO_SEND_BUFFER = 64 * 1024;

// The error field every request carries right after the antEnvMsg header; the
// TCP, UDP and DNS enums and antError share its place and size.
void SetError(std::vector<std::uint8_t>& bytes, int code) {
    if (bytes.size() >= sizeof(antEnvMsg) + sizeof(int)) {
        std::memcpy(bytes.data() + sizeof(antEnvMsg), &code, sizeof(code));
    }
}

int ClosedCode(int type) {
    switch (type) {
        case EndpointType_TCP: return TCP_CONNECTION_CLOSED;
        case EndpointType_UDP: return UDP_CONNECTION_CLOSED;
        default: return DNS_CONNECTION_CLOSED;
    }
}

Ip4 HostOrder(const asio::ip::address& a) { return a.is_v4() ? a.to_v4().to_uint() : 0; }

}  // namespace

// A request in flight: the message as the program sent it, answered when the
// host side completes it.
struct Pending {
    std::vector<std::uint8_t> bytes;
    bool call = false;
    bool done = false;
    bool radio_wait = false;  // waits for the radio (TCP between robots)
    std::vector<std::uint8_t> staging;  // data sent or being received
    int got = 0;
    template <typename T>
    T& As() {
        return *reinterpret_cast<T*>(bytes.data());
    }
};
using PendingPtr = std::shared_ptr<Pending>;

struct Datagram {
    Ip4 address = 0;
    Port port = 0;
    std::string bytes;
};

struct Endpoint {
    uint32 index = 0;
    int type = 0;
    OID owner;
    // TCP
    std::unique_ptr<tcp::socket> tcp_socket;
    int listen_port = -1;
    bool connected = false;
    bool eof = false;
    Ip4 peer_address = 0;
    Port peer_port = 0;
    Port local_port = 0;
    // UDP
    std::unique_ptr<udp::socket> udp_socket;
    std::optional<udp::endpoint> udp_peer;
    Port udp_port = 0;
    // Datagrams arrived and not yet received by the program, from the host's
    // socket or the radio; the host socket is read all the time, as a real
    // stack buffers what comes in.
    std::deque<Datagram> inbox;
    std::vector<std::uint8_t> host_read_buffer;
    udp::endpoint host_read_from;
    std::uint64_t dropped = 0;
    std::optional<std::pair<Ip4, Port>> radio_peer;  // the robot-side address Connect named
    // TCP to or from another robot: the connection in the stack's RadioTcp.
    uint32 radio_conn = 0;
    // One request of a kind at a time, as on the robot.
    PendingPtr listen, connect, send, receive;
    // A close that waits for the send in flight (see TcpClose).
    PendingPtr close_after_send;
    // DNS: the last answer, for GetAddress and GetAlias.
    std::optional<HostEntry> last_host;
};
using EndpointPtr = std::shared_ptr<Endpoint>;

struct Acceptor {
    std::unique_ptr<tcp::acceptor> acceptor;
    std::deque<uint32> waiting;  // endpoints listening, first come first served
    bool accepting = false;
    std::unique_ptr<tcp::socket> next;
    std::unique_ptr<asio::steady_timer> backoff;
    std::chrono::steady_clock::time_point last_error_log{};
};

struct BufferInfo {
    std::uint8_t* base = nullptr;
    uint32 size = 0;
};

struct IpStack::Impl {
    // The io_context goes first so that it outlives every socket.
    asio::io_context io;
    asio::executor_work_guard<asio::io_context::executor_type> work{io.get_executor()};
    aperios::Kernel& kernel;
    NetConfig config;
    OID oid;
    std::function<void(const std::string&)> notice;
    std::function<bool()> interrupted;
    std::map<uint32, EndpointPtr> endpoints;
    uint32 next_index = 1;
    std::unordered_map<uint32, int> closed_types;
    std::deque<uint32> closed_order;
    std::map<int, Acceptor> acceptors;  // by robot port
    std::map<MemoryRegionID, BufferInfo> buffers;
    std::size_t buffer_total = 0;
    std::vector<PortMapping> mappings;
    std::set<std::string> noticed;
    std::function<void(const RadioDatagram&)> radio;
    std::uint64_t radio_sent = 0;
    std::uint64_t radio_received = 0;
    std::unique_ptr<RadioTcp> radio_tcp;

    void SetRadio(std::function<void(const RadioDatagram&)> send) {
        radio = std::move(send);
        radio_tcp = std::make_unique<RadioTcp>(config.address, RADIO_MTU,
                                               [this](const RadioDatagram& d) {
                                                   ++radio_sent;
                                                   radio(d);
                                               });
        radio_tcp->SetListener(
            [this](std::uint16_t port) {
                auto a = acceptors.find(port);
                if (a == acceptors.end()) return RadioTcp::Listen::NOBODY;
                for (uint32 index : a->second.waiting) {
                    auto it = endpoints.find(index);
                    if (it != endpoints.end() && it->second->listen && !it->second->radio_conn) {
                        return RadioTcp::Listen::ACCEPT;
                    }
                }
                return RadioTcp::Listen::BUSY;
            },
            [this](std::uint16_t port, RadioTcp::Id id) {
                std::deque<uint32>& waiting = acceptors[port].waiting;
                for (auto w = waiting.begin(); w != waiting.end(); ++w) {
                    auto it = endpoints.find(*w);
                    if (it == endpoints.end() || !it->second->listen || it->second->radio_conn) {
                        continue;
                    }
                    it->second->radio_conn = id;
                    waiting.erase(w);
                    return;
                }
            });
    }

    // Runs radio TCP's timers, then answers what its connections let go on.
    void RadioTick() {
        if (!radio_tcp || radio_tcp->Connections() == 0) return;
        radio_tcp->Tick(kernel.Now());
        RadioProgressAll();
    }

    void RadioProgressAll() {
        std::vector<EndpointPtr> radio_endpoints;
        for (auto& [index, ep] : endpoints) {
            if (ep->radio_conn) radio_endpoints.push_back(ep);
        }
        for (const EndpointPtr& ep : radio_endpoints) RadioProgress(ep);
    }

    static int EndedCode(RadioTcp::State state) {
        switch (state) {
            case RadioTcp::State::REFUSED: return TCP_PORT_UNREACHABLE;
            case RadioTcp::State::TIMED_OUT: return TCP_CONNECTION_TIMEOUT;
            default: return TCP_CONNECTION_RESET;
        }
    }

    // Answers the requests of a radio TCP endpoint that its connection lets complete.
    void RadioProgress(const EndpointPtr& ep) {
        const RadioTcp::Id id = ep->radio_conn;
        if (!id) return;
        using S = RadioTcp::State;
        const S state = radio_tcp->StateOf(id);
        const bool ended = state != S::SYN_SENT && state != S::SYN_RECEIVED && state != S::ESTABLISHED;
        if (ep->connect) {
            if (state == S::ESTABLISHED) {
                PendingPtr p = std::move(ep->connect);
                ep->connected = true;
                ep->local_port = radio_tcp->LocalPort(id);
                TCPEndpointConnectMsg& c = p->As<TCPEndpointConnectMsg>();
                c.lAddress = IPAddress(config.address);
                c.lPort = ep->local_port;
                Finish(p, TCP_SUCCESS);
            } else if (ended) {
                PendingPtr p = std::move(ep->connect);
                radio_tcp->Abort(id);
                ep->radio_conn = 0;
                ep->tcp_socket.reset();
                return Finish(p, EndedCode(state));
            }
        }
        if (ep->listen) {
            if (state == S::ESTABLISHED) {
                PendingPtr p = std::move(ep->listen);
                ep->connected = true;
                ep->peer_address = radio_tcp->PeerAddress(id);
                ep->peer_port = radio_tcp->PeerPort(id);
                ep->local_port = static_cast<Port>(ep->listen_port);
                TCPEndpointListenMsg& m = p->As<TCPEndpointListenMsg>();
                m.lAddress = IPAddress(config.address);
                m.lPort = ep->local_port;
                m.fAddress = IPAddress(ep->peer_address);
                m.fPort = ep->peer_port;
                Finish(p, TCP_SUCCESS);
            } else if (ended) {
                // The handshake died half-way: the endpoint listens on.
                radio_tcp->Abort(id);
                ep->radio_conn = 0;
                acceptors[ep->listen_port].waiting.push_front(ep->index);
                return;
            }
        }
        if (!ep->connected) return;
        if (ep->send && (ended || radio_tcp->Queued(id) <= RADIO_SEND_BUFFER)) {
            PendingPtr p = std::move(ep->send);
            Finish(p, ended ? EndedCode(state) : TCP_SUCCESS);
        }
        if (ep->receive) {
            PendingPtr p = ep->receive;
            TCPEndpointReceiveMsg& m = p->As<TCPEndpointReceiveMsg>();
            const std::size_t available = radio_tcp->Available(id);
            const bool peer_closed = radio_tcp->PeerClosed(id);
            if (available >= static_cast<std::size_t>(m.sizeMin) ||
                (available > 0 && (peer_closed || ended))) {
                ep->receive.reset();
                p->got = static_cast<int>(radio_tcp->Read(
                    id, p->staging.data(), static_cast<std::size_t>(m.sizeMax), kernel.Now()));
                DeliverReceived(p, m.buffer, m.sizeMax, TCP_SUCCESS, TCP_BUFFER_INVALID);
                m.sizeMin = p->got;
                Finish(p, p->As<TCPEndpointReceiveMsg>().error);
            } else if (peer_closed || ended) {
                ep->receive.reset();
                if (peer_closed) ep->eof = true;
                m.sizeMin = 0;
                Finish(p, peer_closed ? TCP_CONNECTION_CLOSED : EndedCode(state));
            }
        }
    }

    // A Call that must wait for the radio cannot be served: while it blocks, the robot's
    // frames stop, and with them its world link and the radio itself.
    bool RefuseRadioCall(const PendingPtr& p) {
        if (!p->call || p->done || !p->radio_wait) return false;
        for (auto& [index, ep] : endpoints) {
            if (ep->connect == p) {
                radio_tcp->Abort(ep->radio_conn);  // the connect that is refused
                ep->radio_conn = 0;
            }
            for (PendingPtr* slot : {&ep->listen, &ep->connect, &ep->send, &ep->receive}) {
                if (*slot == p) slot->reset();
            }
        }
        Refuse(*p, "a Call that waits for TCP between robots would stop the robot's frames, "
                   "and with them the radio; use Send");
        Finish(p, TCP_OPERATION_INVALID);
        return true;
    }

    // The robots' wireless LAN: broadcasts, and unicasts to another address
    // of the robot's own subnet that no --net-route sends to the host.
    bool OverTheRadio(Ip4 destination) const {
        if (destination == 0xffffffffu || destination == config.Broadcast()) return true;
        if (destination == config.address || destination == 0) return false;
        if (config.routes.count(destination) > 0) return false;
        return (destination & config.netmask) == (config.address & config.netmask);
    }

    void RadioIn(const RadioDatagram& d) {
        ++radio_received;
        if (d.protocol == RADIO_TCP) {
            if (radio_tcp) radio_tcp->Input(d, kernel.Now());
            return RadioProgressAll();
        }
        if (d.protocol != RADIO_UDP) return;
        for (auto& [index, ep] : endpoints) {
            if (ep->type == EndpointType_UDP && ep->udp_socket && ep->udp_port == d.dst_port) {
                Arrive(ep, Datagram{d.src_address, d.src_port, d.payload});
                return;
            }
        }
    }

    Impl(aperios::Kernel& k, NetConfig c) : kernel(k), config(std::move(c)) {
        notice = [](const std::string& text) { std::fprintf(stderr, "aibo-robot: %s\n", text.c_str()); };
    }

    std::string ObjectName(OID who) const {
        const aperios::ObjectInfo* info = kernel.Object(who);
        return info ? info->name : "?";
    }

    // One line per object and kind of mistake: a program that repeats one
    // cannot flood the log.
    void Refuse(const Pending& p, const std::string& what) {
        const antEnvMsg& head = *reinterpret_cast<const antEnvMsg*>(p.bytes.data());
        std::string name = ObjectName(head.sender);
        if (noticed.size() < 1024 && noticed.insert(name + "\n" + what).second) {
            notice("net: " + name + ": " + what);
        }
    }

    // Answers a request: in place for a Call (the entry replies once done),
    // back to the sender's selector for a Send.
    void Finish(const PendingPtr& p, int code) {
        SetError(p->bytes, code);
        Answer(p);
    }

    // The address range [at, at + size) inside one of this stack's buffers.
    bool InBuffer(const void* at, long size) const {
        if (at == nullptr || size < 0) return false;
        const std::uint8_t* p = static_cast<const std::uint8_t*>(at);
        for (const auto& [id, b] : buffers) {
            if (p >= b.base && p <= b.base + b.size &&
                static_cast<unsigned long>(size) <= static_cast<unsigned long>(b.base + b.size - p)) {
                return true;
            }
        }
        return false;
    }

    // The host port the robot's port is served on (0: any), or nothing, said once, when the
    // offset takes it out of range.
    std::optional<int> HostPortOf(int port, const PendingPtr& p) {
        const int host_port = port == 0 ? 0 : port + config.port_offset;
        if (host_port >= 0 && host_port <= 65535) return host_port;
        Refuse(*p, "port " + std::to_string(port) + " + offset " +
                       std::to_string(config.port_offset) + " is no host port");
        return std::nullopt;
    }

    void Map(const char* protocol, int robot_port, const std::string& address, int host_port) {
        mappings.push_back(PortMapping{protocol, robot_port, address, host_port});
        notice(std::string("net: ") + protocol + " " + std::to_string(robot_port) + " -> " +
               address + ":" + std::to_string(host_port));
    }

    // --- the entry

    static Impl* s_active;
    static void OnMessage(void* msg) {
        if (s_active != nullptr) s_active->Handle(msg);
    }

    void Handle(void* raw) {
        antEnvMsg head;
        std::memcpy(static_cast<void*>(&head), raw, sizeof(head));
        auto p = std::make_shared<Pending>();
        p->call = head.invocationType == ANTENVMSG_CALL;
        if (head.msgSize < static_cast<int32>(sizeof(antEnvMsg)) || head.msgSize > MAX_MESSAGE) {
            // Not a request: nothing of its claimed size can be trusted.
            p->bytes.assign(static_cast<std::uint8_t*>(raw),
                            static_cast<std::uint8_t*>(raw) + sizeof(antEnvMsg));
            Refuse(*p, "request of " + std::to_string(head.msgSize) + " bytes refused");
            if (p->call) kernel.Reply(raw, 0);
            return;
        }
        p->bytes.assign(static_cast<std::uint8_t*>(raw),
                        static_cast<std::uint8_t*>(raw) + head.msgSize);
        if (head.dstModule == antModuleRef()) {
            Environment(p);
        } else {
            EndpointRequest(p);
        }
        if (!p->call) return;
        RefuseRadioCall(p);
        // A Call blocks its caller, and with it the single-threaded robot,
        // until the network answers, as it would on the robot.
        while (!p->done) {
            if (interrupted && interrupted()) {
                Finish(p, ANT_FAIL);
                break;
            }
            io.run_one_for(std::chrono::milliseconds(100));
        }
        kernel.Reply(p->bytes.data(), p->bytes.size());
    }

    bool SizeAtLeast(const PendingPtr& p, std::size_t need, const char* what) {
        if (p->bytes.size() >= need) return true;
        Refuse(*p, std::string(what) + " of " + std::to_string(p->bytes.size()) +
                       " bytes, expected " + std::to_string(need) + "; refused");
        Finish(p, ANT_FAIL);
        return false;
    }

    // --- the environment: endpoints, buffers, registry

    void Environment(const PendingPtr& p) {
        antEnvMsg& head = p->As<antEnvMsg>();
        if (head.dstSelector == Entry_antEnv_Initialize) {
            if (head.dstOperation == antEnv_Operation_InitGetParam) return GetParam(p);
            if (head.dstOperation == antEnv_Operation_InitSetParam) return SetParam(p);
            if (head.dstOperation == antEnv_Operation_InitStart) return Finish(p, ANT_SUCCESS);
        } else if (head.dstSelector == Entry_antEnv_External) {
            if (head.dstOperation == antEnv_Operation_CreateEndpoint) return CreateEndpoint(p);
            if (head.dstOperation == antEnv_Operation_CreateSharedBuffer) return CreateBuffer(p);
            if (head.dstOperation == antEnv_Operation_DestroySharedBuffer) return DestroyBuffer(p);
        }
        Refuse(*p, "unknown request " + std::to_string(head.dstOperation) + " on entry " +
                       std::to_string(head.dstSelector));
        Finish(p, ANT_FAIL);
    }

    // The registry messages keep their error last, not after the header: their
    // handlers set it and answer with Answer().
    void GetParam(const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(antEnvInitGetParamMsg), "antEnvInitGetParamMsg")) return;
        antEnvInitGetParamMsg& m = p->As<antEnvInitGetParamMsg>();
        char key[ANTENV_KEY_LENGTH_MAX + 1] = {};
        std::memcpy(key, m.key, ANTENV_KEY_LENGTH_MAX);
        std::string value = config.Param(key);
        if (value.empty()) {
            m.error = ANT_REGISTRY_NO_KEY;
        } else {
            m.paramType = antEnv_InitParam_String;
            std::memset(m.value.str, 0, sizeof(m.value.str));
            std::strncpy(m.value.str, value.c_str(), sizeof(m.value.str) - 1);
            m.error = ANT_SUCCESS;
        }
        Answer(p);
    }

    void SetParam(const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(antEnvInitSetParamMsg), "antEnvInitSetParamMsg")) return;
        antEnvInitSetParamMsg& m = p->As<antEnvInitSetParamMsg>();
        char key[ANTENV_KEY_LENGTH_MAX + 1] = {};
        std::memcpy(key, m.key, ANTENV_KEY_LENGTH_MAX);
        if (m.paramType == antEnv_InitParam_String) {
            char value[ANTENV_VALUE_LENGTH_MAX + 1] = {};
            std::memcpy(value, m.value.str, ANTENV_VALUE_LENGTH_MAX);
            config.params[key] = value;
            m.error = ANT_SUCCESS;
        } else if (m.paramType == antEnv_InitParam_Int32) {
            config.params[key] = std::to_string(m.value.i32);
            m.error = ANT_SUCCESS;
        } else {
            m.error = ANT_REGISTRY_WRONG_TYPE;
        }
        Answer(p);
    }

    // Completes a request as it stands (the registry's handlers set their error, which is
    // last in those messages, themselves).
    void Answer(const PendingPtr& p) {
        if (p->call) {
            p->done = true;
            return;
        }
        antEnvMsg& head = p->As<antEnvMsg>();
        kernel.Send(head.contInfo.GetOID(), head.contInfo.GetSelector(), p->bytes.data(),
                    p->bytes.size());
    }

    void CreateEndpoint(const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(antEnvCreateEndpointMsg), "antEnvCreateEndpointMsg")) return;
        antEnvCreateEndpointMsg& m = p->As<antEnvCreateEndpointMsg>();
        m.moduleRef = antModuleRef();
        if (m.protocol != EndpointType_TCP && m.protocol != EndpointType_UDP &&
            m.protocol != EndpointType_DNS) {
            Refuse(*p, "endpoint type " + std::to_string(m.protocol) + " is not emulated");
            return Finish(p, ANT_ENDPOINT_NOFACTORY);
        }
        if (endpoints.size() >= MAX_ENDPOINTS) {
            Refuse(*p, "more than " + std::to_string(MAX_ENDPOINTS) + " endpoints open");
            return Finish(p, ANT_NOMEMORY);
        }
        auto ep = std::make_shared<Endpoint>();
        ep->index = next_index++;
        ep->type = m.protocol;
        ep->owner = m.sender;
        endpoints[ep->index] = ep;
        m.moduleRef = antModuleRef(this, ep->index);
        Finish(p, ANT_SUCCESS);
    }

    void CreateBuffer(const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(antEnvCreateSharedBufferMsg), "antEnvCreateSharedBufferMsg")) {
            return;
        }
        antEnvCreateSharedBufferMsg& m = p->As<antEnvCreateSharedBufferMsg>();
        m.buffer = antSharedBuffer();
        if (m.size == 0 || m.size > MAX_BUFFER || buffer_total + m.size > MAX_BUFFER_TOTAL) {
            Refuse(*p, "shared buffer of " + std::to_string(m.size) + " bytes refused (1 to " +
                           std::to_string(MAX_BUFFER) + ", " +
                           std::to_string(MAX_BUFFER_TOTAL >> 20) + " MiB in all)");
            return Finish(p, ANT_NOMEMORY);
        }
        void* base = nullptr;
        MemoryRegionID region = kernel.NewRegion(m.size, &base);
        std::memset(base, 0, m.size);
        buffers[region] = BufferInfo{static_cast<std::uint8_t*>(base), m.size};
        buffer_total += m.size;
        antSharedBufferManager::Fill(m.buffer, region, m.size);
        Finish(p, ANT_SUCCESS);
    }

    void DestroyBuffer(const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(antEnvDestroySharedBufferMsg), "antEnvDestroySharedBufferMsg")) {
            return;
        }
        antEnvDestroySharedBufferMsg& m = p->As<antEnvDestroySharedBufferMsg>();
        MemoryRegionID region = antSharedBufferManager::Region(m.buffer);
        auto it = buffers.find(region);
        if (it == buffers.end()) {
            Refuse(*p, "destroy of a buffer the stack does not hold");
            return Finish(p, ANT_INVALIDPTR);
        }
        buffer_total -= it->second.size;
        buffers.erase(it);
        kernel.DeleteRegion(region);
        Finish(p, ANT_SUCCESS);
    }

    // --- endpoints

    void Forget(const EndpointPtr& ep) {
        endpoints.erase(ep->index);
        closed_types[ep->index] = ep->type;
        closed_order.push_back(ep->index);
        if (closed_order.size() > CLOSED_REMEMBERED) {
            closed_types.erase(closed_order.front());
            closed_order.pop_front();
        }
    }

    void EndpointRequest(const PendingPtr& p) {
        antEnvMsg& head = p->As<antEnvMsg>();
        ModuleRefBits bits = Bits(head.dstModule);
        auto it = bits.module == this ? endpoints.find(bits.index) : endpoints.end();
        if (it == endpoints.end()) {
            auto closed = bits.module == this ? closed_types.find(bits.index) : closed_types.end();
            if (closed != closed_types.end()) {
                Refuse(*p, "request " + std::to_string(head.dstOperation) +
                               " on closed endpoint " + std::to_string(bits.index));
                return Finish(p, ClosedCode(closed->second));
            }
            Refuse(*p, "request to an endpoint the stack never made");
            return Finish(p, 1);  // TCP_FAIL, UDP_FAIL and DNS_FAIL alike
        }
        EndpointPtr ep = it->second;
        switch (ep->type) {
            case EndpointType_TCP: return Tcp(ep, p);
            case EndpointType_UDP: return Udp(ep, p);
            default: return Dns(ep, p);
        }
    }

    // --- TCP

    static int TcpCode(const error_code& ec) {
        namespace e = asio::error;
        if (!ec) return TCP_SUCCESS;
        if (ec == e::eof) return TCP_CONNECTION_CLOSED;
        if (ec == e::connection_reset || ec == e::broken_pipe || ec == e::connection_aborted) {
            return TCP_CONNECTION_RESET;
        }
        if (ec == e::connection_refused) return TCP_PORT_UNREACHABLE;
        if (ec == e::timed_out) return TCP_CONNECTION_TIMEOUT;
        if (ec == e::host_unreachable) return TCP_HOST_UNREACHABLE;
        if (ec == e::network_unreachable) return TCP_NETWORK_UNREACHABLE;
        if (ec == e::address_in_use) return TCP_ADDRESSINUSE;
        if (ec == e::operation_aborted) return TCP_CONNECTION_CLOSED;
        return TCP_FAIL;
    }

    void Tcp(const EndpointPtr& ep, const PendingPtr& p) {
        switch (p->As<antEnvMsg>().dstOperation) {
            case TCPEndpoint_Operation_Listen: return TcpListen(ep, p);
            case TCPEndpoint_Operation_Connect: return TcpConnect(ep, p);
            case TCPEndpoint_Operation_Send: return TcpSend(ep, p);
            case TCPEndpoint_Operation_Receive: return TcpReceive(ep, p);
            case TCPEndpoint_Operation_Close: return TcpClose(ep, p);
            case TCPEndpoint_Operation_Address: return TcpAddress(ep, p);
            default:
                Refuse(*p, "TCP request " + std::to_string(p->As<antEnvMsg>().dstOperation) +
                               " is not emulated");
                return Finish(p, TCP_OPERATION_UNKNOWN);
        }
    }

    void TcpListen(const EndpointPtr& ep, const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(TCPEndpointListenMsg), "TCPEndpointListenMsg")) return;
        if (ep->listen || ep->connect) return Finish(p, TCP_CONNECTION_BUSY);
        if (ep->tcp_socket || ep->radio_conn) return Finish(p, TCP_OPERATION_INVALID);
        TCPEndpointListenMsg& m = p->As<TCPEndpointListenMsg>();
        int port = m.lPort;
        Acceptor* a = OpenAcceptor(port, p);
        if (a == nullptr) return;
        ep->listen = p;
        ep->listen_port = port;
        a->waiting.push_back(ep->index);
        StartAccept(port);
    }

    Acceptor* OpenAcceptor(int port, const PendingPtr& p) {
        if (auto it = acceptors.find(port); it != acceptors.end()) return &it->second;
        std::optional<int> mapped = HostPortOf(port, p);
        if (!mapped) {
            Finish(p, TCP_ADDRESSERROR);
            return nullptr;
        }
        const int host_port = *mapped;
        auto open = [&](int at, error_code& ec) {
            auto address = asio::ip::make_address(config.bind_address, ec);
            auto acceptor = std::make_unique<tcp::acceptor>(io);
            if (!ec) acceptor->open(tcp::v4(), ec);
            if (!ec) acceptor->set_option(tcp::acceptor::reuse_address(true), ec);
            if (!ec) acceptor->bind(tcp::endpoint(address, static_cast<unsigned short>(at)), ec);
            if (!ec) acceptor->listen(asio::socket_base::max_listen_connections, ec);
            return acceptor;
        };
        error_code ec;
        auto acceptor = open(host_port, ec);
        if (ec) {
            const std::string where = "listen on tcp " + std::to_string(port) + " (host " +
                                      config.bind_address + ":" + std::to_string(host_port) +
                                      "): " + ec.message();
            error_code again;
            if (host_port != 0) acceptor = open(0, again);
            if (host_port == 0 || again) {
                Refuse(*p, where);
                Finish(p, ec == asio::error::address_in_use ? TCP_ADDRESSINUSE : TCP_ADDRESSERROR);
                return nullptr;
            }
            // The port is free on the robot; only the PC's way in was taken (by another
            // program on the PC). What the robot's program sees, and the robots' radio, must
            // not depend on what else runs here.
            Refuse(*p, where + "; the PC reaches it on another port (see the port map)");
        }
        Acceptor& a = acceptors[port];
        a.acceptor = std::move(acceptor);
        Map("tcp", port, config.bind_address, a.acceptor->local_endpoint().port());
        return &a;
    }

    void StartAccept(int port) {
        Acceptor& a = acceptors[port];
        if (!a.acceptor || a.accepting || a.waiting.empty()) return;
        a.accepting = true;
        a.next = std::make_unique<tcp::socket>(io);
        a.acceptor->async_accept(*a.next, [this, port](const error_code& ec) { OnAccept(port, ec); });
    }

    void OnAccept(int port, const error_code& ec) {
        Acceptor& a = acceptors[port];
        a.accepting = false;
        if (ec) {
            if (ec == asio::error::operation_aborted) return;
            // Out of descriptors, say: wait, and say so once a second at most.
            auto now = std::chrono::steady_clock::now();
            if (now - a.last_error_log > std::chrono::seconds(1)) {
                notice("net: accept on tcp " + std::to_string(port) + " failed: " + ec.message());
                a.last_error_log = now;
            }
            a.backoff = std::make_unique<asio::steady_timer>(io, std::chrono::milliseconds(100));
            a.backoff->async_wait([this, port](const error_code& e) {
                if (!e) StartAccept(port);
            });
            return;
        }
        while (!a.waiting.empty()) {
            uint32 index = a.waiting.front();
            a.waiting.pop_front();
            auto it = endpoints.find(index);
            if (it == endpoints.end() || !it->second->listen || it->second->radio_conn) continue;
            EndpointPtr ep = it->second;
            PendingPtr listen = std::move(ep->listen);
            ep->tcp_socket = std::move(a.next);
            ep->connected = true;
            error_code ignored;
            tcp::endpoint remote = ep->tcp_socket->remote_endpoint(ignored);
            ep->tcp_socket->set_option(tcp::no_delay(true), ignored);
            ep->peer_address = HostOrder(remote.address());
            ep->peer_port = remote.port();
            ep->local_port = static_cast<Port>(port);
            TCPEndpointListenMsg& m = listen->As<TCPEndpointListenMsg>();
            m.lAddress = IPAddress(config.address);
            m.lPort = static_cast<Port>(port);
            m.fAddress = IPAddress(ep->peer_address);
            m.fPort = ep->peer_port;
            Finish(listen, TCP_SUCCESS);
            break;
        }
        if (a.next) a.next.reset();  // nobody listens any more: the peer is refused
        StartAccept(port);
    }

    void TcpConnect(const EndpointPtr& ep, const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(TCPEndpointConnectMsg), "TCPEndpointConnectMsg")) return;
        if (ep->listen || ep->connect) return Finish(p, TCP_CONNECTION_BUSY);
        if (ep->tcp_socket || ep->radio_conn) return Finish(p, TCP_OPERATION_INVALID);
        TCPEndpointConnectMsg& m = p->As<TCPEndpointConnectMsg>();
        Ip4 destination = m.fAddress.Address();
        int port = m.fPort;
        if (radio && OverTheRadio(destination)) {
            // Another robot: TCP through the world.
            if (destination == 0xffffffffu || destination == config.Broadcast() || port <= 0) {
                Refuse(*p, "connect to " + Ip4Text(destination) + ":" + std::to_string(port) +
                               ": no such robot");
                return Finish(p, TCP_ADDRESSERROR);
            }
            ep->connect = p;
            p->radio_wait = true;
            ep->peer_address = destination;
            ep->peer_port = m.fPort;
            ep->radio_conn = radio_tcp->Connect(destination, m.fPort, kernel.Now());
            return RadioProgress(ep);
        }
        if (destination == config.address) port += config.port_offset;
        error_code ec;
        auto address = asio::ip::make_address(config.RouteTo(destination), ec);
        if (ec || port <= 0 || port > 65535) {
            Refuse(*p, "connect to " + Ip4Text(destination) + ":" + std::to_string(m.fPort) +
                           ": no route");
            return Finish(p, TCP_ADDRESSERROR);
        }
        ep->tcp_socket = std::make_unique<tcp::socket>(io);
        ep->connect = p;
        ep->peer_address = destination;
        ep->peer_port = m.fPort;
        ep->tcp_socket->async_connect(
            tcp::endpoint(address, static_cast<unsigned short>(port)),
            [this, ep, p](const error_code& e) {
                if (ep->connect != p) return;  // closed meanwhile
                ep->connect.reset();
                if (e) {
                    Finish(p, TcpCode(e));
                    return;
                }
                error_code ignored;
                ep->connected = true;
                ep->tcp_socket->set_option(tcp::no_delay(true), ignored);
                ep->local_port = ep->tcp_socket->local_endpoint(ignored).port();
                TCPEndpointConnectMsg& c = p->As<TCPEndpointConnectMsg>();
                c.lAddress = IPAddress(config.address);
                c.lPort = ep->local_port;
                Finish(p, TCP_SUCCESS);
            });
    }

    void TcpSend(const EndpointPtr& ep, const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(TCPEndpointSendMsg), "TCPEndpointSendMsg")) return;
        if (!ep->connected) return Finish(p, TCP_OPERATION_INVALID);
        if (ep->send) return Finish(p, TCP_CONNECTION_BUSY);
        TCPEndpointSendMsg& m = p->As<TCPEndpointSendMsg>();
        if (!InBuffer(m.buffer, m.size)) {
            Refuse(*p, "TCP send of " + std::to_string(m.size) + " bytes outside any shared buffer");
            return Finish(p, TCP_BUFFER_INVALID);
        }
        if (m.size == 0) return Finish(p, TCP_SUCCESS);
        if (ep->radio_conn) {
            ep->send = p;
            p->radio_wait = true;
            radio_tcp->Write(ep->radio_conn, m.buffer, static_cast<std::size_t>(m.size),
                             kernel.Now());
            return RadioProgress(ep);
        }
        p->staging.assign(m.buffer, m.buffer + m.size);
        ep->send = p;
        asio::async_write(*ep->tcp_socket, asio::buffer(p->staging),
                          [this, ep, p](const error_code& e, std::size_t) {
                              if (ep->send != p) return;
                              ep->send.reset();
                              Finish(p, TcpCode(e));
                              if (PendingPtr close = std::move(ep->close_after_send)) {
                                  CloseSocket(ep, false);
                                  Finish(close, TCP_SUCCESS);
                              }
                          });
    }

    void TcpReceive(const EndpointPtr& ep, const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(TCPEndpointReceiveMsg), "TCPEndpointReceiveMsg")) return;
        if (!ep->connected) return Finish(p, TCP_OPERATION_INVALID);
        if (ep->receive) return Finish(p, TCP_CONNECTION_BUSY);
        TCPEndpointReceiveMsg& m = p->As<TCPEndpointReceiveMsg>();
        if (m.sizeMax <= 0 || !InBuffer(m.buffer, m.sizeMax)) {
            Refuse(*p, "TCP receive of up to " + std::to_string(m.sizeMax) +
                           " bytes outside any shared buffer");
            return Finish(p, TCP_BUFFER_INVALID);
        }
        if (ep->eof) return Finish(p, TCP_CONNECTION_CLOSED);
        if (m.sizeMin < 1) m.sizeMin = 1;
        if (m.sizeMin > m.sizeMax) m.sizeMin = m.sizeMax;
        p->staging.resize(static_cast<std::size_t>(m.sizeMax));
        p->got = 0;
        ep->receive = p;
        if (ep->radio_conn) {
            p->radio_wait = true;
            return RadioProgress(ep);
        }
        ReadMore(ep, p);
    }

    // Reads until sizeMin bytes are in; only while a receive is pending, so a
    // peer that floods is held back by TCP itself.
    void ReadMore(const EndpointPtr& ep, const PendingPtr& p) {
        std::size_t room = p->staging.size() - static_cast<std::size_t>(p->got);
        ep->tcp_socket->async_read_some(
            asio::buffer(p->staging.data() + p->got, room),
            [this, ep, p](const error_code& e, std::size_t n) {
                if (ep->receive != p) return;
                p->got += static_cast<int>(n);
                TCPEndpointReceiveMsg& m = p->As<TCPEndpointReceiveMsg>();
                if (!e && p->got < m.sizeMin) return ReadMore(ep, p);
                ep->receive.reset();
                if (e == asio::error::eof) ep->eof = true;
                if (p->got > 0 && (!e || e == asio::error::eof)) {
                    // The last bytes before a close may be fewer than sizeMin.
                    DeliverReceived(p, m.buffer, m.sizeMax, TCP_SUCCESS, TCP_BUFFER_INVALID);
                    m.sizeMin = p->got;
                    return Finish(p, p->As<TCPEndpointReceiveMsg>().error);
                }
                m.sizeMin = 0;
                Finish(p, TcpCode(e));
            });
    }

    // Copies what arrived into the program's buffer, if it still is one.
    void DeliverReceived(const PendingPtr& p, byte* buffer, int size_max, int ok, int bad) {
        int code = ok;
        if (InBuffer(buffer, size_max)) {
            std::memcpy(buffer, p->staging.data(), static_cast<std::size_t>(p->got));
        } else {
            Refuse(*p, "receive buffer was destroyed while the receive was pending");
            code = bad;
        }
        SetError(p->bytes, code);
    }

    void TcpClose(const EndpointPtr& ep, const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(TCPEndpointCloseMsg), "TCPEndpointCloseMsg")) return;
        const bool abort = p->As<TCPEndpointCloseMsg>().abort;
        if (ep->radio_conn) return RadioClose(ep, p, abort);
        // A graceful close delivers what the program already handed over: the
        // send in flight completes, is answered, and only then does the FIN go
        // and the close answer (Sony's TinyFTPD sends its 221 reply and closes
        // at once). Everything else pending ends first, as the connection goes.
        const bool flush = !abort && ep->send && ep->tcp_socket;
        for (PendingPtr* slot : {&ep->listen, &ep->connect, &ep->send, &ep->receive}) {
            if (flush && slot == &ep->send) continue;
            if (PendingPtr pending = std::move(*slot)) {
                if (slot == &ep->receive) pending->As<TCPEndpointReceiveMsg>().sizeMin = 0;
                Finish(pending, abort ? TCP_CONNECTION_RESET : TCP_CONNECTION_CLOSED);
            }
        }
        Forget(ep);
        if (flush) {
            ep->close_after_send = p;
            return;
        }
        CloseSocket(ep, abort);
        Finish(p, TCP_SUCCESS);
    }

    // A radio connection's queued bytes stay with RadioTcp, which sends them before its FIN:
    // a send in flight is done as far as the program can tell.
    void RadioClose(const EndpointPtr& ep, const PendingPtr& p, bool abort) {
        for (PendingPtr* slot : {&ep->listen, &ep->connect, &ep->send, &ep->receive}) {
            if (PendingPtr pending = std::move(*slot)) {
                int code = abort ? TCP_CONNECTION_RESET : TCP_CONNECTION_CLOSED;
                if (slot == &ep->send && !abort) code = TCP_SUCCESS;
                if (slot == &ep->receive) pending->As<TCPEndpointReceiveMsg>().sizeMin = 0;
                Finish(pending, code);
            }
        }
        const bool handshaking = radio_tcp->StateOf(ep->radio_conn) != RadioTcp::State::ESTABLISHED;
        if (abort || handshaking) {
            radio_tcp->Abort(ep->radio_conn);
        } else {
            radio_tcp->Close(ep->radio_conn, kernel.Now());
        }
        ep->radio_conn = 0;
        Forget(ep);
        Finish(p, TCP_SUCCESS);
    }

    void CloseSocket(const EndpointPtr& ep, bool abort) {
        if (!ep->tcp_socket) return;
        error_code ignored;
        if (abort) {
            ep->tcp_socket->set_option(asio::socket_base::linger(true, 0), ignored);
        } else {
            ep->tcp_socket->shutdown(tcp::socket::shutdown_send, ignored);
        }
        ep->tcp_socket->close(ignored);
    }

    void TcpAddress(const EndpointPtr& ep, const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(TCPEndpointAddressMsg), "TCPEndpointAddressMsg")) return;
        if (!ep->connected) return Finish(p, TCP_OPERATION_INVALID);
        TCPEndpointAddressMsg& m = p->As<TCPEndpointAddressMsg>();
        m.lAddress = IPAddress(config.address);
        m.lPort = ep->local_port;
        m.fAddress = IPAddress(ep->peer_address);
        m.fPort = ep->peer_port;
        Finish(p, TCP_SUCCESS);
    }

    // --- UDP

    static int UdpCode(const error_code& ec) {
        namespace e = asio::error;
        if (!ec) return UDP_SUCCESS;
        if (ec == e::connection_refused) return UDP_PORT_UNREACHABLE;
        if (ec == e::host_unreachable) return UDP_HOST_UNREACHABLE;
        if (ec == e::network_unreachable) return UDP_NETWORK_UNREACHABLE;
        if (ec == e::message_size) return UDP_MESSAGE_TOO_LONG;
        if (ec == e::address_in_use) return UDP_ADDRESSINUSE;
        if (ec == e::operation_aborted) return UDP_CONNECTION_CLOSED;
        return UDP_FAIL;
    }

    void Udp(const EndpointPtr& ep, const PendingPtr& p) {
        switch (p->As<antEnvMsg>().dstOperation) {
            case UDPEndpoint_Operation_Bind: return UdpBind(ep, p);
            case UDPEndpoint_Operation_Connect: return UdpConnect(ep, p);
            case UDPEndpoint_Operation_Send: return UdpSend(ep, p);
            case UDPEndpoint_Operation_Receive: return UdpReceive(ep, p);
            case UDPEndpoint_Operation_Close: return UdpClose(ep, p);
            default:
                Refuse(*p, "UDP request " + std::to_string(p->As<antEnvMsg>().dstOperation) +
                               " is not emulated");
                return Finish(p, UDP_OPERATION_UNKNOWN);
        }
    }

    // Binds the endpoint's socket to the robot's port (0: any); a code on failure.
    int UdpOpen(const EndpointPtr& ep, int port, const PendingPtr& p) {
        // A port another endpoint of this robot holds is in use on the robot itself.
        for (const auto& [index, other] : endpoints) {
            if (port != 0 && other != ep && other->udp_socket && other->udp_port == port) {
                return UDP_ADDRESSINUSE;
            }
        }
        std::optional<int> mapped = HostPortOf(port, p);
        if (!mapped) return UDP_ADDRESSERROR;
        const int host_port = *mapped;
        auto open = [&](int at, error_code& ec) {
            auto address = asio::ip::make_address(config.bind_address, ec);
            auto socket = std::make_unique<udp::socket>(io);
            if (!ec) socket->open(udp::v4(), ec);
            if (!ec) socket->set_option(asio::socket_base::broadcast(true), ec);
            if (!ec) socket->bind(udp::endpoint(address, static_cast<unsigned short>(at)), ec);
            return socket;
        };
        error_code ec;
        auto socket = open(host_port, ec);
        if (ec) {
            const std::string where = "bind udp " + std::to_string(port) + " (host " +
                                      config.bind_address + ":" + std::to_string(host_port) +
                                      "): " + ec.message();
            error_code again;
            if (host_port != 0) socket = open(0, again);
            if (host_port == 0 || again) {
                Refuse(*p, where);
                return ec == asio::error::address_in_use ? UDP_ADDRESSINUSE : UDP_ADDRESSERROR;
            }
            // As for TCP: the robot's program does not depend on the PC's ports.
            Refuse(*p, where + "; the PC reaches it on another port (see the port map)");
            ec.clear();
        }
        int actual = socket->local_endpoint(ec).port();
        ep->udp_socket = std::move(socket);
        ep->udp_port = static_cast<Port>(port == 0 ? actual : port);
        if (port != 0) Map("udp", port, config.bind_address, actual);
        ep->host_read_buffer.resize(UDP_MAX_DATAGRAM);
        ReadHost(ep);
        return UDP_SUCCESS;
    }

    void ReadHost(const EndpointPtr& ep) {
        ep->udp_socket->async_receive_from(
            asio::buffer(ep->host_read_buffer), ep->host_read_from,
            [this, ep](const error_code& e, std::size_t n) {
                if (e == asio::error::operation_aborted || !ep->udp_socket ||
                    !ep->udp_socket->is_open()) {
                    return;
                }
                if (!e) {
                    Arrive(ep, Datagram{HostOrder(ep->host_read_from.address()),
                                        ep->host_read_from.port(),
                                        std::string(reinterpret_cast<char*>(ep->host_read_buffer.data()), n)});
                }
                ReadHost(ep);
            });
    }

    // A datagram for the endpoint: to the waiting receive, or into the inbox,
    // which holds a bounded number, as a socket's buffer does.
    void Arrive(const EndpointPtr& ep, Datagram d) {
        if (ep->inbox.size() >= UDP_INBOX) {
            ep->inbox.pop_front();
            ++ep->dropped;
        }
        ep->inbox.push_back(std::move(d));
        TryReceive(ep);
    }

    void TryReceive(const EndpointPtr& ep) {
        if (!ep->receive || ep->inbox.empty()) return;
        PendingPtr p = std::move(ep->receive);
        Datagram d = std::move(ep->inbox.front());
        ep->inbox.pop_front();
        UDPEndpointReceiveMsg& r = p->As<UDPEndpointReceiveMsg>();
        const int n = static_cast<int>(d.bytes.size());
        // A datagram larger than the buffer is cut to it, and says so.
        p->got = n < r.size ? n : r.size;
        p->staging.assign(d.bytes.begin(), d.bytes.begin() + p->got);
        DeliverReceived(p, r.buffer, r.size, UDP_SUCCESS, UDP_BUFFER_INVALID);
        int code = p->As<UDPEndpointReceiveMsg>().error;
        if (code == UDP_SUCCESS && n > r.size) code = UDP_MESSAGE_TOO_LONG;
        r.size = p->got;
        r.address = IPAddress(d.address);
        r.port = d.port;
        Finish(p, code);
    }

    void UdpBind(const EndpointPtr& ep, const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(UDPEndpointBindMsg), "UDPEndpointBindMsg")) return;
        if (ep->udp_socket) return Finish(p, UDP_OPERATION_INVALID);
        Finish(p, UdpOpen(ep, p->As<UDPEndpointBindMsg>().port, p));
    }

    // Where a robot-side destination is on the host. Broadcasts reach the
    // PC's side of the link (a port on the default route).
    std::optional<udp::endpoint> UdpDestination(Ip4 destination, int port) {
        if (destination == 0xffffffffu || destination == config.Broadcast()) {
            destination = 0;  // routed by default
        } else if (destination == config.address) {
            port += config.port_offset;
        }
        error_code ec;
        auto address = asio::ip::make_address(
            destination == 0 ? config.default_route : config.RouteTo(destination), ec);
        if (ec || port <= 0 || port > 65535) return std::nullopt;
        return udp::endpoint(address, static_cast<unsigned short>(port));
    }

    void UdpConnect(const EndpointPtr& ep, const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(UDPEndpointConnectMsg), "UDPEndpointConnectMsg")) return;
        UDPEndpointConnectMsg& m = p->As<UDPEndpointConnectMsg>();
        std::optional<udp::endpoint> to = UdpDestination(m.address.Address(), m.port);
        if (!to) return Finish(p, UDP_ADDRESSERROR);
        if (!ep->udp_socket) {
            if (int code = UdpOpen(ep, 0, p); code != UDP_SUCCESS) return Finish(p, code);
        }
        ep->udp_peer = *to;
        ep->radio_peer = std::make_pair(m.address.Address(), m.port);
        Finish(p, UDP_SUCCESS);
    }

    void UdpSend(const EndpointPtr& ep, const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(UDPEndpointSendMsg), "UDPEndpointSendMsg")) return;
        if (ep->send) return Finish(p, UDP_CONNECTION_BUSY);
        UDPEndpointSendMsg& m = p->As<UDPEndpointSendMsg>();
        if (!InBuffer(m.buffer, m.size)) {
            Refuse(*p, "UDP send of " + std::to_string(m.size) + " bytes outside any shared buffer");
            return Finish(p, UDP_BUFFER_INVALID);
        }
        if (m.size > UDP_MAX_DATAGRAM) return Finish(p, UDP_MESSAGE_TOO_LONG);
        if (!ep->udp_socket) {
            if (int code = UdpOpen(ep, 0, p); code != UDP_SUCCESS) return Finish(p, code);
        }
        // To another robot: over the radio, where there is one (a world).
        Ip4 destination = m.address.Address();
        Port destination_port = m.port;
        if (destination == 0 && destination_port == 0 && ep->radio_peer) {
            destination = ep->radio_peer->first;
            destination_port = ep->radio_peer->second;
        }
        if (radio && OverTheRadio(destination)) {
            if (m.size > static_cast<int>(RADIO_MTU)) {
                Refuse(*p, "UDP datagram of " + std::to_string(m.size) +
                               " bytes for the radio, over its " + std::to_string(RADIO_MTU));
                return Finish(p, UDP_MESSAGE_TOO_LONG);
            }
            RadioDatagram d;
            d.src_address = config.address;
            d.src_port = ep->udp_port;
            d.dst_address = destination;
            d.dst_port = destination_port;
            d.payload.assign(reinterpret_cast<const char*>(m.buffer), static_cast<std::size_t>(m.size));
            ++radio_sent;
            radio(d);
            return Finish(p, UDP_SUCCESS);
        }
        std::optional<udp::endpoint> to;
        if (m.address.Address() == 0 && m.port == 0) {
            to = ep->udp_peer;
        } else {
            to = UdpDestination(m.address.Address(), m.port);
        }
        if (!to) return Finish(p, UDP_ADDRESSERROR);
        p->staging.assign(m.buffer, m.buffer + m.size);
        ep->send = p;
        ep->udp_socket->async_send_to(asio::buffer(p->staging), *to,
                                      [this, ep, p](const error_code& e, std::size_t) {
                                          if (ep->send != p) return;
                                          ep->send.reset();
                                          Finish(p, UdpCode(e));
                                      });
    }

    void UdpReceive(const EndpointPtr& ep, const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(UDPEndpointReceiveMsg), "UDPEndpointReceiveMsg")) return;
        if (!ep->udp_socket) return Finish(p, UDP_OPERATION_INVALID);
        if (ep->receive) return Finish(p, UDP_CONNECTION_BUSY);
        UDPEndpointReceiveMsg& m = p->As<UDPEndpointReceiveMsg>();
        if (m.size <= 0 || !InBuffer(m.buffer, m.size)) {
            Refuse(*p, "UDP receive of up to " + std::to_string(m.size) +
                           " bytes outside any shared buffer");
            return Finish(p, UDP_BUFFER_INVALID);
        }
        ep->receive = p;
        TryReceive(ep);
    }

    void UdpClose(const EndpointPtr& ep, const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(UDPEndpointCloseMsg), "UDPEndpointCloseMsg")) return;
        for (PendingPtr* slot : {&ep->send, &ep->receive}) {
            if (PendingPtr pending = std::move(*slot)) Finish(pending, UDP_CONNECTION_CLOSED);
        }
        if (ep->udp_socket) {
            error_code ignored;
            ep->udp_socket->close(ignored);
        }
        ep->inbox.clear();
        Forget(ep);
        Finish(p, UDP_SUCCESS);
    }

    // --- the name service, from the host table

    void Dns(const EndpointPtr& ep, const PendingPtr& p) {
        switch (p->As<antEnvMsg>().dstOperation) {
            case DNSEndpoint_Operation_GetHostByName: return DnsByName(ep, p);
            case DNSEndpoint_Operation_GetHostByAddr: return DnsByAddr(ep, p);
            case DNSEndpoint_Operation_GetAddress: return DnsAddress(ep, p);
            case DNSEndpoint_Operation_GetAlias: return DnsAlias(ep, p);
            case DNSEndpoint_Operation_GetServerAddresses: return DnsServers(p);
            case DNSEndpoint_Operation_SetServerAddresses: return DnsSetServers(p);
            case DNSEndpoint_Operation_GetDefaultDomainName: return DnsDomain(p);
            case DNSEndpoint_Operation_SetDefaultDomainName: return DnsSetDomain(p);
            case DNSEndpoint_Operation_Close:
                if (!SizeAtLeast(p, sizeof(DNSEndpointCloseMsg), "DNSEndpointCloseMsg")) return;
                Forget(ep);
                return Finish(p, DNS_SUCCESS);
            default:
                Refuse(*p, "DNS request " + std::to_string(p->As<antEnvMsg>().dstOperation) +
                               " is unknown");
                return Finish(p, DNS_OPERATION_UNKNOWN);
        }
    }

    // The robot's own name and localhost are in every table. A name ending in
    // '.' is fully qualified (RFC 1912; Sony's DNSLookUp adds the dot): it is
    // looked up without the dot and never completed with the default domain.
    std::optional<HostEntry> Lookup(std::string name) const {
        const bool absolute = name.size() > 1 && name.back() == '.';
        if (absolute) name.pop_back();
        if (const HostEntry* h = config.FindHost(name)) return *h;
        std::string fqdn = config.domain.empty() ? "" : config.hostname + "." + config.domain;
        if (name == config.hostname || (!fqdn.empty() && name == fqdn)) {
            return HostEntry{config.address, config.hostname, {}};
        }
        if (name == "localhost") return HostEntry{0x7f000001, "localhost", {}};
        if (!absolute && !config.domain.empty() && name.find('.') == std::string::npos) {
            if (const HostEntry* h = config.FindHost(name + "." + config.domain)) return *h;
        }
        return std::nullopt;
    }

    template <typename Msg>
    void FillHost(Msg& m, const HostEntry& h) {
        m.host_address = IPAddress(h.address);
        m.server_address = IPAddress(config.name_servers.empty() ? 0 : config.name_servers[0]);
        m.n_address = 1;
        m.n_alias = static_cast<int>(h.aliases.size());
        std::memset(m.name, 0, sizeof(m.name));
        std::strncpy(m.name, h.name.c_str(), sizeof(m.name) - 1);
    }

    void DnsByName(const EndpointPtr& ep, const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(DNSEndpointGetHostByNameMsg), "DNSEndpointGetHostByNameMsg")) {
            return;
        }
        DNSEndpointGetHostByNameMsg& m = p->As<DNSEndpointGetHostByNameMsg>();
        char name[MAXDNAME + 1] = {};
        std::memcpy(name, m.name, MAXDNAME);
        ep->last_host = Lookup(name);
        if (!ep->last_host) return NotFound(m, p);
        FillHost(m, *ep->last_host);
        Finish(p, DNS_SUCCESS);
    }

    void DnsByAddr(const EndpointPtr& ep, const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(DNSEndpointGetHostByAddrMsg), "DNSEndpointGetHostByAddrMsg")) {
            return;
        }
        DNSEndpointGetHostByAddrMsg& m = p->As<DNSEndpointGetHostByAddrMsg>();
        Ip4 address = m.host_address.Address();
        ep->last_host.reset();
        if (const HostEntry* h = config.FindHost(address)) {
            ep->last_host = *h;
        } else if (address == config.address) {
            ep->last_host = HostEntry{config.address, config.hostname, {}};
        } else if (address == 0x7f000001) {
            ep->last_host = HostEntry{address, "localhost", {}};
        }
        if (!ep->last_host) return NotFound(m, p);
        FillHost(m, *ep->last_host);
        Finish(p, DNS_SUCCESS);
    }

    // Programs test n_address rather than the error (Sony's DNSLookUp does), so
    // a failed lookup says it found no address; the query stays as it was.
    template <typename Msg>
    void NotFound(Msg& m, const PendingPtr& p) {
        m.n_address = 0;
        m.n_alias = 0;
        Finish(p, DNS_HOST_NOT_FOUND);
    }

    void DnsAddress(const EndpointPtr& ep, const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(DNSEndpointGetAddressMsg), "DNSEndpointGetAddressMsg")) return;
        DNSEndpointGetAddressMsg& m = p->As<DNSEndpointGetAddressMsg>();
        if (!ep->last_host || m.index != 0) return Finish(p, DNS_INDEX_INVALID);
        m.address = IPAddress(ep->last_host->address);
        Finish(p, DNS_SUCCESS);
    }

    void DnsAlias(const EndpointPtr& ep, const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(DNSEndpointGetAliasMsg), "DNSEndpointGetAliasMsg")) return;
        DNSEndpointGetAliasMsg& m = p->As<DNSEndpointGetAliasMsg>();
        if (!ep->last_host || m.index < 0 ||
            m.index >= static_cast<int>(ep->last_host->aliases.size())) {
            return Finish(p, DNS_INDEX_INVALID);
        }
        std::memset(m.name, 0, sizeof(m.name));
        std::strncpy(m.name, ep->last_host->aliases[static_cast<std::size_t>(m.index)].c_str(),
                     sizeof(m.name) - 1);
        Finish(p, DNS_SUCCESS);
    }

    void DnsServers(const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(DNSEndpointGetServerAddressesMsg),
                         "DNSEndpointGetServerAddressesMsg")) {
            return;
        }
        DNSEndpointGetServerAddressesMsg& m = p->As<DNSEndpointGetServerAddressesMsg>();
        m.nscount = 0;
        for (Ip4 server : config.name_servers) {
            if (m.nscount == MAXNS) break;
            m.addrList[m.nscount++] = IPAddress(server);
        }
        Finish(p, DNS_SUCCESS);
    }

    void DnsSetServers(const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(DNSEndpointSetServerAddressesMsg),
                         "DNSEndpointSetServerAddressesMsg")) {
            return;
        }
        DNSEndpointSetServerAddressesMsg& m = p->As<DNSEndpointSetServerAddressesMsg>();
        if (m.nscount < 0 || m.nscount > MAXNS) return Finish(p, DNS_INDEX_INVALID);
        config.name_servers.clear();
        for (int i = 0; i < m.nscount; ++i) config.name_servers.push_back(m.addrList[i].Address());
        Finish(p, DNS_SUCCESS);
    }

    void DnsDomain(const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(DNSEndpointGetDefaultDomainNameMsg),
                         "DNSEndpointGetDefaultDomainNameMsg")) {
            return;
        }
        DNSEndpointGetDefaultDomainNameMsg& m = p->As<DNSEndpointGetDefaultDomainNameMsg>();
        std::memset(m.name, 0, sizeof(m.name));
        std::strncpy(m.name, config.domain.c_str(), sizeof(m.name) - 1);
        Finish(p, DNS_SUCCESS);
    }

    void DnsSetDomain(const PendingPtr& p) {
        if (!SizeAtLeast(p, sizeof(DNSEndpointSetDefaultDomainNameMsg),
                         "DNSEndpointSetDefaultDomainNameMsg")) {
            return;
        }
        DNSEndpointSetDefaultDomainNameMsg& m = p->As<DNSEndpointSetDefaultDomainNameMsg>();
        char name[MAXDNAME + 1] = {};
        std::memcpy(name, m.name, MAXDNAME);
        config.domain = name;
        Finish(p, DNS_SUCCESS);
    }
};

IpStack::Impl* IpStack::Impl::s_active = nullptr;

IpStack::IpStack(aperios::Kernel& kernel, NetConfig config)
    : m_impl(std::make_unique<Impl>(kernel, std::move(config))) {}

IpStack::~IpStack() {
    if (Impl::s_active == m_impl.get()) Impl::s_active = nullptr;
}

OID IpStack::Install() {
    Impl::s_active = m_impl.get();
    aperios::Kernel& k = m_impl->kernel;
    m_impl->oid = k.AddObject("IPStack", aperios::SYSTEM_OBJECT_FILE);
    k.SetEntry(m_impl->oid, Entry_antEnv_Initialize, Impl::OnMessage, "Initialize");
    k.SetEntry(m_impl->oid, Entry_antEnv_HartBeat, Impl::OnMessage, "HartBeat");
    k.SetEntry(m_impl->oid, Entry_antEnv_External, Impl::OnMessage, "External");
    return m_impl->oid;
}

void IpStack::Poll(aperios::Micros max_wait) {
    if (max_wait > 0) m_impl->io.run_one_for(std::chrono::microseconds(max_wait));
    m_impl->io.poll();
}

void IpStack::SetNoticeSink(std::function<void(const std::string&)> sink) {
    m_impl->notice = std::move(sink);
}

void IpStack::SetInterruptCheck(std::function<bool()> interrupted) {
    m_impl->interrupted = std::move(interrupted);
}

void IpStack::SetRadio(std::function<void(const RadioDatagram&)> send) {
    m_impl->SetRadio(std::move(send));
}
void IpStack::RadioIn(const RadioDatagram& datagram) { m_impl->RadioIn(datagram); }
void IpStack::RadioTick() { m_impl->RadioTick(); }
std::size_t IpStack::RadioConnections() const {
    return m_impl->radio_tcp ? m_impl->radio_tcp->Connections() : 0;
}
std::uint64_t IpStack::RadioRetransmissions() const {
    return m_impl->radio_tcp ? m_impl->radio_tcp->Retransmissions() : 0;
}
std::uint64_t IpStack::RadioSent() const { return m_impl->radio_sent; }
std::uint64_t IpStack::RadioReceived() const { return m_impl->radio_received; }

const NetConfig& IpStack::Config() const { return m_impl->config; }
const std::vector<PortMapping>& IpStack::Mappings() const { return m_impl->mappings; }
std::size_t IpStack::EndpointCount() const { return m_impl->endpoints.size(); }
std::size_t IpStack::BufferCount() const { return m_impl->buffers.size(); }

}  // namespace openr::net
