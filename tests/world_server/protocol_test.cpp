// Tests of the world protocol's codec: every message survives a round trip byte for byte,
// the encoding is the documented little-endian layout, the decoder copes with frames split
// anywhere, and each kind of bad frame is refused with its own error and a reason; a
// CameraImage alone may exceed 64 KiB, up to its own limit; a CpuReport's values are checked.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "world/protocol.h"

namespace {

using world::DecodeErrorKind;
using world::Message;

world::RobotTick SampleRobotTick() {
    world::RobotTick tick;
    tick.tick = 123456;
    tick.dx = 1.25;
    tick.dy = -0.5;
    tick.dtheta = 0.003;
    tick.attitude = {105.0, -0.02, 0.01};
    tick.joints = {{0, -523599}, {1, 1000}, {14, 2147483647}, {15, -2147483647 - 1}};
    tick.contacts = {{100.0, 20.0, 5.0, 300.0, -10.0}, {-1.0, 2.0, 3.0, 4.0, 5.0}};
    return tick;
}

world::WorldTick SampleWorldTick() {
    world::WorldTick tick;
    tick.tick = 77;
    tick.pose = {-1000.0, 250.5, 3.14};
    tick.ball = {10.0, -20.0, 40.0, 40.0};
    world::OtherRobot a;
    a.robot_id = 2;
    a.team = world::Team::Blue;
    a.pose = {1.0, 2.0, -1.5};
    a.joints = {{3, 42}};
    world::OtherRobot b;
    b.robot_id = 9;
    b.pose = {0.0, -0.0, 0.0};
    tick.others = {a, b};
    return tick;
}

world::CpuReport SampleCpuReport() {
    world::CpuReport report;
    report.tick = 249;
    report.model = "ers210";
    report.factor = 323.5;
    report.virtual_s = 2.0;
    world::CpuObjectLine eye;
    eye.object = "slowEye";
    eye.handlers = 37;
    eye.cpu_percent = 77.125;
    eye.p50_us = 60901;
    eye.p90_us = 64271;
    eye.p99_us = 73611;
    eye.max_us = 0x1234567890ull;
    eye.images_skipped = 37;
    world::CpuObjectLine move;
    move.object = "slowMove";
    move.effector_underruns = 246;
    report.objects = {eye, move};
    return report;
}

std::vector<Message> SampleMessages() {
    world::Hello hello;
    hello.robot_name = "striker-1";
    hello.team = world::Team::Blue;
    world::Welcome welcome;
    welcome.robot_id = 7;
    welcome.first_tick = 12;
    welcome.quantum = 4;
    welcome.start = {-1000.0, 300.0, 0.0};
    welcome.seed = 0x0123456789abcdefull;
    welcome.field = "goal_width = 800\n";
    return {hello,
            welcome,
            world::Reject{"the field is full"},
            SampleRobotTick(),
            SampleWorldTick(),
            world::Bye{""},
            world::RobotTick{},
            world::WorldTick{},
            world::CameraRequest{42},
            world::CameraImage{3, 900, std::string("\x89PNG\r\n\x1a\n\0\0x", 11)},
            world::CameraImage{},
            world::RadioPacket{12, 0x0a000101, 5400, world::RADIO_BROADCAST, 5400, "ball at 10 20"},
            SampleCpuReport(),
            world::CpuReport{}};
}

// Decodes one whole frame; the test fails unless it yields exactly one message.
Message DecodeOne(const std::vector<uint8_t>& frame) {
    world::Decoder decoder;
    decoder.Feed(frame.data(), frame.size());
    std::optional<Message> message = decoder.Next();
    EXPECT_TRUE(message.has_value()) << (decoder.Error() ? decoder.Error()->reason : "none");
    EXPECT_FALSE(decoder.Next().has_value());
    EXPECT_EQ(decoder.Buffered(), 0u);
    return message ? *message : Message{world::Bye{"decode failed"}};
}

world::DecodeError DecodeFails(const std::vector<uint8_t>& bytes) {
    world::Decoder decoder;
    decoder.Feed(bytes.data(), bytes.size());
    EXPECT_FALSE(decoder.Next().has_value());
    EXPECT_TRUE(decoder.Failed());
    return decoder.Error().value_or(world::DecodeError{DecodeErrorKind::TRUNCATED, ""});
}

// A frame with the given type and raw payload.
std::vector<uint8_t> RawFrame(uint8_t type, const std::vector<uint8_t>& payload) {
    std::vector<uint8_t> frame;
    uint32_t length = static_cast<uint32_t>(payload.size());
    for (int i = 0; i < 4; ++i) frame.push_back(static_cast<uint8_t>(length >> (8 * i)));
    frame.push_back(type);
    frame.insert(frame.end(), payload.begin(), payload.end());
    return frame;
}

// Replaces a frame's payload by its first keep bytes, fixing the header's length.
std::vector<uint8_t> Truncated(const std::vector<uint8_t>& frame, size_t keep) {
    std::vector<uint8_t> payload(frame.begin() + world::FRAME_HEADER_SIZE,
                                 frame.begin() + world::FRAME_HEADER_SIZE + keep);
    return RawFrame(frame[4], payload);
}

TEST(WorldProtocol, EveryMessageRoundTrips) {
    for (const Message& message : SampleMessages()) {
        std::vector<uint8_t> frame = world::EncodeFrame(message);
        Message decoded = DecodeOne(frame);
        EXPECT_TRUE(decoded == message) << world::TypeName(frame[4]);
        EXPECT_EQ(world::EncodeFrame(decoded), frame) << world::TypeName(frame[4]);
    }
}

TEST(WorldProtocol, FrameLayoutIsLittleEndianWithTypeByte) {
    world::Welcome welcome;
    welcome.robot_id = 0x04030201;
    welcome.tick_us = 8000;
    welcome.first_tick = 0;
    welcome.start = {1.0, 0.0, 0.0};
    welcome.seed = 1;
    std::vector<uint8_t> frame = world::EncodeFrame(welcome);
    // id, tick length, first tick, quantum (4 x u32), pose (3 x f64), seed (u64), field (an
    // empty string: its u16 length).
    ASSERT_EQ(frame.size(), world::FRAME_HEADER_SIZE + 16 + 24 + 8 + 2);
    EXPECT_EQ(frame[0], 50);
    EXPECT_EQ(frame[1], 0);
    EXPECT_EQ(frame[4], static_cast<uint8_t>(world::MessageType::WELCOME));
    EXPECT_EQ(frame[5], 0x01);
    EXPECT_EQ(frame[8], 0x04);
    EXPECT_EQ(frame[9], 8000 & 0xFF);
    EXPECT_EQ(frame[10], 8000 >> 8);
    // The quantum, 1 by default.
    EXPECT_EQ(frame[17], 1);
    EXPECT_EQ(frame[20], 0);
    // 1.0 is 0x3FF0000000000000: its high bytes come last.
    EXPECT_EQ(frame[21 + 6], 0xF0);
    EXPECT_EQ(frame[21 + 7], 0x3F);
    // The seed's low byte first, then the field's length, 0.
    EXPECT_EQ(frame[frame.size() - 10], 1);
    EXPECT_EQ(frame[frame.size() - 3], 0);
    EXPECT_EQ(frame[frame.size() - 2], 0);
    EXPECT_EQ(frame.back(), 0);
}

TEST(WorldProtocol, DecoderTakesBytesOneAtATime) {
    std::vector<uint8_t> stream;
    std::vector<Message> messages = SampleMessages();
    for (const Message& message : messages) world::AppendFrame(message, stream);
    world::Decoder decoder;
    std::vector<Message> decoded;
    for (uint8_t byte : stream) {
        decoder.Feed(&byte, 1);
        while (std::optional<Message> message = decoder.Next()) decoded.push_back(*message);
    }
    ASSERT_FALSE(decoder.Failed());
    ASSERT_EQ(decoded.size(), messages.size());
    for (size_t i = 0; i < messages.size(); ++i) EXPECT_TRUE(decoded[i] == messages[i]) << i;
    EXPECT_EQ(decoder.Buffered(), 0u);
}

TEST(WorldProtocol, PartialFrameWaitsForTheRest) {
    std::vector<uint8_t> frame = world::EncodeFrame(SampleRobotTick());
    world::Decoder decoder;
    decoder.Feed(frame.data(), frame.size() - 1);
    EXPECT_FALSE(decoder.Next().has_value());
    EXPECT_FALSE(decoder.Failed());
    EXPECT_EQ(decoder.Buffered(), frame.size() - 1);
    decoder.Feed(&frame.back(), 1);
    EXPECT_TRUE(decoder.Next().has_value());
}

TEST(WorldProtocol, OversizedFrameFailsFromItsHeader) {
    // Only the header arrives: the decoder must not wait for 64 KiB + 1 bytes.
    std::vector<uint8_t> header = {0x01, 0x00, 0x01, 0x00,
                                   static_cast<uint8_t>(world::MessageType::ROBOT_TICK)};
    world::DecodeError error = DecodeFails(header);
    EXPECT_EQ(error.kind, DecodeErrorKind::OVERSIZED);
    EXPECT_NE(error.reason.find("65537"), std::string::npos) << error.reason;
    EXPECT_NE(error.reason.find("RobotTick"), std::string::npos) << error.reason;
}

TEST(WorldProtocol, UnknownTypeFails) {
    world::DecodeError error = DecodeFails(RawFrame(99, {1, 2, 3}));
    EXPECT_EQ(error.kind, DecodeErrorKind::UNKNOWN_TYPE);
    EXPECT_NE(error.reason.find("99"), std::string::npos) << error.reason;
}

TEST(WorldProtocol, TruncatedPayloadFailsForEveryType) {
    for (const Message& message : SampleMessages()) {
        std::vector<uint8_t> frame = world::EncodeFrame(message);
        size_t payload = frame.size() - world::FRAME_HEADER_SIZE;
        // An empty Bye's payload is two bytes; cut every payload by at least one byte.
        for (size_t keep : {size_t{0}, payload / 2, payload - 1}) {
            world::DecodeError error = DecodeFails(Truncated(frame, keep));
            EXPECT_TRUE(error.kind == DecodeErrorKind::TRUNCATED ||
                        error.kind == DecodeErrorKind::BAD_STRING)
                << world::TypeName(frame[4]) << " cut to " << keep << ": " << error.reason;
            EXPECT_NE(error.reason.find(world::TypeName(frame[4])), std::string::npos)
                << error.reason;
        }
    }
}

TEST(WorldProtocol, ListCountPastThePayloadIsTruncatedNotAllocated) {
    std::vector<uint8_t> frame = world::EncodeFrame(world::RobotTick{});
    // The joint count sits after the tick (4) and six reals (48): claim 65535 joints.
    frame[world::FRAME_HEADER_SIZE + 52] = 0xFF;
    frame[world::FRAME_HEADER_SIZE + 53] = 0xFF;
    world::DecodeError error = DecodeFails(frame);
    EXPECT_EQ(error.kind, DecodeErrorKind::TRUNCATED);
    EXPECT_NE(error.reason.find("joints"), std::string::npos) << error.reason;
}

TEST(WorldProtocol, BadStringLengthFails) {
    // A Reject whose reason claims 10 bytes but carries 3.
    world::DecodeError error = DecodeFails(RawFrame(3, {10, 0, 'a', 'b', 'c'}));
    EXPECT_EQ(error.kind, DecodeErrorKind::BAD_STRING);
    // A robot name over the limit, even with the bytes present.
    std::vector<uint8_t> payload = {world::PROTOCOL_VERSION & 0xff, world::PROTOCOL_VERSION >> 8, 65, 0};
    payload.insert(payload.end(), 65, 'x');
    payload.push_back(0);
    payload.push_back(0);
    payload.push_back(0);
    error = DecodeFails(RawFrame(1, payload));
    EXPECT_EQ(error.kind, DecodeErrorKind::BAD_STRING);
    EXPECT_NE(error.reason.find("robot name"), std::string::npos) << error.reason;
}

TEST(WorldProtocol, TrailingBytesFail) {
    std::vector<uint8_t> frame = world::EncodeFrame(world::Bye{"done"});
    std::vector<uint8_t> payload(frame.begin() + world::FRAME_HEADER_SIZE, frame.end());
    payload.push_back(0);
    world::DecodeError error = DecodeFails(RawFrame(frame[4], payload));
    EXPECT_EQ(error.kind, DecodeErrorKind::TRAILING_BYTES);
    EXPECT_NE(error.reason.find("Bye"), std::string::npos) << error.reason;
}

// A TCP segment between robots carries its protocol in one byte after the payload; a UDP
// datagram has none, so its frames are what they were before TCP was carried.
TEST(WorldProtocol, ARadioPacketsProtocolTravelsOnlyWhenItIsTcp) {
    world::RadioPacket udp{7, 0x0a000101, 5400, 0x0a000102, 80, "data"};
    world::RadioPacket tcp = udp;
    tcp.protocol = world::RADIO_TCP;
    const std::vector<uint8_t> udp_frame = world::EncodeFrame(udp);
    const std::vector<uint8_t> tcp_frame = world::EncodeFrame(tcp);
    EXPECT_EQ(tcp_frame.size(), udp_frame.size() + 1);
    EXPECT_EQ(tcp_frame.back(), world::RADIO_TCP);
    Message decoded = DecodeOne(tcp_frame);
    ASSERT_TRUE(std::holds_alternative<world::RadioPacket>(decoded));
    EXPECT_EQ(std::get<world::RadioPacket>(decoded).protocol, world::RADIO_TCP);
    EXPECT_TRUE(decoded == Message{tcp});
    EXPECT_FALSE(Message{udp} == Message{tcp});
    // Any other byte there is no protocol the radio carries.
    std::vector<uint8_t> payload(udp_frame.begin() + world::FRAME_HEADER_SIZE, udp_frame.end());
    payload.push_back(world::RADIO_UDP);
    world::DecodeError error = DecodeFails(RawFrame(udp_frame[4], payload));
    EXPECT_EQ(error.kind, DecodeErrorKind::BAD_VALUE);
    EXPECT_NE(error.reason.find("protocol 17"), std::string::npos) << error.reason;
}

TEST(WorldProtocol, HelloOfAnotherVersionFails) {
    world::Hello hello;
    hello.protocol_version = world::PROTOCOL_VERSION + 1;
    hello.robot_name = "old";
    world::DecodeError error = DecodeFails(world::EncodeFrame(hello));
    EXPECT_EQ(error.kind, DecodeErrorKind::VERSION_MISMATCH);
    EXPECT_NE(error.reason.find(std::to_string(world::PROTOCOL_VERSION + 1)), std::string::npos)
        << error.reason;
}

TEST(WorldProtocol, BadTeamAndNonFiniteRealsFail) {
    world::Hello hello;
    hello.robot_name = "r";
    std::vector<uint8_t> frame = world::EncodeFrame(hello);
    // version (2), name length (2), "r" (1), then the team byte.
    frame[world::FRAME_HEADER_SIZE + 5] = 2;
    EXPECT_EQ(DecodeFails(frame).kind, DecodeErrorKind::BAD_VALUE);

    world::RobotTick tick;
    tick.dx = 1.0;
    frame = world::EncodeFrame(tick);
    double nan = std::numeric_limits<double>::quiet_NaN();
    std::memcpy(&frame[world::FRAME_HEADER_SIZE + 4], &nan, sizeof nan);
    world::DecodeError error = DecodeFails(frame);
    EXPECT_EQ(error.kind, DecodeErrorKind::BAD_VALUE);
    EXPECT_NE(error.reason.find("dx"), std::string::npos) << error.reason;
}

TEST(WorldProtocol, DecoderStaysFailedAfterAnError) {
    std::vector<uint8_t> bytes = RawFrame(99, {});
    world::AppendFrame(world::Bye{"late"}, bytes);
    world::Decoder decoder;
    decoder.Feed(bytes.data(), bytes.size());
    EXPECT_FALSE(decoder.Next().has_value());
    ASSERT_TRUE(decoder.Failed());
    decoder.Feed(bytes.data(), bytes.size());
    EXPECT_FALSE(decoder.Next().has_value());
    EXPECT_EQ(decoder.Error()->kind, DecodeErrorKind::UNKNOWN_TYPE);
}

TEST(WorldProtocol, EncodingOverLimitsThrows) {
    world::Hello hello;
    hello.robot_name.assign(world::MAX_NAME_LENGTH + 1, 'x');
    EXPECT_THROW(world::EncodeFrame(hello), std::length_error);
    world::WorldTick tick;
    tick.others.resize(3000);
    for (auto& other : tick.others) other.joints.resize(20);
    std::vector<uint8_t> out = {1, 2, 3};
    EXPECT_THROW(world::AppendFrame(tick, out), std::length_error);
    // What was there before stays; nothing half-written is left behind.
    EXPECT_EQ(out.size(), 3u);
}

TEST(WorldProtocol, CameraImageLayoutIsIdTickAndLengthPrefixedBytes) {
    std::vector<uint8_t> frame = world::EncodeFrame(world::CameraImage{0x0201, 7, "abc"});
    ASSERT_EQ(frame.size(), world::FRAME_HEADER_SIZE + 4 + 4 + 4 + 3);
    EXPECT_EQ(frame[4], static_cast<uint8_t>(world::MessageType::CAMERA_IMAGE));
    EXPECT_EQ(frame[5], 0x01);
    EXPECT_EQ(frame[6], 0x02);
    EXPECT_EQ(frame[9], 7);
    EXPECT_EQ(frame[13], 3);
    EXPECT_EQ(frame[14], 0);
    EXPECT_EQ(frame[17], 'a');
    EXPECT_EQ(frame.back(), 'c');
    EXPECT_STREQ(world::TypeName(frame[4]), "CameraImage");
    EXPECT_STREQ(world::TypeName(static_cast<uint8_t>(world::MessageType::CAMERA_REQUEST)),
                 "CameraRequest");
}

TEST(WorldProtocol, CameraImageAloneMayExceedTheFrameLimit) {
    world::CameraImage image;
    image.request_id = 5;
    image.tick = 1000;
    image.png.assign(200 * 1024, '\0');
    for (size_t i = 0; i < image.png.size(); ++i) image.png[i] = static_cast<char>(i * 31);
    std::vector<uint8_t> frame = world::EncodeFrame(image);
    EXPECT_GT(frame.size(), world::FRAME_HEADER_SIZE + world::MAX_PAYLOAD_SIZE);
    Message decoded = DecodeOne(frame);
    EXPECT_TRUE(decoded == Message{image});

    EXPECT_EQ(world::MaxPayloadSize(static_cast<uint8_t>(world::MessageType::CAMERA_IMAGE)),
              world::MAX_CAMERA_PAYLOAD_SIZE);
    for (world::MessageType type : {world::MessageType::CAMERA_REQUEST,
                                    world::MessageType::WORLD_TICK, world::MessageType::HELLO}) {
        EXPECT_EQ(world::MaxPayloadSize(static_cast<uint8_t>(type)), world::MAX_PAYLOAD_SIZE);
    }
    // Any other type of that size is refused from its header.
    std::vector<uint8_t> header(frame.begin(), frame.begin() + world::FRAME_HEADER_SIZE);
    header[4] = static_cast<uint8_t>(world::MessageType::CAMERA_REQUEST);
    EXPECT_EQ(DecodeFails(header).kind, DecodeErrorKind::OVERSIZED);
}

TEST(WorldProtocol, CameraImageOverItsOwnLimitFails) {
    // 1 MiB + 1 bytes announced: refused from the header alone.
    std::vector<uint8_t> header = {0x01, 0x00, 0x10, 0x00,
                                   static_cast<uint8_t>(world::MessageType::CAMERA_IMAGE)};
    world::DecodeError error = DecodeFails(header);
    EXPECT_EQ(error.kind, DecodeErrorKind::OVERSIZED);
    EXPECT_NE(error.reason.find("CameraImage"), std::string::npos) << error.reason;
    EXPECT_NE(error.reason.find("1048577"), std::string::npos) << error.reason;

    // A decoder given a smaller camera limit keeps to it.
    std::vector<uint8_t> frame =
        world::EncodeFrame(world::CameraImage{1, 2, std::string(500, 'x')});
    world::Decoder small(world::MAX_PAYLOAD_SIZE, 100);
    small.Feed(frame.data(), frame.size());
    EXPECT_FALSE(small.Next().has_value());
    ASSERT_TRUE(small.Failed());
    EXPECT_EQ(small.Error()->kind, DecodeErrorKind::OVERSIZED);

    world::CameraImage huge;
    huge.png.assign(world::MAX_CAMERA_PAYLOAD_SIZE, 'x');
    EXPECT_THROW(world::EncodeFrame(huge), std::length_error);
}

TEST(WorldProtocol, CameraImageLengthPastThePayloadIsTruncated) {
    // Request id, tick, then a blob that claims 1000 bytes and holds 2.
    world::DecodeError error =
        DecodeFails(RawFrame(static_cast<uint8_t>(world::MessageType::CAMERA_IMAGE),
                             {1, 0, 0, 0, 2, 0, 0, 0, 0xE8, 0x03, 0, 0, 'a', 'b'}));
    EXPECT_EQ(error.kind, DecodeErrorKind::TRUNCATED);
    EXPECT_NE(error.reason.find("png"), std::string::npos) << error.reason;
}

}  // namespace

