// The codec: explicit little-endian writes and bounds-checked reads, one function per
// message type on each side, so a field added to one side shows up missing on the other.
#include "world/protocol.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace world {

bool operator==(const Pose& a, const Pose& b) {
    return a.x == b.x && a.y == b.y && a.heading == b.heading;
}
bool operator==(const JointAngle& a, const JointAngle& b) {
    return a.id == b.id && a.microrad == b.microrad;
}
bool operator==(const WireContact& a, const WireContact& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z && a.vx == b.vx && a.vy == b.vy;
}
bool operator==(const Attitude& a, const Attitude& b) {
    return a.height == b.height && a.pitch == b.pitch && a.roll == b.roll;
}
bool operator==(const WireBall& a, const WireBall& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z && a.radius == b.radius;
}
bool operator==(const Hello& a, const Hello& b) {
    return a.protocol_version == b.protocol_version && a.robot_name == b.robot_name &&
           a.team == b.team && a.model == b.model;
}
bool operator==(const Welcome& a, const Welcome& b) {
    return a.robot_id == b.robot_id && a.tick_us == b.tick_us && a.first_tick == b.first_tick &&
           a.quantum == b.quantum && a.start == b.start && a.seed == b.seed && a.field == b.field;
}
bool operator==(const Reject& a, const Reject& b) { return a.reason == b.reason; }
bool operator==(const RobotTick& a, const RobotTick& b) {
    return a.tick == b.tick && a.dx == b.dx && a.dy == b.dy && a.dtheta == b.dtheta &&
           a.attitude == b.attitude && a.joints == b.joints && a.contacts == b.contacts;
}
bool operator==(const OtherRobot& a, const OtherRobot& b) {
    return a.robot_id == b.robot_id && a.team == b.team && a.pose == b.pose && a.joints == b.joints;
}
bool operator==(const WorldTick& a, const WorldTick& b) {
    return a.tick == b.tick && a.pose == b.pose && a.ball == b.ball && a.others == b.others;
}
bool operator==(const Bye& a, const Bye& b) { return a.reason == b.reason; }
bool operator==(const CameraRequest& a, const CameraRequest& b) {
    return a.request_id == b.request_id;
}
bool operator==(const RadioPacket& a, const RadioPacket& b) {
    return a.tick == b.tick && a.src_address == b.src_address && a.src_port == b.src_port &&
           a.dst_address == b.dst_address && a.dst_port == b.dst_port && a.payload == b.payload &&
           a.protocol == b.protocol;
}

bool operator==(const CpuObjectLine& a, const CpuObjectLine& b) {
    return a.object == b.object && a.handlers == b.handlers && a.cpu_percent == b.cpu_percent &&
           a.p50_us == b.p50_us && a.p90_us == b.p90_us && a.p99_us == b.p99_us &&
           a.max_us == b.max_us && a.images_skipped == b.images_skipped &&
           a.effector_underruns == b.effector_underruns;
}
bool operator==(const CpuReport& a, const CpuReport& b) {
    return a.tick == b.tick && a.model == b.model && a.factor == b.factor &&
           a.virtual_s == b.virtual_s && a.last == b.last && a.objects == b.objects;
}

bool operator==(const CameraImage& a, const CameraImage& b) {
    return a.request_id == b.request_id && a.tick == b.tick && a.png == b.png;
}

MessageType TypeOf(const Message& message) {
    struct Visitor {
        MessageType operator()(const Hello&) const { return MessageType::HELLO; }
        MessageType operator()(const Welcome&) const { return MessageType::WELCOME; }
        MessageType operator()(const Reject&) const { return MessageType::REJECT; }
        MessageType operator()(const RobotTick&) const { return MessageType::ROBOT_TICK; }
        MessageType operator()(const WorldTick&) const { return MessageType::WORLD_TICK; }
        MessageType operator()(const Bye&) const { return MessageType::BYE; }
        MessageType operator()(const CameraRequest&) const { return MessageType::CAMERA_REQUEST; }
        MessageType operator()(const CameraImage&) const { return MessageType::CAMERA_IMAGE; }
        MessageType operator()(const RadioPacket&) const { return MessageType::RADIO_PACKET; }
        MessageType operator()(const CpuReport&) const { return MessageType::CPU_REPORT; }
    };
    return std::visit(Visitor{}, message);
}

