// The sense log's chunks on disk (log.h, docs/record.md).
#include "sense_log/log.h"

#include <zstd.h>

#include <array>
#include <cerrno>
#include <cstring>

namespace sense_log {

namespace {

void PutU16(char* at, std::uint16_t v) {
    for (int i = 0; i < 2; ++i) at[i] = static_cast<char>(v >> (8 * i));
}
void PutU32(char* at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) at[i] = static_cast<char>(v >> (8 * i));
}
void PutU64(char* at, std::uint64_t v) {
    for (int i = 0; i < 8; ++i) at[i] = static_cast<char>(v >> (8 * i));
}
std::uint16_t GetU16(const char* at) {
    return static_cast<std::uint16_t>(static_cast<unsigned char>(at[0]) |
                                      static_cast<unsigned char>(at[1]) << 8);
}
std::uint32_t GetU32(const char* at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(at[i]);
    return v;
}
std::uint64_t GetU64(const char* at) {
    std::uint64_t v = 0;
    for (int i = 7; i >= 0; --i) v = v << 8 | static_cast<unsigned char>(at[i]);
    return v;
}
void PutF64(char* at, double d) {
    std::uint64_t v;
    std::memcpy(&v, &d, sizeof v);
    PutU64(at, v);
}
double GetF64(const char* at) {
    std::uint64_t v = GetU64(at);
    double d;
    std::memcpy(&d, &v, sizeof d);
    return d;
}

std::string Hex(std::uint32_t v) {
    char text[16];
    std::snprintf(text, sizeof text, "%08x", v);
    return text;
}

// Bytes as they would be read: printable ASCII as is, the rest as \xNN.
std::string Shown(const char* data, std::size_t size) {
    std::string out;
    for (std::size_t i = 0; i < size; ++i) {
        unsigned char c = static_cast<unsigned char>(data[i]);
        if (c >= 32 && c < 127) {
            out += static_cast<char>(c);
        } else {
            char text[8];
            std::snprintf(text, sizeof text, "\\x%02x", c);
            out += text;
        }
    }
    return out;
}

std::string At(std::uint64_t offset) { return "byte " + std::to_string(offset) + ": "; }

struct ChunkHeader {
    std::uint32_t magic;
    std::uint16_t kind;
    std::uint16_t codec;
    std::int64_t time_us;
    std::uint32_t raw_size;
    std::uint32_t stored_size;
    std::uint32_t sequence;
    std::uint32_t payload_crc;
    std::uint32_t header_crc;
};

void EncodeHeader(const ChunkHeader& h, char* out) {
    std::memset(out, 0, CHUNK_HEADER_BYTES);
    PutU32(out + 0, h.magic);
    PutU16(out + 4, h.kind);
    PutU16(out + 6, h.codec);
    PutU64(out + 8, static_cast<std::uint64_t>(h.time_us));
    PutU32(out + 16, h.raw_size);
    PutU32(out + 20, h.stored_size);
    PutU32(out + 24, h.sequence);
    PutU32(out + 28, h.payload_crc);
    PutU32(out + 36, Crc32(out, 36));
}

ChunkHeader DecodeHeader(const char* in) {
    ChunkHeader h;
    h.magic = GetU32(in + 0);
    h.kind = GetU16(in + 4);
    h.codec = GetU16(in + 6);
    h.time_us = static_cast<std::int64_t>(GetU64(in + 8));
    h.raw_size = GetU32(in + 16);
    h.stored_size = GetU32(in + 20);
    h.sequence = GetU32(in + 24);
    h.payload_crc = GetU32(in + 28);
    h.header_crc = GetU32(in + 36);
    return h;
}

bool ReadAt(std::FILE* file, std::uint64_t offset, char* out, std::size_t size) {
    if (std::fseek(file, static_cast<long>(offset), SEEK_SET) != 0) return false;
    return std::fread(out, 1, size, file) == size;
}

}  // namespace

