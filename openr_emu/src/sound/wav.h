// RIFF WAVE files of linear PCM, for the virtual robot's speaker (what it
// played, written as it plays) and microphone (what it hears, read at boot).
//
// Only the plain PCM layout is handled: a "fmt " chunk of format 1 and a
// "data" chunk; other chunks are skipped. Samples are little-endian as in the
// file; 8-bit samples are unsigned (offset binary), as WAVE defines them.
#pragma once

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace openr {
namespace sound {

struct WavFormat {
    std::uint16_t channels = 1;
    std::uint32_t rate = 8000;  // samples per second per channel
    std::uint16_t bits = 8;     // per sample of one channel

    std::uint32_t BytesPerFrame() const { return channels * (bits / 8u); }
    bool operator==(const WavFormat& o) const {
        return channels == o.channels && rate == o.rate && bits == o.bits;
    }
    bool operator!=(const WavFormat& o) const { return !(*this == o); }
};

// "8000 Hz 8-bit mono", for messages.
std::string FormatText(const WavFormat& format);

struct WavData {
    WavFormat format;
    std::vector<std::uint8_t> samples;  // the data chunk, as in the file
};

// Parses a whole file's bytes; false with *error set ("not a RIFF file",
// "no data chunk", ...) when they are not PCM WAVE. A data chunk that runs
// past the end of the file is cut to what is there.
bool ParseWav(const std::vector<std::uint8_t>& bytes, WavData* out, std::string* error);

// Reads and parses path; *error starts with the path.
bool ReadWav(const std::string& path, WavData* out, std::string* error);

// The 44-byte header of a PCM WAVE file holding data_bytes of samples.
std::vector<std::uint8_t> WavHeader(const WavFormat& format, std::uint32_t data_bytes);

// Writes a WAVE file as samples arrive. The header's sizes are brought up to
// date after every Append, so the file is whole at any moment, even if the
// process ends without closing it.
class WavWriter {
public:
    // Creates (truncates) path; false if it cannot be written.
    bool Open(const std::string& path, const WavFormat& format);
    bool IsOpen() const { return m_out != nullptr; }
    const WavFormat& Format() const { return m_format; }
    // Appends samples in the file's own encoding; false on a write error.
    bool Append(const std::uint8_t* data, std::size_t size);
    std::uint32_t DataBytes() const { return m_data_bytes; }
    void Close();

private:
    std::unique_ptr<std::ofstream> m_out;
    WavFormat m_format;
    std::uint32_t m_data_bytes = 0;
};

}  // namespace sound
}  // namespace openr
