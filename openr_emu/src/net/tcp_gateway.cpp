// TCPGateway: subject-observer connections over TCP, through the IPStack.
#include "net/tcp_gateway.h"

#include <EndpointTypes.h>
#include <MCOOP.h>
#include <OPENR/OObserver.h>
#include <OPENR/OPENRMessages.h>
#include <OPENR/OSubject.h>
#include <TCPEndpointMsg.h>
#include <ant.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <deque>
#include <sstream>
#include <utility>

namespace openr::net {

std::vector<GatewayLine> ParseGatewayConfig(const std::string& text, const std::string& file,
                                            std::vector<std::string>* errors) {
    std::vector<GatewayLine> lines;
    std::istringstream in(text);
    std::string raw;
    int number = 0;
    auto error = [&](const std::string& message) {
        errors->push_back(file + ":" + std::to_string(number) + ": error: " + message);
    };
    while (std::getline(in, raw)) {
        ++number;
        if (size_t hash = raw.find('#'); hash != std::string::npos) raw.resize(hash);
        std::istringstream words(raw);
        GatewayLine g;
        g.line = number;
        std::string name, port, rest;
        if (!(words >> name)) continue;
        if (!(words >> port)) {
            error(name + " has no port");
            continue;
        }
        words >> g.address;
        if (words >> rest) {
            error("unexpected \"" + rest + "\" after the address");
            continue;
        }
        char* end = nullptr;
        long p = std::strtol(port.c_str(), &end, 10);
        if (*end != 0 || p < 1 || p > 65535) {
            error("port \"" + port + "\" is not 1 to 65535");
            continue;
        }
        g.port = static_cast<int>(p);
        if (name == "!ROBOT_PROXY" || name == "TCPGateway.Proxy.AperiosMessage.P") {
            lines.push_back(g);  // the Aperios message proxy: its port only
            continue;
        }
        // TCPGateway.NAME.TYPE.S or .O
        size_t first = name.find('.');
        size_t last = name.rfind('.');
        if (name.compare(0, 11, "TCPGateway.") != 0 || first == last ||
            name.find('.', first + 1) == last || last + 2 != name.size() ||
            (name[last + 1] != 'S' && name[last + 1] != 'O')) {
            error("\"" + name + "\" is not a TCPGateway service (TCPGateway.NAME.TYPE.S or .O)");
            continue;
        }
        g.service = name;
        lines.push_back(g);
    }
    return lines;
}

namespace {

// A link's frames: [u32 length, little-endian][u8 kind][payload], length
// counting the kind byte and the payload.
enum FrameKind : std::uint8_t { FRAME_READY = 1, FRAME_DATA = 2 };
const std::size_t MAX_FRAME = 8u << 20;
const std::size_t MAX_QUEUED = 16u << 20;
const uint32 LINK_BUFFER = 64 * 1024;
const int MAX_LINKS = 32;
const aperios::Micros RETRY_US = 500000;

// Entries after the four lifecycle hooks.
enum : Selector {
    LISTEN_CONT = 4,
    CONNECT_CONT,
    RECEIVE_CONT,
    SEND_CONT,
    RETRY,
    FIRST_SERVICE_ENTRY = 16  // two per link: connect/notify or control/ready
};

}  // namespace

struct TcpGateway::Impl {
    struct Link {
        GatewayLine line;
        bool subject = false;  // the gateway's side is a subject (".S")
        std::unique_ptr<OSubject> sbj;
        std::unique_ptr<OObserver> obs;
        antModuleRef endpoint;
        bool open = false;       // an endpoint exists
        bool connected = false;
        bool sending = false;
        bool want_ready = false;  // a local observer is ready, not yet told
        antSharedBuffer send_buffer, recv_buffer;
        byte* send_data = nullptr;
        byte* recv_data = nullptr;
        std::deque<std::vector<std::uint8_t>> queue;
        std::size_t queued = 0;
        std::vector<std::uint8_t> inbox;
    };

    aperios::Kernel& kernel;
    OID oid;
    antStackRef stack;
    std::vector<Link> links;
    bool started = false;

    explicit Impl(aperios::Kernel& k) : kernel(k) {}

    static Impl* s_active;

    void Say(const std::string& text) {
        std::fprintf(stderr, "aibo-robot: TCPGateway: %s\n", text.c_str());
    }

    // --- lifecycle

    static void OnHook(void*) {
        OStatusMessage reply(oSUCCESS);
        Reply(&reply, sizeof(reply));
    }
    static void OnStart(void*) {
        if (s_active) s_active->Start();
        OnHook(nullptr);
    }
    static void OnStop(void*) {
        if (s_active) s_active->Stop();
        OnHook(nullptr);
    }

