// The wire protocol between aibo-world and each aibo-robot: messages, their encoding and a
// decoder for a byte stream. Pure code: no sockets, no clock, no global state.
//
// A frame is [u32 little-endian payload length][u8 message type][payload]. Every integer is
// little-endian and every real an IEEE-754 double written byte by byte in the same order, so
// the encoding does not depend on the host's layout or padding. Strings are a u16 length and
// that many bytes; lists a u16 count and that many elements. Lengths are in millimetres,
// angles in radians unless a name says otherwise; joint angles travel as signed microradians.
//
// The robot opens with Hello; the world answers Welcome (or Reject, and closes). Then, in
// lock-step, the robot sends RobotTick for the tick named in Welcome, the world answers
// WorldTick for that tick once every robot's input is in, the robot sends the next tick, and
// so on. Either side may send Bye before it closes.
//
// With a sync quantum of Q ticks (Welcome::quantum, 1: the exchange above) the exchange
// happens once a quantum: the robot sends its RobotTicks for every tick up to the quantum's
// last one without waiting, moving its body by its own legs meanwhile, and then waits; the
// world steps each of those ticks once every robot's input for it is in and answers with one
// WorldTick, for the quantum's last tick. Quanta are counted from tick 0: tick t ends one
// when (t + 1) is a multiple of Q, so a robot that joins in the middle of a quantum has a
// shorter first one.
//
// Outside the lock-step, the world may send CameraRequest between two WorldTicks; the robot
// answers with one CameraImage (a PNG of its next camera frame, or an empty one when its
// program does not run the camera) before its next RobotTick. These two types were added
// without a version change: they are new type bytes, so no frame of version 1 changes meaning,
// and a peer that never sends a CameraRequest never receives a CameraImage.
//
// The robots' wireless LAN travels in the lock-step too, as RadioPacket (a new type byte, the
// same rule): a robot sends the UDP datagrams its program sent during a tick before that
// tick's RobotTick; the world applies the link model and hands each to the robots it reaches
// before the WorldTick of the tick it arrives in. Nothing else passes between robots.
//
// A robot run with --cpu (docs/cpu.md) sends a CpuReport (a new type byte, the same rule) once
// a virtual second, before the RobotTick that ends the second, and a last one before its Bye:
// per object of its tree, the cost of its handlers on the modelled CPU, the images it missed
// and the effector frames it left dry. The world keeps the latest for the monitor and the
// summary. A robot without --cpu never sends one, so it plays with a world of any build; a
// world built before the type existed closes the connection of a robot that sends one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "world/cpu_report.h"
#include "world/state.h"