// The quantum a Welcome carries is 1 to MAX_QUANTUM: a world's garbled 0 (a robot that never
// waits) or 2^32 - 1 (one that runs blind for a year) is refused, naming the field; our own
// encoder refuses to write one.
TEST(WorldProtocol, AWelcomesQuantumOutsideItsRangeFails) {
    world::Welcome welcome;
    welcome.quantum = world::MAX_QUANTUM;
    const std::vector<uint8_t> frame = world::EncodeFrame(welcome);
    EXPECT_EQ(std::get<world::Welcome>(DecodeOne(frame)).quantum, world::MAX_QUANTUM);
    for (uint32_t bad : {0u, world::MAX_QUANTUM + 1, 0xFFFFFFFFu}) {
        std::vector<uint8_t> garbled = frame;
        for (int i = 0; i < 4; ++i) garbled[17 + i] = static_cast<uint8_t>(bad >> (8 * i));
        const world::DecodeError error = DecodeFails(garbled);
        EXPECT_EQ(error.kind, DecodeErrorKind::BAD_VALUE) << bad;
        EXPECT_NE(error.reason.find("Welcome: quantum is " + std::to_string(bad)),
                  std::string::npos)
            << error.reason;
        welcome.quantum = bad;
        EXPECT_THROW(world::EncodeFrame(welcome), std::length_error) << bad;
    }
    // A Welcome in version 2's layout (no quantum) is refused, not read askew: the pose's
    // first bytes (0.0) make a quantum of 0, and the payload ends 4 bytes early.
    std::vector<uint8_t> payload(frame.begin() + world::FRAME_HEADER_SIZE, frame.end());
    payload.erase(payload.begin() + 12, payload.begin() + 16);
    EXPECT_EQ(DecodeFails(RawFrame(frame[4], payload)).kind, DecodeErrorKind::BAD_VALUE);
}