    void Start() {
        started = true;
        stack = antStackRef(const_cast<char*>("IPStack"));
        for (std::size_t i = 0; i < links.size(); ++i) {
            Link& l = links[i];
            if (!Buffer(&l.send_buffer, &l.send_data) || !Buffer(&l.recv_buffer, &l.recv_data)) {
                return;
            }
            Open(static_cast<int>(i));
        }
    }

    void Stop() {
        for (Link& l : links) {
            if (!l.open) continue;
            TCPEndpointCloseMsg close(l.endpoint);
            close.Call(stack, sizeof(close));
            l.open = l.connected = false;
        }
        started = false;
    }

    bool Buffer(antSharedBuffer* buffer, byte** data) {
        antEnvCreateSharedBufferMsg create(LINK_BUFFER);
        create.Call(stack, sizeof(create));
        if (create.error != ANT_SUCCESS) {
            Say("no shared buffer from the IPStack (" + std::string(antErrorString(create.error)) +
                ")");
            return false;
        }
        *buffer = create.buffer;
        buffer->Map();
        *data = static_cast<byte*>(buffer->GetAddress());
        return true;
    }

    // --- the link's TCP side

    void Open(int index) {
        Link& l = links[static_cast<std::size_t>(index)];
        antEnvCreateEndpointMsg create(EndpointType_TCP, LINK_BUFFER * 2);
        create.Call(stack, sizeof(create));
        if (create.error != ANT_SUCCESS) {
            Say(Name(l) + ": no TCP endpoint (" + antErrorString(create.error) + ")");
            return;
        }
        l.endpoint = create.moduleRef;
        l.open = true;
        if (l.line.address.empty()) {
            TCPEndpointListenMsg listen(l.endpoint, IP_ADDR_ANY, static_cast<Port>(l.line.port));
            listen.continuation = reinterpret_cast<void*>(static_cast<intptr_t>(index));
            listen.Send(stack, oid, LISTEN_CONT, sizeof(listen));
        } else {
            TCPEndpointConnectMsg connect(l.endpoint, IP_ADDR_ANY, IP_PORT_ANY,
                                          IPAddress(l.line.address.c_str()),
                                          static_cast<Port>(l.line.port));
            connect.continuation = reinterpret_cast<void*>(static_cast<intptr_t>(index));
            connect.Send(stack, oid, CONNECT_CONT, sizeof(connect));
        }
    }

    static std::string Name(const Link& l) {
        return (l.line.service.empty() ? std::string("proxy") : l.line.service) + " (port " +
               std::to_string(l.line.port) + ")";
    }

    static int IndexOf(void* msg) {
        return static_cast<int>(
            reinterpret_cast<intptr_t>(static_cast<antEnvMsg*>(msg)->continuation));
    }
    Link* LinkOf(void* msg) {
        int index = IndexOf(msg);
        return index >= 0 && index < static_cast<int>(links.size()) ? &links[static_cast<std::size_t>(index)]
                                                                     : nullptr;
    }

    static void OnListen(void* msg) {
        if (s_active) s_active->Connected(msg, static_cast<TCPEndpointListenMsg*>(msg)->error);
    }
    static void OnConnect(void* msg) {
        if (s_active) s_active->Connected(msg, static_cast<TCPEndpointConnectMsg*>(msg)->error);
    }

    void Connected(void* msg, TCPEndpointError error) {
        Link* l = LinkOf(msg);
        if (l == nullptr || !l->open) return;
        int index = IndexOf(msg);
        if (error != TCP_SUCCESS) {
            // The far side is not up yet, or went: try again shortly.
            Drop(*l);
            kernel.SetTimeEvent(RETRY_US, 0, oid, RETRY, &index, sizeof(index));
            return;
        }
        l->connected = true;
        Say(Name(*l) + ": connected");
        Receive(index);
        if (l->subject && l->want_ready) SendReady(index, true);
    }

    static void OnRetry(void* msg) {
        if (!s_active || !s_active->started) return;
        int index = *static_cast<int*>(msg);
        if (index >= 0 && index < static_cast<int>(s_active->links.size()) &&
            !s_active->links[static_cast<std::size_t>(index)].open) {
            s_active->Open(index);
        }
    }

    void Drop(Link& l) {
        if (l.open) {
            TCPEndpointCloseMsg close(l.endpoint, false, 0, true);
            close.Call(stack, sizeof(close));
        }
        l.open = l.connected = l.sending = false;
        l.inbox.clear();
    }

    void Receive(int index) {
        Link& l = links[static_cast<std::size_t>(index)];
        TCPEndpointReceiveMsg receive(l.endpoint, l.recv_data, 1, static_cast<int>(LINK_BUFFER));
        receive.continuation = reinterpret_cast<void*>(static_cast<intptr_t>(index));
        receive.Send(stack, oid, RECEIVE_CONT, sizeof(receive));
    }