const char* TypeName(uint8_t type) {
    switch (static_cast<MessageType>(type)) {
        case MessageType::HELLO:
            return "Hello";
        case MessageType::WELCOME:
            return "Welcome";
        case MessageType::REJECT:
            return "Reject";
        case MessageType::ROBOT_TICK:
            return "RobotTick";
        case MessageType::WORLD_TICK:
            return "WorldTick";
        case MessageType::BYE:
            return "Bye";
        case MessageType::CAMERA_REQUEST:
            return "CameraRequest";
        case MessageType::CAMERA_IMAGE:
            return "CameraImage";
        case MessageType::RADIO_PACKET:
            return "RadioPacket";
        case MessageType::CPU_REPORT:
            return "CpuReport";
    }
    return "unknown";
}

size_t MaxPayloadSize(uint8_t type) {
    return static_cast<MessageType>(type) == MessageType::CAMERA_IMAGE ? MAX_CAMERA_PAYLOAD_SIZE
                                                                       : MAX_PAYLOAD_SIZE;
}

const char* DecodeErrorKindName(DecodeErrorKind kind) {
    switch (kind) {
        case DecodeErrorKind::OVERSIZED:
            return "oversized frame";
        case DecodeErrorKind::TRUNCATED:
            return "truncated payload";
        case DecodeErrorKind::UNKNOWN_TYPE:
            return "unknown message type";
        case DecodeErrorKind::BAD_STRING:
            return "bad string length";
        case DecodeErrorKind::BAD_VALUE:
            return "bad value";
        case DecodeErrorKind::TRAILING_BYTES:
            return "trailing bytes";
        case DecodeErrorKind::VERSION_MISMATCH:
            return "protocol version mismatch";
    }
    return "decode error";
}

namespace {

// Widths on the wire, for the size checks of lists before their elements are read.
constexpr size_t JOINT_WIRE_SIZE = 1 + 4;
constexpr size_t CONTACT_WIRE_SIZE = 5 * 8;
// The smallest object line of a CpuReport: an empty name, a real and seven u64s.
constexpr size_t CPU_LINE_MIN_WIRE_SIZE = 2 + 8 + 7 * 8;
constexpr size_t MAX_LIST_COUNT = 0xFFFF;

class Writer {
public:
    explicit Writer(std::vector<uint8_t>& out) : m_out(out) {}

    void U8(uint8_t value) { m_out.push_back(value); }
    void U16(uint16_t value) { Unsigned(value, 2); }
    void U32(uint32_t value) { Unsigned(value, 4); }
    void U64(uint64_t value) { Unsigned(value, 8); }
    void S32(int32_t value) { Unsigned(static_cast<uint32_t>(value), 4); }
    void F64(double value) {
        uint64_t bits = 0;
        static_assert(sizeof bits == sizeof value, "IEEE-754 binary64 expected");
        std::memcpy(&bits, &value, sizeof bits);
        U64(bits);
    }
    void Str(const std::string& value, size_t limit, const char* field) {
        if (value.size() > limit) {
            throw std::length_error(std::string("world protocol: ") + field + " is " +
                                    std::to_string(value.size()) + " bytes, over the limit of " +
                                    std::to_string(limit));
        }
        U16(static_cast<uint16_t>(value.size()));
        m_out.insert(m_out.end(), value.begin(), value.end());
    }
    // A blob: a u32 length and that many bytes; the frame's limit bounds it.
    void Blob(const std::string& value) {
        U32(static_cast<uint32_t>(value.size()));
        m_out.insert(m_out.end(), value.begin(), value.end());
    }
    void Count(size_t count, const char* field) {
        if (count > MAX_LIST_COUNT) {
            throw std::length_error(std::string("world protocol: too many ") + field);
        }
        U16(static_cast<uint16_t>(count));
    }

private:
    void Unsigned(uint64_t value, int bytes) {
        for (int i = 0; i < bytes; ++i) m_out.push_back(static_cast<uint8_t>(value >> (8 * i)));
    }