namespace {

// A CpuReport's frame with one byte of its payload replaced.
std::vector<uint8_t> CpuReportWithByte(size_t at, uint8_t value) {
    std::vector<uint8_t> frame = world::EncodeFrame(SampleCpuReport());
    frame[world::FRAME_HEADER_SIZE + at] = value;
    return frame;
}

}  // namespace

TEST(WorldProtocol, ACpuReportLaysOutTickModelFactorTimeAndLastFirst) {
    std::vector<uint8_t> frame = world::EncodeFrame(SampleCpuReport());
    ASSERT_EQ(frame[4], static_cast<uint8_t>(world::MessageType::CPU_REPORT));
    EXPECT_STREQ(world::TypeName(frame[4]), "CpuReport");
    const uint8_t* p = frame.data() + world::FRAME_HEADER_SIZE;
    EXPECT_EQ(p[0] | p[1] << 8, 249);  // tick
    EXPECT_EQ(p[4] | p[5] << 8, 6);    // the model's length, then "ers210"
    EXPECT_EQ(std::string(reinterpret_cast<const char*>(p + 6), 6), "ers210");
    EXPECT_EQ(p[12 + 8 + 8], 0);      // last (no), after factor and time
    EXPECT_EQ(p[12 + 8 + 8 + 1], 2);  // two objects
}