    static void OnReceive(void* msg) {
        if (s_active) s_active->Received(static_cast<TCPEndpointReceiveMsg*>(msg));
    }

    void Received(TCPEndpointReceiveMsg* msg) {
        Link* l = LinkOf(msg);
        if (l == nullptr || !l->connected) return;
        int index = IndexOf(msg);
        if (msg->error != TCP_SUCCESS) {
            Say(Name(*l) + ": the far side closed the link; waiting for it again");
            Drop(*l);
            kernel.SetTimeEvent(RETRY_US, 0, oid, RETRY, &index, sizeof(index));
            return;
        }
        l->inbox.insert(l->inbox.end(), l->recv_data, l->recv_data + msg->sizeMin);
        std::size_t at = 0;
        while (l->inbox.size() - at >= 5) {
            std::uint32_t length = 0;
            for (int b = 3; b >= 0; --b) length = (length << 8) | l->inbox[at + static_cast<std::size_t>(b)];
            if (length == 0 || length > MAX_FRAME) {
                Say(Name(*l) + ": bad frame of " + std::to_string(length) + " bytes; link reset");
                Drop(*l);
                kernel.SetTimeEvent(RETRY_US, 0, oid, RETRY, &index, sizeof(index));
                return;
            }
            if (l->inbox.size() - at - 4 < length) break;
            Frame(*l, l->inbox[at + 4], l->inbox.data() + at + 5, length - 1);
            at += 4 + length;
        }
        l->inbox.erase(l->inbox.begin(), l->inbox.begin() + static_cast<std::ptrdiff_t>(at));
        Receive(index);
    }

    // A frame from the far side.
    void Frame(Link& l, std::uint8_t kind, const std::uint8_t* payload, std::size_t size) {
        if (kind == FRAME_READY && !l.subject && size == 1) {
            if (payload[0]) {
                l.obs->AssertReady();
            } else {
                l.obs->DeassertReady();
            }
        } else if (kind == FRAME_DATA && l.subject) {
            l.sbj->SetData(payload, size);
            l.sbj->NotifyObservers();
        }
    }

    void Queue(int index, FrameKind kind, const void* payload, std::size_t size) {
        Link& l = links[static_cast<std::size_t>(index)];
        if (!l.connected) return;
        if (l.queued + size > MAX_QUEUED) {
            Say(Name(l) + ": the far side is " + std::to_string(l.queued) +
                " bytes behind; data dropped");
            return;
        }
        std::vector<std::uint8_t> frame(5 + size);
        std::uint32_t length = static_cast<std::uint32_t>(size + 1);
        for (int b = 0; b < 4; ++b) frame[static_cast<std::size_t>(b)] = static_cast<std::uint8_t>(length >> (8 * b));
        frame[4] = kind;
        if (size > 0) std::memcpy(frame.data() + 5, payload, size);
        l.queued += frame.size();
        l.queue.push_back(std::move(frame));
        Pump(index);
    }

    void Pump(int index) {
        Link& l = links[static_cast<std::size_t>(index)];
        if (l.sending || l.queue.empty() || !l.connected) return;
        std::vector<std::uint8_t>& front = l.queue.front();
        std::size_t n = front.size() < LINK_BUFFER ? front.size() : LINK_BUFFER;
        std::memcpy(l.send_data, front.data(), n);
        TCPEndpointSendMsg send(l.endpoint, l.send_data, static_cast<int>(n));
        send.continuation = reinterpret_cast<void*>(static_cast<intptr_t>(index));
        send.Send(stack, oid, SEND_CONT, sizeof(send));
        l.sending = true;
    }

    static void OnSend(void* msg) {
        if (s_active) s_active->Sent(static_cast<TCPEndpointSendMsg*>(msg));
    }

    void Sent(TCPEndpointSendMsg* msg) {
        Link* l = LinkOf(msg);
        if (l == nullptr) return;
        l->sending = false;
        if (msg->error != TCP_SUCCESS || l->queue.empty()) return;
        std::vector<std::uint8_t>& front = l->queue.front();
        std::size_t n = static_cast<std::size_t>(msg->size);
        front.erase(front.begin(), front.begin() + static_cast<std::ptrdiff_t>(n));
        l->queued -= n;
        if (front.empty()) l->queue.pop_front();
        Pump(IndexOf(msg));
    }

    void SendReady(int index, bool assert) {
        std::uint8_t flag = assert ? 1 : 0;
        Queue(index, FRAME_READY, &flag, 1);
        links[static_cast<std::size_t>(index)].want_ready = false;
    }

    // --- the ObjectComm side, two entries per link