    std::vector<uint8_t>& m_out;
};

// Reads fields off one payload. The first failure is kept and every later read returns
// zeros, so a decode function reads straight through and checks once at the end.
class Reader {
public:
    Reader(const uint8_t* data, size_t size, const char* type)
        : m_data(data), m_size(size), m_type(type) {}

    uint8_t U8(const char* field) { return static_cast<uint8_t>(Unsigned(1, field)); }
    uint16_t U16(const char* field) { return static_cast<uint16_t>(Unsigned(2, field)); }
    uint32_t U32(const char* field) { return static_cast<uint32_t>(Unsigned(4, field)); }
    uint64_t U64(const char* field) { return Unsigned(8, field); }
    int32_t S32(const char* field) { return static_cast<int32_t>(U32(field)); }
    double F64(const char* field) {
        uint64_t bits = U64(field);
        double value = 0.0;
        std::memcpy(&value, &bits, sizeof value);
        if (!std::isfinite(value)) {
            Fail(DecodeErrorKind::BAD_VALUE, std::string("non-finite ") + field);
            return 0.0;
        }
        return value;
    }
    Team TeamField(const char* field) {
        uint8_t value = U8(field);
        if (value > static_cast<uint8_t>(Team::Blue)) {
            Fail(DecodeErrorKind::BAD_VALUE,
                 std::string(field) + " is " + std::to_string(value) + ", not 0 (red) or 1 (blue)");
            return Team::Red;
        }
        return static_cast<Team>(value);
    }
    std::string Str(size_t limit, const char* field) {
        size_t length = U16(field);
        if (Failed()) return {};
        if (length > limit) {
            Fail(DecodeErrorKind::BAD_STRING, std::string(field) + " length " +
                                                  std::to_string(length) + " over the limit of " +
                                                  std::to_string(limit));
            return {};
        }
        if (length > Remaining()) {
            Fail(DecodeErrorKind::BAD_STRING, std::string(field) + " length " +
                                                  std::to_string(length) +
                                                  " runs past the payload");
            return {};
        }
        std::string value(reinterpret_cast<const char*>(m_data + m_pos), length);
        m_pos += length;
        return value;
    }
    // A blob's bytes, its length checked against what is left before anything is copied.
    std::string Blob(const char* field) {
        size_t length = U32(field);
        if (Failed()) return {};
        if (length > Remaining()) {
            Fail(DecodeErrorKind::TRUNCATED, std::string("truncated in ") + field + " (" +
                                                 std::to_string(length) + " bytes announced)");
            return {};
        }
        std::string value(reinterpret_cast<const char*>(m_data + m_pos), length);
        m_pos += length;
        return value;
    }
    // A list's count, checked against what is left before anything is allocated for it.
    size_t Count(size_t element_size, const char* field) {
        size_t count = U16(field);
        if (Failed()) return 0;
        if (count * element_size > Remaining()) {
            Fail(DecodeErrorKind::TRUNCATED, std::string("truncated in ") + field + " (" +
                                                 std::to_string(count) + " announced)");
            return 0;
        }
        return count;
    }
    void Fail(DecodeErrorKind kind, const std::string& what) {
        if (m_error) return;
        m_error = DecodeError{kind, std::string(m_type) + ": " + what};
    }
    // The decoded message, or the first error, or trailing bytes if any are left.
    std::variant<Message, DecodeError> Finish(Message message) {
        if (!m_error && m_pos != m_size) {
            Fail(DecodeErrorKind::TRAILING_BYTES,
                 std::to_string(m_size - m_pos) + " bytes after the last field");
        }
        if (m_error) return *m_error;
        return message;
    }
    bool Failed() const { return m_error.has_value(); }
    size_t Remaining() const { return m_size - m_pos; }

private:
    uint64_t Unsigned(size_t bytes, const char* field) {
        if (m_error) return 0;
        if (Remaining() < bytes) {
            Fail(DecodeErrorKind::TRUNCATED, std::string("truncated in ") + field);
            return 0;
        }
        uint64_t value = 0;
        for (size_t i = 0; i < bytes; ++i) value |= uint64_t{m_data[m_pos + i]} << (8 * i);
        m_pos += bytes;
        return value;
    }