const char* KindName(std::uint16_t kind) {
    switch (kind) {
        case KIND_META:
            return "meta";
        case KIND_SENSOR:
            return "sensor";
        case KIND_IMAGE:
            return "image";
        case KIND_COMMANDS:
            return "commands";
        case KIND_TRUTH:
            return "truth";
        case KIND_INDEX:
            return "index";
        case KIND_END:
            return "end";
        default:
            return "unknown";
    }
}

std::uint32_t Crc32(const void* data, std::size_t size, std::uint32_t crc) {
    static const std::array<std::uint32_t, 256> TABLE = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t n = 0; n < 256; ++n) {
            std::uint32_t c = n;
            for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            t[n] = c;
        }
        return t;
    }();
    const auto* p = static_cast<const unsigned char*>(data);
    crc = ~crc;
    for (std::size_t i = 0; i < size; ++i) crc = TABLE[(crc ^ p[i]) & 0xff] ^ (crc >> 8);
    return ~crc;
}

std::string EncodeCommands(const std::vector<CommandRecord>& records) {
    std::string out(records.size() * COMMAND_RECORD_BYTES, '\0');
    for (std::size_t i = 0; i < records.size(); ++i) {
        char* at = &out[i * COMMAND_RECORD_BYTES];
        PutU64(at, static_cast<std::uint64_t>(records[i].at_us));
        PutU32(at + 8, records[i].primitive);
        PutU32(at + 12, records[i].kind);
        PutU32(at + 16, static_cast<std::uint32_t>(records[i].value));
    }
    return out;
}

bool DecodeCommands(const std::string& payload, std::vector<CommandRecord>* out,
                    std::string* error) {
    if (payload.size() % COMMAND_RECORD_BYTES != 0) {
        *error = "expected a whole number of " + std::to_string(COMMAND_RECORD_BYTES) +
                 "-byte command records, found " + std::to_string(payload.size()) + " bytes";
        return false;
    }
    for (std::size_t i = 0; i < payload.size(); i += COMMAND_RECORD_BYTES) {
        const char* at = payload.data() + i;
        CommandRecord r;
        r.at_us = static_cast<std::int64_t>(GetU64(at));
        r.primitive = GetU32(at + 8);
        r.kind = GetU32(at + 12);
        r.value = static_cast<std::int32_t>(GetU32(at + 16));
        out->push_back(r);
    }
    return true;
}

std::string EncodeTruth(const TruthRecord& r) {
    std::string out(TRUTH_RECORD_BYTES, '\0');
    char* at = &out[0];
    PutU64(at, static_cast<std::uint64_t>(r.at_us));
    PutF64(at + 8, r.x_mm);
    PutF64(at + 16, r.y_mm);
    PutF64(at + 24, r.heading_rad);
    PutU32(at + 32, r.has_ball ? 1 : 0);
    PutF64(at + 40, r.ball_x_mm);
    PutF64(at + 48, r.ball_y_mm);
    return out;
}

bool DecodeTruth(const std::string& payload, TruthRecord* out, std::string* error) {
    if (payload.size() != TRUTH_RECORD_BYTES) {
        *error = "expected a " + std::to_string(TRUTH_RECORD_BYTES) + "-byte truth record, found " +
                 std::to_string(payload.size()) + " bytes";
        return false;
    }
    const char* at = payload.data();
    out->at_us = static_cast<std::int64_t>(GetU64(at));
    out->x_mm = GetF64(at + 8);
    out->y_mm = GetF64(at + 16);
    out->heading_rad = GetF64(at + 24);
    out->has_ball = GetU32(at + 32) != 0;
    out->ball_x_mm = GetF64(at + 40);
    out->ball_y_mm = GetF64(at + 48);
    return true;
}

Writer::~Writer() {
    if (m_file != nullptr) {
        std::string ignored;
        Close(&ignored);
    }
}