    template <int I>
    static void OnFirst(void* msg) {
        if (!s_active || I >= static_cast<int>(s_active->links.size())) return;
        Link& l = s_active->links[I];
        if (l.subject) {
            l.sbj->ControlHandler(*static_cast<OControlMessage*>(msg));
        } else {
            l.obs->ConnectHandler(*static_cast<OConnectMessage*>(msg));
        }
    }

    template <int I>
    static void OnSecond(void* msg) {
        if (!s_active || I >= static_cast<int>(s_active->links.size())) return;
        Link& l = s_active->links[I];
        if (l.subject) {
            // A local observer's readiness goes to the far side's subject.
            OReadyMessage* ready = static_cast<OReadyMessage*>(msg);
            l.sbj->ReadyHandler(*ready);
            bool assert = ready->command == objcommCMD_ASSERT_READY;
            if (l.connected) {
                s_active->SendReady(I, assert);
            } else {
                l.want_ready = assert;
            }
        } else {
            ONotifyEvent event;
            l.obs->NotifyHandler(*static_cast<ONotifyMessage*>(msg), &event);
            for (int d = 0; d < event.NumOfData(); ++d) {
                RCRegion* region = event.RCData(d);
                s_active->Queue(I, FRAME_DATA, event.Data(d), region ? region->Size() : 0);
            }
        }
    }

    template <std::size_t... I>
    static std::array<std::pair<aperios::EntryFn, aperios::EntryFn>, sizeof...(I)> Table(
        std::index_sequence<I...>) {
        return {std::make_pair(&OnFirst<static_cast<int>(I)>, &OnSecond<static_cast<int>(I)>)...};
    }
};

TcpGateway::Impl* TcpGateway::Impl::s_active = nullptr;

TcpGateway::TcpGateway(aperios::Kernel& kernel) : m_impl(std::make_unique<Impl>(kernel)) {}

TcpGateway::~TcpGateway() {
    if (Impl::s_active == m_impl.get()) Impl::s_active = nullptr;
}

OID TcpGateway::Install(const std::vector<GatewayLine>& lines) {
    Impl& g = *m_impl;
    Impl::s_active = &g;
    aperios::Kernel& k = g.kernel;
    g.oid = k.AddObject("TCPGateway", aperios::SYSTEM_OBJECT_FILE);
    k.SetEntry(g.oid, oentryINIT, Impl::OnHook, "Init");
    k.SetEntry(g.oid, oentrySTART, Impl::OnStart, "Start");
    k.SetEntry(g.oid, oentrySTOP, Impl::OnStop, "Stop");
    k.SetEntry(g.oid, oentryDESTROY, Impl::OnHook, "Destroy");
    k.SetEntry(g.oid, LISTEN_CONT, Impl::OnListen, "ListenCont");
    k.SetEntry(g.oid, CONNECT_CONT, Impl::OnConnect, "ConnectCont");
    k.SetEntry(g.oid, RECEIVE_CONT, Impl::OnReceive, "ReceiveCont");
    k.SetEntry(g.oid, SEND_CONT, Impl::OnSend, "SendCont");
    k.SetEntry(g.oid, RETRY, Impl::OnRetry, "Retry");
    static const auto table = Impl::Table(std::make_index_sequence<MAX_LINKS>());
    for (const GatewayLine& line : lines) {
        if (g.links.size() == static_cast<std::size_t>(MAX_LINKS)) {
            std::fprintf(stderr, "aibo-robot: TCPGateway: more than %d links; the rest ignored\n",
                         MAX_LINKS);
            break;
        }
        std::size_t i = g.links.size();
        g.links.emplace_back();
        Impl::Link& l = g.links.back();
        l.line = line;
        l.subject = !line.service.empty() && line.service.back() == 'S';
        Selector first = static_cast<Selector>(FIRST_SERVICE_ENTRY + 2 * i);
        Selector second = static_cast<Selector>(first + 1);
        const std::string label = "Link" + std::to_string(i);
        if (line.service.empty()) {
            // The proxy: its port only, no service.
        } else if (l.subject) {
            l.sbj = std::make_unique<OSubject>();
            k.SetEntry(g.oid, first, table[i].first, label + ".Control");
            k.SetEntry(g.oid, second, table[i].second, label + ".Ready");
            l.sbj->SetReadyEntry(OServiceEntry(g.oid, second));
            k.RegisterService(line.service, OServiceEntry(g.oid, first));
        } else {
            l.obs = std::make_unique<OObserver>();
            k.SetEntry(g.oid, first, table[i].first, label + ".Connect");
            k.SetEntry(g.oid, second, table[i].second, label + ".Notify");
            l.obs->SetNotifyEntry(OServiceEntry(g.oid, second));
            k.RegisterService(line.service, OServiceEntry(g.oid, first));
        }
    }
    return g.oid;
}

}  // namespace openr::net