    const uint8_t* m_data;
    size_t m_size;
    size_t m_pos = 0;
    const char* m_type;
    std::optional<DecodeError> m_error;
};

void WritePose(Writer& w, const Pose& pose) {
    w.F64(pose.x);
    w.F64(pose.y);
    w.F64(pose.heading);
}

Pose ReadPose(Reader& r) {
    Pose pose;
    pose.x = r.F64("pose.x");
    pose.y = r.F64("pose.y");
    pose.heading = r.F64("pose.heading");
    return pose;
}

void WriteJoints(Writer& w, const std::vector<JointAngle>& joints) {
    w.Count(joints.size(), "joints");
    for (const JointAngle& joint : joints) {
        w.U8(joint.id);
        w.S32(joint.microrad);
    }
}

std::vector<JointAngle> ReadJoints(Reader& r) {
    std::vector<JointAngle> joints(r.Count(JOINT_WIRE_SIZE, "joints"));
    for (JointAngle& joint : joints) {
        joint.id = r.U8("joint id");
        joint.microrad = r.S32("joint angle");
    }
    return joints;
}

struct PayloadWriter {
    Writer& w;

    void operator()(const Hello& m) const {
        // The version goes first so that any later layout can still be told apart.
        w.U16(m.protocol_version);
        w.Str(m.robot_name, MAX_NAME_LENGTH, "robot name");
        w.U8(static_cast<uint8_t>(m.team));
        w.Str(m.model, MAX_NAME_LENGTH, "model");
    }
    void operator()(const Welcome& m) const {
        w.U32(m.robot_id);
        w.U32(m.tick_us);
        w.U32(m.first_tick);
        if (m.quantum == 0 || m.quantum > MAX_QUANTUM) {
            throw std::length_error("world protocol: quantum is " + std::to_string(m.quantum) +
                                    ", not 1 to " + std::to_string(MAX_QUANTUM));
        }
        w.U32(m.quantum);
        WritePose(w, m.start);
        w.U64(m.seed);
        w.Str(m.field, MAX_FIELD_TEXT_LENGTH, "field");
    }
    void operator()(const Reject& m) const { w.Str(m.reason, MAX_REASON_LENGTH, "reason"); }
    void operator()(const RobotTick& m) const {
        w.U32(m.tick);
        w.F64(m.dx);
        w.F64(m.dy);
        w.F64(m.dtheta);
        w.F64(m.attitude.height);
        w.F64(m.attitude.pitch);
        w.F64(m.attitude.roll);
        WriteJoints(w, m.joints);
        w.Count(m.contacts.size(), "contacts");
        for (const WireContact& c : m.contacts) {
            w.F64(c.x);
            w.F64(c.y);
            w.F64(c.z);
            w.F64(c.vx);
            w.F64(c.vy);
        }
    }
    void operator()(const WorldTick& m) const {
        w.U32(m.tick);
        WritePose(w, m.pose);
        w.F64(m.ball.x);
        w.F64(m.ball.y);
        w.F64(m.ball.z);
        w.F64(m.ball.radius);
        w.Count(m.others.size(), "others");
        for (const OtherRobot& o : m.others) {
            w.U32(o.robot_id);
            w.U8(static_cast<uint8_t>(o.team));
            WritePose(w, o.pose);
            WriteJoints(w, o.joints);
        }
    }
    void operator()(const Bye& m) const { w.Str(m.reason, MAX_REASON_LENGTH, "reason"); }
    void operator()(const CameraRequest& m) const { w.U32(m.request_id); }
    void operator()(const CameraImage& m) const {
        w.U32(m.request_id);
        w.U32(m.tick);
        w.Blob(m.png);
    }
    void operator()(const RadioPacket& m) const {
        w.U32(m.tick);
        w.U32(m.src_address);
        w.U16(m.src_port);
        w.U32(m.dst_address);
        w.U16(m.dst_port);
        w.Str(m.payload, MAX_RADIO_PAYLOAD, "payload");
        if (m.protocol != RADIO_UDP) w.U8(m.protocol);
    }
    void operator()(const CpuReport& m) const {
        if (!(m.factor > 0.0) || !(m.virtual_s >= 0.0)) {
            throw std::length_error("world protocol: CpuReport with factor " +
                                    std::to_string(m.factor) + " and virtual time " +
                                    std::to_string(m.virtual_s));
        }
        if (m.objects.size() > MAX_CPU_REPORT_OBJECTS) {
            throw std::length_error("world protocol: CpuReport of " +
                                    std::to_string(m.objects.size()) + " objects");
        }
        w.U32(m.tick);
        w.Str(m.model, MAX_NAME_LENGTH, "cpu model");
        w.F64(m.factor);
        w.F64(m.virtual_s);
        w.U8(m.last ? 1 : 0);
        w.Count(m.objects.size(), "objects");
        for (const CpuObjectLine& o : m.objects) {
            w.Str(o.object, MAX_NAME_LENGTH, "object name");
            w.U64(o.handlers);
            w.F64(o.cpu_percent);
            w.U64(o.p50_us);
            w.U64(o.p90_us);
            w.U64(o.p99_us);
            w.U64(o.max_us);
            w.U64(o.images_skipped);
            w.U64(o.effector_underruns);
        }
    }
};

std::variant<Message, DecodeError> DecodeHello(Reader& r) {
    Hello m;
    m.protocol_version = r.U16("protocol version");
    if (!r.Failed() && m.protocol_version != PROTOCOL_VERSION) {
        // The rest of the payload may follow another layout: do not read it.
        return DecodeError{DecodeErrorKind::VERSION_MISMATCH,
                           "Hello: protocol version " + std::to_string(m.protocol_version) +
                               ", this world speaks " + std::to_string(PROTOCOL_VERSION)};
    }
    m.robot_name = r.Str(MAX_NAME_LENGTH, "robot name");
    m.team = r.TeamField("team");
    m.model = r.Str(MAX_NAME_LENGTH, "model");
    return r.Finish(std::move(m));
}

std::variant<Message, DecodeError> DecodeWelcome(Reader& r) {
    Welcome m;
    m.robot_id = r.U32("robot id");
    m.tick_us = r.U32("tick length");
    m.first_tick = r.U32("first tick");
    m.quantum = r.U32("quantum");
    if (!r.Failed() && (m.quantum == 0 || m.quantum > MAX_QUANTUM)) {
        r.Fail(DecodeErrorKind::BAD_VALUE, "quantum is " + std::to_string(m.quantum) +
                                               ", not 1 to " + std::to_string(MAX_QUANTUM));
    }
    m.start = ReadPose(r);
    m.seed = r.U64("seed");
    m.field = r.Str(MAX_FIELD_TEXT_LENGTH, "field");
    return r.Finish(std::move(m));
}

std::variant<Message, DecodeError> DecodeRobotTick(Reader& r) {
    RobotTick m;
    m.tick = r.U32("tick");
    m.dx = r.F64("dx");
    m.dy = r.F64("dy");
    m.dtheta = r.F64("dtheta");
    m.attitude.height = r.F64("height");
    m.attitude.pitch = r.F64("pitch");
    m.attitude.roll = r.F64("roll");
    m.joints = ReadJoints(r);
    m.contacts.resize(r.Count(CONTACT_WIRE_SIZE, "contacts"));
    for (WireContact& c : m.contacts) {
        c.x = r.F64("contact x");
        c.y = r.F64("contact y");
        c.z = r.F64("contact z");
        c.vx = r.F64("contact vx");
        c.vy = r.F64("contact vy");
    }
    return r.Finish(std::move(m));
}

std::variant<Message, DecodeError> DecodeWorldTick(Reader& r) {
    WorldTick m;
    m.tick = r.U32("tick");
    m.pose = ReadPose(r);
    m.ball.x = r.F64("ball x");
    m.ball.y = r.F64("ball y");
    m.ball.z = r.F64("ball z");
    m.ball.radius = r.F64("ball radius");
    // The smallest robot on the wire: id, team, pose and an empty joint list.
    constexpr size_t MIN_OTHER_SIZE = 4 + 1 + 3 * 8 + 2;
    m.others.resize(r.Count(MIN_OTHER_SIZE, "others"));
    for (OtherRobot& o : m.others) {
        o.robot_id = r.U32("other robot id");
        o.team = r.TeamField("other team");
        o.pose = ReadPose(r);
        o.joints = ReadJoints(r);
        if (r.Failed()) break;
    }
    return r.Finish(std::move(m));
}

std::variant<Message, DecodeError> DecodeCpuReport(Reader& r) {
    CpuReport m;
    m.tick = r.U32("tick");
    m.model = r.Str(MAX_NAME_LENGTH, "cpu model");
    m.factor = r.F64("factor");
    if (!r.Failed() && !(m.factor > 0.0)) {
        r.Fail(DecodeErrorKind::BAD_VALUE, "factor " + std::to_string(m.factor) + ", not above 0");
    }
    m.virtual_s = r.F64("virtual time");
    if (!r.Failed() && m.virtual_s < 0.0) {
        r.Fail(DecodeErrorKind::BAD_VALUE, "negative virtual time");
    }
    const uint8_t last = r.U8("last");
    if (!r.Failed() && last > 1) {
        r.Fail(DecodeErrorKind::BAD_VALUE, "last is " + std::to_string(last) + ", not 0 or 1");
    }
    m.last = last == 1;
    const size_t count = r.Count(CPU_LINE_MIN_WIRE_SIZE, "objects");
    if (!r.Failed() && count > MAX_CPU_REPORT_OBJECTS) {
        r.Fail(DecodeErrorKind::BAD_VALUE, std::to_string(count) + " objects, over the limit of " +
                                               std::to_string(MAX_CPU_REPORT_OBJECTS));
    }
    if (r.Failed()) return r.Finish(std::move(m));
    m.objects.resize(count);
    for (CpuObjectLine& o : m.objects) {
        o.object = r.Str(MAX_NAME_LENGTH, "object name");
        o.handlers = r.U64("handlers");
        o.cpu_percent = r.F64("cpu percent");
        if (!r.Failed() && o.cpu_percent < 0.0) {
            r.Fail(DecodeErrorKind::BAD_VALUE, "negative cpu percent");
        }
        o.p50_us = r.U64("p50");
        o.p90_us = r.U64("p90");
        o.p99_us = r.U64("p99");
        o.max_us = r.U64("max");
        o.images_skipped = r.U64("images skipped");
        o.effector_underruns = r.U64("effector underruns");
        if (r.Failed()) break;
    }
    return r.Finish(std::move(m));
}

}  // namespace