bool Writer::Open(const std::string& path, std::string* error) {
    m_path = path;
    m_file = std::fopen(path.c_str(), "wb");
    if (m_file == nullptr) {
        *error = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    char header[FILE_HEADER_BYTES] = {};
    std::memcpy(header, FILE_MAGIC, 8);
    PutU32(header + 8, FORMAT_VERSION);
    PutU32(header + 12, static_cast<std::uint32_t>(FILE_HEADER_BYTES));
    if (std::fwrite(header, 1, sizeof header, m_file) != sizeof header) m_failed = true;
    m_offset = FILE_HEADER_BYTES;
    return !m_failed;
}

bool Writer::WriteChunk(std::uint16_t kind, std::uint16_t codec, std::int64_t time_us,
                        std::uint32_t raw_size, const void* stored, std::size_t stored_size) {
    ChunkHeader h{};
    h.magic = CHUNK_MAGIC;
    h.kind = kind;
    h.codec = codec;
    h.time_us = time_us;
    h.raw_size = raw_size;
    h.stored_size = static_cast<std::uint32_t>(stored_size);
    h.sequence = static_cast<std::uint32_t>(m_index.size());
    h.payload_crc = Crc32(stored, stored_size);
    char header[CHUNK_HEADER_BYTES];
    EncodeHeader(h, header);
    if (std::fwrite(header, 1, sizeof header, m_file) != sizeof header ||
        (stored_size > 0 && std::fwrite(stored, 1, stored_size, m_file) != stored_size)) {
        m_failed = true;
        return false;
    }
    m_index.push_back(IndexEntry{m_offset, time_us, kind, raw_size});
    m_offset += CHUNK_HEADER_BYTES + stored_size;
    return true;
}

bool Writer::Append(std::uint16_t kind, std::int64_t time_us, const void* data, std::size_t size) {
    if (m_file == nullptr || m_failed || size > MAX_PAYLOAD_BYTES) return false;
    m_buffer.resize(ZSTD_compressBound(size));
    std::size_t n = ZSTD_compress(m_buffer.data(), m_buffer.size(), data, size, m_level);
    if (ZSTD_isError(n)) {
        m_failed = true;
        return false;
    }
    return WriteChunk(kind, CODEC_ZSTD, time_us, static_cast<std::uint32_t>(size), m_buffer.data(),
                      n);
}

bool Writer::Close(std::string* error) {
    if (m_file == nullptr) return false;
    std::string index(m_index.size() * INDEX_ENTRY_BYTES, '\0');
    for (std::size_t i = 0; i < m_index.size(); ++i) {
        char* at = &index[i * INDEX_ENTRY_BYTES];
        PutU64(at, m_index[i].offset);
        PutU64(at + 8, static_cast<std::uint64_t>(m_index[i].time_us));
        PutU16(at + 16, m_index[i].kind);
        PutU32(at + 20, m_index[i].raw_size);
    }
    const std::uint64_t index_offset = m_offset;
    const std::int64_t last = m_index.empty() ? 0 : m_index.back().time_us;
    bool ok = !m_failed &&
              WriteChunk(KIND_INDEX, CODEC_STORED, last, static_cast<std::uint32_t>(index.size()),
                         index.data(), index.size());
    char footer[FOOTER_BYTES] = {};
    std::memcpy(footer, FOOTER_MAGIC, 8);
    PutU64(footer + 8, index_offset);
    PutU32(footer + 16, Crc32(footer, 16));
    ok = ok && std::fwrite(footer, 1, sizeof footer, m_file) == sizeof footer;
    ok = std::fclose(m_file) == 0 && ok;
    m_file = nullptr;
    if (!ok) *error = "cannot write " + m_path + ": " + std::strerror(errno);
    return ok;
}

Reader::~Reader() {
    if (m_file != nullptr) std::fclose(m_file);
}

bool Reader::Open(const std::string& path, std::string* error) {
    m_file = std::fopen(path.c_str(), "rb");
    if (m_file == nullptr) {
        *error = "cannot read " + path + ": " + std::strerror(errno);
        return false;
    }
    std::fseek(m_file, 0, SEEK_END);
    m_size = static_cast<std::uint64_t>(std::ftell(m_file));
    auto fail = [&](const std::string& text) {
        *error = path + ": " + text;
        return false;
    };
    char header[FILE_HEADER_BYTES];
    if (m_size < FILE_HEADER_BYTES || !ReadAt(m_file, 0, header, sizeof header)) {
        return fail(At(0) + "expected the " + std::to_string(FILE_HEADER_BYTES) +
                    "-byte header of a sense log, the file has " + std::to_string(m_size) +
                    " bytes");
    }
    if (std::memcmp(header, FILE_MAGIC, 8) != 0) {
        return fail(At(0) + "expected the magic \"AIBOSLOG\" of a sense log, found \"" +
                    Shown(header, 8) + "\": not a sense log");
    }
    if (GetU32(header + 8) != FORMAT_VERSION) {
        return fail(At(8) + "expected format version " + std::to_string(FORMAT_VERSION) +
                    ", found " + std::to_string(GetU32(header + 8)));
    }
    // Every chunk in turn: the index must list exactly these.
    std::vector<IndexEntry> walked;
    std::uint64_t offset = GetU32(header + 12);
    if (offset != FILE_HEADER_BYTES) {
        return fail(At(12) + "expected a header size of 16, found " + std::to_string(offset));
    }
    std::string payload;
    for (;;) {
        if (offset == m_size) {
            return fail(At(offset) +
                        "expected a chunk header or the index, the file ends here: truncated "
                        "(the index and footer at its end are missing)");
        }
        if (m_size - offset < CHUNK_HEADER_BYTES) {
            return fail(At(offset) + "expected a " + std::to_string(CHUNK_HEADER_BYTES) +
                        "-byte chunk header, only " + std::to_string(m_size - offset) +
                        " bytes are left: truncated");
        }
        char raw[CHUNK_HEADER_BYTES];
        ReadAt(m_file, offset, raw, sizeof raw);
        const ChunkHeader h = DecodeHeader(raw);
        if (h.magic != CHUNK_MAGIC) {
            return fail(At(offset) + "expected a chunk header (magic \"CHNK\"), found \"" +
                        Shown(raw, 4) + "\": corrupt");
        }
        if (Crc32(raw, 36) != h.header_crc) {
            return fail(At(offset) + "chunk header's checksum: expected " + Hex(h.header_crc) +
                        ", the header gives " + Hex(Crc32(raw, 36)) + ": corrupt");
        }
        if (h.sequence != walked.size()) {
            return fail(At(offset + 24) + "expected chunk number " + std::to_string(walked.size()) +
                        ", found " + std::to_string(h.sequence) +
                        ": a chunk is missing or repeated");
        }
        if (h.stored_size > MAX_PAYLOAD_BYTES || h.raw_size > MAX_PAYLOAD_BYTES ||
            (h.codec != CODEC_STORED && h.codec != CODEC_ZSTD) ||
            (h.codec == CODEC_STORED && h.stored_size != h.raw_size)) {
            return fail(At(offset) + "chunk header: expected a codec 0 or 1 and sizes up to " +
                        std::to_string(MAX_PAYLOAD_BYTES) + ", found codec " +
                        std::to_string(h.codec) + ", " + std::to_string(h.stored_size) + " bytes");
        }
        const std::uint64_t data_at = offset + CHUNK_HEADER_BYTES;
        if (m_size - data_at < h.stored_size) {
            return fail(At(data_at) + "expected the " + std::to_string(h.stored_size) +
                        " bytes of the " + KindName(h.kind) + " chunk at byte " +
                        std::to_string(offset) + ", only " + std::to_string(m_size - data_at) +
                        " are left: truncated");
        }
        payload.resize(h.stored_size);
        if (h.stored_size > 0) ReadAt(m_file, data_at, &payload[0], h.stored_size);
        if (Crc32(payload.data(), payload.size()) != h.payload_crc) {
            return fail(At(data_at) + "the " + KindName(h.kind) + " chunk at byte " +
                        std::to_string(offset) + ": payload checksum expected " +
                        Hex(h.payload_crc) + ", found " +
                        Hex(Crc32(payload.data(), payload.size())) + ": corrupt");
        }
        if (h.kind != KIND_INDEX) {
            walked.push_back(IndexEntry{offset, h.time_us, h.kind, h.raw_size});
            offset = data_at + h.stored_size;
            continue;
        }
        // The index, then the footer, and nothing after it.
        const std::uint64_t footer_at = data_at + h.stored_size;
        if (m_size - footer_at != FOOTER_BYTES) {
            return fail(At(footer_at) + "expected the " + std::to_string(FOOTER_BYTES) +
                        "-byte footer and the end of the file, found " +
                        std::to_string(m_size - footer_at) + " bytes");
        }
        char footer[FOOTER_BYTES];
        ReadAt(m_file, footer_at, footer, sizeof footer);
        if (std::memcmp(footer, FOOTER_MAGIC, 8) != 0 || Crc32(footer, 16) != GetU32(footer + 16) ||
            GetU64(footer + 8) != offset) {
            return fail(At(footer_at) +
                        "expected the footer (magic \"AIBOSIDX\", the index at byte " +
                        std::to_string(offset) + "), found \"" + Shown(footer, 8) + "\": corrupt");
        }
        if (payload.size() != walked.size() * INDEX_ENTRY_BYTES) {
            return fail(At(data_at) + "expected an index of " + std::to_string(walked.size()) +
                        " chunks, found one of " +
                        std::to_string(payload.size() / INDEX_ENTRY_BYTES));
        }
        for (std::size_t i = 0; i < walked.size(); ++i) {
            const char* at = payload.data() + i * INDEX_ENTRY_BYTES;
            if (GetU64(at) != walked[i].offset || GetU16(at + 16) != walked[i].kind ||
                static_cast<std::int64_t>(GetU64(at + 8)) != walked[i].time_us) {
                return fail(At(data_at + i * INDEX_ENTRY_BYTES) + "index entry " +
                            std::to_string(i) + ": expected the chunk at byte " +
                            std::to_string(walked[i].offset) + ", found byte " +
                            std::to_string(GetU64(at)));
            }
        }
        m_index = std::move(walked);
        return true;
    }
}

bool Reader::Read(std::size_t i, std::string* payload, std::string* error) {
    if (i >= m_index.size()) return false;
    const IndexEntry& e = m_index[i];
    char raw[CHUNK_HEADER_BYTES];
    ReadAt(m_file, e.offset, raw, sizeof raw);
    const ChunkHeader h = DecodeHeader(raw);
    std::string stored(h.stored_size, '\0');
    if (h.stored_size > 0) ReadAt(m_file, e.offset + CHUNK_HEADER_BYTES, &stored[0], h.stored_size);
    if (h.codec == CODEC_STORED) {
        *payload = std::move(stored);
        return true;
    }
    payload->resize(h.raw_size);
    std::size_t n = ZSTD_decompress(payload->empty() ? nullptr : &(*payload)[0], h.raw_size,
                                    stored.data(), stored.size());
    if (ZSTD_isError(n) || n != h.raw_size) {
        *error =
            At(e.offset + CHUNK_HEADER_BYTES) + "the " + KindName(h.kind) +
            " chunk: expected zstd data of " + std::to_string(h.raw_size) + " bytes, " +
            (ZSTD_isError(n) ? std::string(ZSTD_getErrorName(n)) : "found " + std::to_string(n));
        return false;
    }
    return true;
}

long Reader::Find(std::uint16_t kind) const {
    for (std::size_t i = 0; i < m_index.size(); ++i) {
        if (m_index[i].kind == kind) return static_cast<long>(i);
    }
    return -1;
}

}  // namespace sense_log
