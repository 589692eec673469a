// RIFF WAVE reading and writing (wav.h).
#include "sound/wav.h"

#include <cstring>
#include <iterator>

namespace openr {
namespace sound {

namespace {

const std::uint16_t WAVE_FORMAT_PCM = 1;
const std::size_t HEADER_BYTES = 44;

std::uint32_t Le32(const std::uint8_t* p) {
    return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
           static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

std::uint16_t Le16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | p[1] << 8); }

void Put32(std::vector<std::uint8_t>* out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out->push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void Put16(std::vector<std::uint8_t>* out, std::uint16_t v) {
    out->push_back(static_cast<std::uint8_t>(v));
    out->push_back(static_cast<std::uint8_t>(v >> 8));
}

}  // namespace

std::string FormatText(const WavFormat& format) {
    std::string channels = format.channels == 1   ? "mono"
                           : format.channels == 2 ? "stereo"
                                                  : std::to_string(format.channels) + " channels";
    return std::to_string(format.rate) + " Hz " + std::to_string(format.bits) + "-bit " + channels;
}

bool ParseWav(const std::vector<std::uint8_t>& bytes, WavData* out, std::string* error) {
    if (bytes.size() < 12 || std::memcmp(bytes.data(), "RIFF", 4) != 0) {
        *error = "not a RIFF file";
        return false;
    }
    if (std::memcmp(bytes.data() + 8, "WAVE", 4) != 0) {
        *error = "a RIFF file, but not WAVE";
        return false;
    }
    bool have_format = false;
    std::size_t at = 12;
    while (at + 8 <= bytes.size()) {
        const std::uint8_t* chunk = bytes.data() + at;
        const std::uint32_t size = Le32(chunk + 4);
        const std::size_t body = at + 8;
        const std::size_t left = bytes.size() - body;
        if (std::memcmp(chunk, "fmt ", 4) == 0) {
            if (size < 16 || left < 16) {
                *error = "a fmt chunk shorter than 16 bytes";
                return false;
            }
            const std::uint16_t tag = Le16(chunk + 8);
            if (tag != WAVE_FORMAT_PCM) {
                *error = "format tag " + std::to_string(tag) + ", not linear PCM (1)";
                return false;
            }
            out->format.channels = Le16(chunk + 10);
            out->format.rate = Le32(chunk + 12);
            out->format.bits = Le16(chunk + 22);
            if (out->format.channels == 0 || out->format.rate == 0 ||
                (out->format.bits != 8 && out->format.bits != 16)) {
                *error = "unusable format " + FormatText(out->format);
                return false;
            }
            have_format = true;
        } else if (std::memcmp(chunk, "data", 4) == 0) {
            if (!have_format) {
                *error = "a data chunk before any fmt chunk";
                return false;
            }
            const std::size_t n = size < left ? size : left;
            const std::size_t whole = n - n % out->format.BytesPerFrame();
            out->samples.assign(bytes.begin() + static_cast<std::ptrdiff_t>(body),
                                bytes.begin() + static_cast<std::ptrdiff_t>(body + whole));
            return true;
        }
        // Chunks are padded to an even length.
        at = body + size + (size & 1u);
    }
    *error = have_format ? "no data chunk" : "no fmt chunk";
    return false;
}

bool ReadWav(const std::string& path, WavData* out, std::string* error) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        *error = path + ": cannot open";
        return false;
    }
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                    std::istreambuf_iterator<char>());
    std::string why;
    if (!ParseWav(bytes, out, &why)) {
        *error = path + ": " + why;
        return false;
    }
    return true;
}

std::vector<std::uint8_t> WavHeader(const WavFormat& format, std::uint32_t data_bytes) {
    std::vector<std::uint8_t> h;
    h.reserve(HEADER_BYTES);
    const char* riff = "RIFF";
    h.insert(h.end(), riff, riff + 4);
    Put32(&h, 36 + data_bytes);
    const char* wave_fmt = "WAVEfmt ";
    h.insert(h.end(), wave_fmt, wave_fmt + 8);
    Put32(&h, 16);
    Put16(&h, WAVE_FORMAT_PCM);
    Put16(&h, format.channels);
    Put32(&h, format.rate);
    Put32(&h, format.rate * format.BytesPerFrame());
    Put16(&h, static_cast<std::uint16_t>(format.BytesPerFrame()));
    Put16(&h, format.bits);
    const char* data = "data";
    h.insert(h.end(), data, data + 4);
    Put32(&h, data_bytes);
    return h;
}

bool WavWriter::Open(const std::string& path, const WavFormat& format) {
    Close();
    auto out = std::make_unique<std::ofstream>(path, std::ios::binary | std::ios::trunc);
    if (!*out) return false;
    m_format = format;
    m_data_bytes = 0;
    std::vector<std::uint8_t> header = WavHeader(format, 0);
    out->write(reinterpret_cast<const char*>(header.data()),
               static_cast<std::streamsize>(header.size()));
    out->flush();
    if (!*out) return false;
    m_out = std::move(out);
    return true;
}

bool WavWriter::Append(const std::uint8_t* data, std::size_t size) {
    if (!m_out) return false;
    m_out->seekp(0, std::ios::end);
    m_out->write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    m_data_bytes += static_cast<std::uint32_t>(size);
    std::vector<std::uint8_t> header = WavHeader(m_format, m_data_bytes);
    m_out->seekp(0);
    m_out->write(reinterpret_cast<const char*>(header.data()),
                 static_cast<std::streamsize>(header.size()));
    m_out->flush();
    return static_cast<bool>(*m_out);
}

void WavWriter::Close() {
    if (m_out) m_out->close();
    m_out.reset();
}

}  // namespace sound
}  // namespace openr