namespace world {

// The version this build speaks; a Hello with any other is refused. 2: the Welcome carries
// the world's field. 3: the Welcome carries the sync quantum.
constexpr uint16_t PROTOCOL_VERSION = 3;
// Bytes before a frame's payload: its length (u32) and its type (u8).
constexpr size_t FRAME_HEADER_SIZE = 5;
// The largest payload either side accepts. A WorldTick for 32 robots with 20 joints each is
// under 6 KiB, so this leaves room without letting a garbled length claim gigabytes.
constexpr size_t MAX_PAYLOAD_SIZE = 64 * 1024;
// A CameraImage carries a PNG and may be larger: it alone may reach this size.
constexpr size_t MAX_CAMERA_PAYLOAD_SIZE = 1024 * 1024;
// Limits on strings, so a name cannot fill a log line or a frame.
constexpr size_t MAX_NAME_LENGTH = 64;
constexpr size_t MAX_REASON_LENGTH = 512;
// A field file's text, as the Welcome carries it (the 2004 field's is about 3 KiB).
constexpr size_t MAX_FIELD_TEXT_LENGTH = 16 * 1024;
// The model name a Hello must carry: the only body the world knows.
constexpr const char* MODEL_ERS210 = "ERS-210";

enum class MessageType : uint8_t {
    HELLO = 1,
    WELCOME = 2,
    REJECT = 3,
    ROBOT_TICK = 4,
    WORLD_TICK = 5,
    BYE = 6,
    CAMERA_REQUEST = 7,
    CAMERA_IMAGE = 8,
    RADIO_PACKET = 9,
    CPU_REPORT = 10,
};

// Team is the world's (state.h): red defends the goal at -x. It travels as one byte.

// A pose on the field: x, y in millimetres from the centre spot, heading in radians.
struct Pose {
    double x = 0.0;
    double y = 0.0;
    double heading = 0.0;
};

// One joint's angle. The id is the world's joint index for the model (the ERS-210 has 15
// leg, head and tail joints plus the mouth and ears); the value is signed microradians.
struct JointAngle {
    uint8_t id = 0;
    int32_t microrad = 0;
};

// A point of the robot's body that can touch the ball, in the field frame, with its
// horizontal velocity (mm/s), so that the world can resolve kicks.
struct WireContact {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
    double vx = 0.0;
    double vy = 0.0;
};

// The body's attitude as the legs hold it: body height above the ground (mm), pitch and roll.
struct Attitude {
    double height = 0.0;
    double pitch = 0.0;
    double roll = 0.0;
};

struct WireBall {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
    double radius = 0.0;
};

// Robot to world, first frame: who is connecting.
struct Hello {
    uint16_t protocol_version = PROTOCOL_VERSION;
    std::string robot_name;
    Team team = Team::Red;
    std::string model = MODEL_ERS210;
};

// The longest sync quantum: a second of 8 ms ticks. A Welcome with a longer one (or 0) is
// refused, so that a garbled one cannot make a robot run blind for hours.
constexpr uint32_t MAX_QUANTUM = 125;

// World to robot: accepted. The robot's first RobotTick must carry first_tick.
struct Welcome {
    uint32_t robot_id = 0;
    uint32_t tick_us = 8000;
    uint32_t first_tick = 0;
    // Ticks between two exchanges (see above): 1 to MAX_QUANTUM.
    uint32_t quantum = 1;
    Pose start;
    uint64_t seed = 0;
    // The world's field as a field file (DumpFieldSpec): each robot's camera draws its walls,
    // goals and lines from it. Empty: a host with no field of its own (the robot's scene's).
    std::string field;
};

// World to robot: refused; the world closes the connection after it.
struct Reject {
    std::string reason;
};

// Robot to world, once per tick: what the legs did to the body during that tick.
struct RobotTick {
    uint32_t tick = 0;
    // Body displacement in the body frame at the start of the tick (mm, mm, rad).
    double dx = 0.0;
    double dy = 0.0;
    double dtheta = 0.0;
    Attitude attitude;
    std::vector<JointAngle> joints;
    std::vector<WireContact> contacts;
};

// Another robot as a camera must draw it.
struct OtherRobot {
    uint32_t robot_id = 0;
    Team team = Team::Red;
    Pose pose;
    std::vector<JointAngle> joints;
};

// World to robot, once per tick: the robot's true pose and what its camera must draw.
struct WorldTick {
    uint32_t tick = 0;
    Pose pose;
    WireBall ball;
    std::vector<OtherRobot> others;
};

// Either side, before closing.
struct Bye {
    std::string reason;
};

// World to robot, between two WorldTicks: send a CameraImage of the next camera frame.
struct CameraRequest {
    uint32_t request_id = 0;
};

// Robot to world, the answer to one CameraRequest: the tick of the frame and the PNG's bytes
// (a u32 length and the bytes on the wire); empty when the robot's camera does not run.
struct CameraImage {
    uint32_t request_id = 0;
    uint32_t tick = 0;
    std::string png;
};

// The most a RadioPacket carries: a UDP datagram in one 802.11 frame of 1500 bytes.
constexpr size_t MAX_RADIO_PAYLOAD = 1472;
// The destination of a packet for every robot in reach.
constexpr uint32_t RADIO_BROADCAST = 0xffffffffu;

// A datagram on the robots' wireless LAN. Robot to world: sent by the robot's program
// during tick `tick`. World to robot: arriving in tick `tick`. Addresses are IPv4 in host
// order, the robots' own (their WLANCONF.TXT), never the host's. A packet to address 0 goes
// to no robot: a robot sends one when it joins, so that the world knows its address before its
// program sends anything, and again when its port map grows; its payload is that map, a line
// "tcp|udp ROBOT_PORT HOST_PORT" per port (the monitor links them).
//
// `protocol` is the IP protocol the payload belongs to: UDP (17), or TCP (6), a segment of a
// TCP connection between two robots (the robots' stacks make and read it; the world carries
// it as it carries UDP). It travels as one byte after the payload, and only when it is not
// UDP, so that every UDP frame is byte for byte what it was before TCP was carried.
constexpr uint8_t RADIO_UDP = 17;
constexpr uint8_t RADIO_TCP = 6;
struct RadioPacket {
    uint32_t tick = 0;
    uint32_t src_address = 0;
    uint16_t src_port = 0;
    uint32_t dst_address = 0;  // RADIO_BROADCAST: every other robot
    uint16_t dst_port = 0;
    std::string payload;
    uint8_t protocol = RADIO_UDP;
};

using Message = std::variant<Hello, Welcome, Reject, RobotTick, WorldTick, Bye, CameraRequest,
                             CameraImage, RadioPacket, CpuReport>;

bool operator==(const Pose& a, const Pose& b);
bool operator==(const JointAngle& a, const JointAngle& b);
bool operator==(const WireContact& a, const WireContact& b);
bool operator==(const Attitude& a, const Attitude& b);
bool operator==(const WireBall& a, const WireBall& b);
bool operator==(const Hello& a, const Hello& b);
bool operator==(const Welcome& a, const Welcome& b);
bool operator==(const Reject& a, const Reject& b);
bool operator==(const RobotTick& a, const RobotTick& b);
bool operator==(const OtherRobot& a, const OtherRobot& b);
bool operator==(const WorldTick& a, const WorldTick& b);
bool operator==(const Bye& a, const Bye& b);
bool operator==(const CameraRequest& a, const CameraRequest& b);
bool operator==(const CameraImage& a, const CameraImage& b);
bool operator==(const RadioPacket& a, const RadioPacket& b);
bool operator==(const CpuObjectLine& a, const CpuObjectLine& b);
bool operator==(const CpuReport& a, const CpuReport& b);

// The type byte a message travels with.
MessageType TypeOf(const Message& message);
// "Hello", "WorldTick", ...; "unknown" for a byte that names no type.
const char* TypeName(uint8_t type);

// The largest payload a frame of this type may carry: MAX_CAMERA_PAYLOAD_SIZE for a
// CameraImage, MAX_PAYLOAD_SIZE for every other type byte.
size_t MaxPayloadSize(uint8_t type);

// Appends one complete frame (header and payload) to out. A message whose payload would
// exceed its type's MaxPayloadSize, or whose strings, lists or quantum exceed their limits, is
// our own bug: it throws std::length_error rather than send a frame the peer must refuse.
void AppendFrame(const Message& message, std::vector<uint8_t>& out);
std::vector<uint8_t> EncodeFrame(const Message& message);

enum class DecodeErrorKind {
    OVERSIZED,         // the header claims a payload over the limit
    TRUNCATED,         // the payload ends before its type's fields do
    UNKNOWN_TYPE,      // the type byte names no message
    BAD_STRING,        // a string's length runs past the payload or over its limit
    BAD_VALUE,         // a field holds a value its type forbids (team, non-finite real)
    TRAILING_BYTES,    // the payload goes on after its type's fields end
    VERSION_MISMATCH,  // a Hello for another protocol version
};

const char* DecodeErrorKindName(DecodeErrorKind kind);

struct DecodeError {
    DecodeErrorKind kind = DecodeErrorKind::TRUNCATED;
    // A sentence naming the message type and field, e.g. "RobotTick: truncated in joints".
    std::string reason;
};

// Decodes one payload of the given type; the whole payload must be used.
std::variant<Message, DecodeError> DecodePayload(uint8_t type, const uint8_t* data, size_t size);

// Turns a byte stream, fed in pieces of any size as a socket delivers them, into messages.
// After the first error it stays failed: a stream that lost its framing cannot be trusted
// again, so the connection must be closed.
class Decoder {
public:
    // max_payload bounds every frame but a CameraImage, which max_camera_payload bounds.
    explicit Decoder(size_t max_payload = MAX_PAYLOAD_SIZE,
                     size_t max_camera_payload = MAX_CAMERA_PAYLOAD_SIZE);

    void Feed(const void* data, size_t size);

    // The next complete message, or nothing when more bytes are needed or the stream failed.
    std::optional<Message> Next();

    bool Failed() const { return m_error.has_value(); }
    const std::optional<DecodeError>& Error() const { return m_error; }
    // Bytes held that belong to no message yet.
    size_t Buffered() const { return m_buffer.size() - m_read; }

private:
    size_t m_max_payload;
    size_t m_max_camera_payload;
    std::vector<uint8_t> m_buffer;
    size_t m_read = 0;
    std::optional<DecodeError> m_error;
};

}  // namespace world