void AppendFrame(const Message& message, std::vector<uint8_t>& out) {
    size_t start = out.size();
    Writer w(out);
    w.U32(0);
    w.U8(static_cast<uint8_t>(TypeOf(message)));
    std::visit(PayloadWriter{w}, message);
    size_t payload = out.size() - start - FRAME_HEADER_SIZE;
    if (payload > MaxPayloadSize(static_cast<uint8_t>(TypeOf(message)))) {
        out.resize(start);
        throw std::length_error(
            "world protocol: " + std::string(TypeName(static_cast<uint8_t>(TypeOf(message)))) +
            " payload of " + std::to_string(payload) + " bytes is over the frame limit");
    }
    for (int i = 0; i < 4; ++i) out[start + i] = static_cast<uint8_t>(payload >> (8 * i));
}

std::vector<uint8_t> EncodeFrame(const Message& message) {
    std::vector<uint8_t> out;
    AppendFrame(message, out);
    return out;
}

std::variant<Message, DecodeError> DecodePayload(uint8_t type, const uint8_t* data, size_t size) {
    Reader r(data, size, TypeName(type));
    switch (static_cast<MessageType>(type)) {
        case MessageType::HELLO:
            return DecodeHello(r);
        case MessageType::WELCOME:
            return DecodeWelcome(r);
        case MessageType::REJECT: {
            Reject m{r.Str(MAX_REASON_LENGTH, "reason")};
            return r.Finish(std::move(m));
        }
        case MessageType::ROBOT_TICK:
            return DecodeRobotTick(r);
        case MessageType::WORLD_TICK:
            return DecodeWorldTick(r);
        case MessageType::BYE: {
            Bye m{r.Str(MAX_REASON_LENGTH, "reason")};
            return r.Finish(std::move(m));
        }
        case MessageType::CAMERA_REQUEST: {
            CameraRequest m{r.U32("request id")};
            return r.Finish(std::move(m));
        }
        case MessageType::CAMERA_IMAGE: {
            CameraImage m;
            m.request_id = r.U32("request id");
            m.tick = r.U32("tick");
            m.png = r.Blob("png");
            return r.Finish(std::move(m));
        }
        case MessageType::RADIO_PACKET: {
            RadioPacket m;
            m.tick = r.U32("tick");
            m.src_address = r.U32("source address");
            m.src_port = r.U16("source port");
            m.dst_address = r.U32("destination address");
            m.dst_port = r.U16("destination port");
            m.payload = r.Str(MAX_RADIO_PAYLOAD, "payload");
            if (!r.Failed() && r.Remaining() > 0) {
                m.protocol = r.U8("protocol");
                if (m.protocol != RADIO_TCP) {
                    r.Fail(DecodeErrorKind::BAD_VALUE,
                           "protocol " + std::to_string(m.protocol) + ", not 6 (TCP); UDP has none");
                }
            }
            return r.Finish(std::move(m));
        }
        case MessageType::CPU_REPORT:
            return DecodeCpuReport(r);
    }
    return DecodeError{DecodeErrorKind::UNKNOWN_TYPE,
                       "type byte " + std::to_string(type) + " names no message"};
}

