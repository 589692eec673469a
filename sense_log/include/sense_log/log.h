// A log of a robot's senses (docs/record.md): one file of chunks, each a
// fixed 40-byte header and a payload compressed with zstd, then an index of
// every chunk and a fixed footer that points at it, so a reader can seek to
// any chunk without reading the ones before.
//
// The library knows chunks (a kind, a time stamp, bytes) and nothing of what
// they hold: aibo-robot writes the OPEN-R vectors into them, the Python reader
// (tools/read_record.py) and the replay read them back. No OpenGL, no OPEN-R.
//
// Bad files are bad input: Reader::Open checks the whole file (header, every
// chunk's header and checksum, the index, the footer) and says at which byte
// offset it found what, and what it expected there.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace sense_log {

// The chunks' kinds (the header's kind field).
enum Kind : std::uint16_t {
    KIND_META = 1,      // JSON text: what made the log, its duration, what it holds
    KIND_SENSOR = 2,    // one OSensorFrameVectorData, the bytes the observers got
    KIND_IMAGE = 3,     // one OFbkImageVectorData, the bytes the observers got
    KIND_COMMANDS = 4,  // the effector's outputs since the last such chunk (CommandRecord[])
    KIND_TRUTH = 5,     // the true pose and ball (TruthRecord)
    KIND_INDEX = 6,     // the index (IndexEntry[]), stored uncompressed
    KIND_END = 7,       // empty; its time is the end of the run
};
const char* KindName(std::uint16_t kind);

constexpr char FILE_MAGIC[8] = {'A', 'I', 'B', 'O', 'S', 'L', 'O', 'G'};
constexpr char FOOTER_MAGIC[8] = {'A', 'I', 'B', 'O', 'S', 'I', 'D', 'X'};
constexpr std::uint32_t CHUNK_MAGIC = 0x4b4e4843;  // "CHNK" little-endian
constexpr std::uint32_t FORMAT_VERSION = 1;
constexpr std::size_t FILE_HEADER_BYTES = 16;
constexpr std::size_t CHUNK_HEADER_BYTES = 40;
constexpr std::size_t INDEX_ENTRY_BYTES = 24;
constexpr std::size_t FOOTER_BYTES = 24;
// No payload is larger: a corrupt size field is found before it allocates.
constexpr std::uint32_t MAX_PAYLOAD_BYTES = 64u << 20;

enum Codec : std::uint16_t { CODEC_STORED = 0, CODEC_ZSTD = 1 };

// One effector output, as KIND_COMMANDS holds them (24 bytes each).
struct CommandRecord {
    std::int64_t at_us = 0;
    std::uint32_t primitive = 0;  // the OPrimitiveID
    std::uint32_t kind = 0;       // 0 joint (µrad), 1 ear (ojoint3_STATE*), 2 LED (oledON/OFF)
    std::int32_t value = 0;
};
// The true state of the field (56 bytes): this robot's pose and the ball.
struct TruthRecord {
    std::int64_t at_us = 0;
    double x_mm = 0, y_mm = 0, heading_rad = 0;
    bool has_ball = false;
    double ball_x_mm = 0, ball_y_mm = 0;
};
constexpr std::size_t COMMAND_RECORD_BYTES = 24;
constexpr std::size_t TRUTH_RECORD_BYTES = 56;
std::string EncodeCommands(const std::vector<CommandRecord>& records);
// False (and what was wrong) if the payload is not a whole number of records.
bool DecodeCommands(const std::string& payload, std::vector<CommandRecord>* out,
                    std::string* error);
std::string EncodeTruth(const TruthRecord& record);
bool DecodeTruth(const std::string& payload, TruthRecord* out, std::string* error);

// Where a chunk is, from the index.
struct IndexEntry {
    std::uint64_t offset = 0;  // of its header, from the start of the file
    std::int64_t time_us = 0;
    std::uint16_t kind = 0;
    std::uint32_t raw_size = 0;
};

// The CRC-32 of zlib and Python's zlib.crc32 (polynomial 0xEDB88320).
std::uint32_t Crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

class Writer {
public:
    Writer() = default;
    ~Writer();
    Writer(const Writer&) = delete;
    Writer& operator=(const Writer&) = delete;

    // Creates path and writes the file header; false with the reason if it cannot.
    bool Open(const std::string& path, std::string* error);
    // Appends one chunk, zstd-compressed at `level` (1 is fast and enough for
    // the camera's noisy images). False once a write failed.
    bool Append(std::uint16_t kind, std::int64_t time_us, const void* data, std::size_t size);
    bool Append(std::uint16_t kind, std::int64_t time_us, const std::string& data) {
        return Append(kind, time_us, data.data(), data.size());
    }
    // Writes the index and the footer and closes the file.
    bool Close(std::string* error);
    bool IsOpen() const { return m_file != nullptr; }
    std::size_t Chunks() const { return m_index.size(); }
    void SetLevel(int level) { m_level = level; }

private:
    bool WriteChunk(std::uint16_t kind, std::uint16_t codec, std::int64_t time_us,
                    std::uint32_t raw_size, const void* stored, std::size_t stored_size);

    std::FILE* m_file = nullptr;
    std::string m_path;
    std::uint64_t m_offset = 0;
    std::vector<IndexEntry> m_index;
    std::vector<char> m_buffer;
    int m_level = 1;
    bool m_failed = false;
};

class Reader {
public:
    Reader() = default;
    ~Reader();
    Reader(const Reader&) = delete;
    Reader& operator=(const Reader&) = delete;

    // Opens and checks the whole file. On a bad one: false, and `error` says
    // "byte N: expected ..., found ...".
    bool Open(const std::string& path, std::string* error);
    const std::vector<IndexEntry>& Index() const { return m_index; }
    // The payload of chunk i of the index, decompressed. False with a message
    // naming its byte offset if it does not decompress to its size.
    bool Read(std::size_t i, std::string* payload, std::string* error);
    // The first chunk of a kind, or -1.
    long Find(std::uint16_t kind) const;
    std::uint64_t FileSize() const { return m_size; }

private:
    std::FILE* m_file = nullptr;
    std::uint64_t m_size = 0;
    std::vector<IndexEntry> m_index;
};

}  // namespace sense_log