TEST(WorldProtocol, ACpuReportsBadValuesFail) {
    // The factor is the real after tick (4), the model (2 + 6): its top byte 0x80 makes it
    // negative.
    world::DecodeError error = DecodeFails(CpuReportWithByte(12 + 7, 0xC0));
    EXPECT_EQ(error.kind, DecodeErrorKind::BAD_VALUE);
    EXPECT_NE(error.reason.find("factor"), std::string::npos) << error.reason;
    error = DecodeFails(CpuReportWithByte(12 + 8 + 8, 2));  // last is 0 or 1
    EXPECT_EQ(error.kind, DecodeErrorKind::BAD_VALUE);
    EXPECT_NE(error.reason.find("last"), std::string::npos) << error.reason;
    // More objects than a report may list, announced in a payload that holds them.
    world::CpuReport many = SampleCpuReport();
    many.objects.assign(world::MAX_CPU_REPORT_OBJECTS, world::CpuObjectLine{});
    std::vector<uint8_t> frame = world::EncodeFrame(many);
    const size_t count_at = world::FRAME_HEADER_SIZE + 12 + 8 + 8 + 1;
    frame[count_at] = static_cast<uint8_t>((world::MAX_CPU_REPORT_OBJECTS + 1) & 0xFF);
    frame[count_at + 1] = static_cast<uint8_t>((world::MAX_CPU_REPORT_OBJECTS + 1) >> 8);
    frame.insert(frame.end(), 2 + 8 * 8, 0);
    const uint32_t length = static_cast<uint32_t>(frame.size() - world::FRAME_HEADER_SIZE);
    for (int i = 0; i < 4; ++i) frame[i] = static_cast<uint8_t>(length >> (8 * i));
    error = DecodeFails(frame);
    EXPECT_EQ(error.kind, DecodeErrorKind::BAD_VALUE);
    EXPECT_NE(error.reason.find("objects"), std::string::npos) << error.reason;
    // And the encoder refuses what the decoder would.
    many.objects.push_back({});
    EXPECT_THROW(world::EncodeFrame(many), std::length_error);
    world::CpuReport zero = SampleCpuReport();
    zero.factor = 0.0;
    EXPECT_THROW(world::EncodeFrame(zero), std::length_error);
}