Decoder::Decoder(size_t max_payload, size_t max_camera_payload)
    : m_max_payload(max_payload), m_max_camera_payload(max_camera_payload) {}

void Decoder::Feed(const void* data, size_t size) {
    if (m_error || size == 0) return;
    // Drop what was consumed before growing, so the buffer never holds more than one
    // frame plus one read.
    if (m_read > 0) {
        m_buffer.erase(m_buffer.begin(), m_buffer.begin() + static_cast<std::ptrdiff_t>(m_read));
        m_read = 0;
    }
    const auto* bytes = static_cast<const uint8_t*>(data);
    m_buffer.insert(m_buffer.end(), bytes, bytes + size);
}

std::optional<Message> Decoder::Next() {
    if (m_error) return std::nullopt;
    size_t available = m_buffer.size() - m_read;
    if (available < FRAME_HEADER_SIZE) return std::nullopt;
    const uint8_t* header = m_buffer.data() + m_read;
    size_t length = size_t{header[0]} | size_t{header[1]} << 8 | size_t{header[2]} << 16 |
                    size_t{header[3]} << 24;
    uint8_t type = header[4];
    // Refuse an oversized frame from its header, before waiting for bytes that may never come.
    size_t limit = static_cast<MessageType>(type) == MessageType::CAMERA_IMAGE
                       ? m_max_camera_payload
                       : m_max_payload;
    if (length > limit) {
        m_error = DecodeError{DecodeErrorKind::OVERSIZED,
                              std::string(TypeName(type)) + ": frame of " + std::to_string(length) +
                                  " bytes, over the limit of " + std::to_string(limit)};
        return std::nullopt;
    }
    if (available < FRAME_HEADER_SIZE + length) return std::nullopt;
    auto result = DecodePayload(type, header + FRAME_HEADER_SIZE, length);
    m_read += FRAME_HEADER_SIZE + length;
    if (auto* error = std::get_if<DecodeError>(&result)) {
        m_error = std::move(*error);
        return std::nullopt;
    }
    return std::get<Message>(std::move(result));
}

}  // namespace world
