// --record and --replay of aibo-robot: the robot's senses written to a sense log
// (sense_log/, docs/record.md) as its objects received them, and fed back to the
// same objects in place of the virtual body's and the camera's.
//
// Recording: every sensor vector and image vector, byte for byte as the
// observers got them, the effector's outputs, and every 32 ms the true pose
// and ball. Replay: at each sensor and image time the logged vector for that
// time replaces the body's or the camera's; where the log has none (it holds
// no images, or it ends) the virtual body's goes out instead, and replay says
// so once. The effector's outputs still drive the body and are compared with
// the log's; the first difference is told at the end.
#pragma once

#include <OPENR/ODataFormats.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aperios/kernel.h"
#include "body/image_sensor.h"
#include "body/virtual_robot.h"
#include "sense_log/log.h"
#include "sense_log/meta.h"

namespace aibo_robot {

class SenseRecorder {
public:
    bool Open(const std::string& path, const sense_log::LogMeta& meta, std::string* error);
    // The sensor vector going out now (null: nobody observes the sensors), and the truth.
    void OnSensors(aperios::Micros now, const OSensorFrameVectorData* vector, std::size_t size,
                   const sense_log::TruthRecord& truth);
    void OnImage(aperios::Micros now, const OFbkImageVectorData* vector, std::size_t size);
    void OnOutput(const openr::body::EffectorEvent& event);
    // Writes what is left, the END chunk and the index.
    bool Close(aperios::Micros end, std::string* error);

private:
    void FlushCommands(aperios::Micros now);

    sense_log::Writer m_writer;
    std::vector<sense_log::CommandRecord> m_commands;
};

// The camera's image source, its images copied into the log on their way out.
class RecordingImageSource : public openr::body::ImageSource {
public:
    RecordingImageSource(std::unique_ptr<openr::body::ImageSource> inner, SenseRecorder* recorder)
        : m_inner(std::move(inner)), m_recorder(recorder) {}
    std::size_t VectorSize() const override { return m_inner->VectorSize(); }
    void Capture(aperios::Micros now, longword frame, OFbkImageVectorData* vector) override;

private:
    std::unique_ptr<openr::body::ImageSource> m_inner;
    SenseRecorder* m_recorder;
};

class SenseReplay {
public:
    using Notice = std::function<void(const std::string& line)>;
    // Opens and checks the log; false with the byte offset and what was expected.
    bool Open(const std::string& path, std::string* error);
    const sense_log::LogMeta& Meta() const { return m_meta; }
    // How long the recorded run was: its --duration, or the time of its END chunk.
    double DurationS() const;
    void SetNotice(Notice notice) { m_notice = std::move(notice); }

    // The sensor hook: the logged vector of this time over the body's.
    void OnSensors(aperios::Micros now, OSensorFrameVectorData* vector, std::size_t size);
    // The effector's output, compared with the log's.
    void OnOutput(const openr::body::EffectorEvent& event);
    // The camera in replay: logged images, `fallback` where the log has none.
    std::unique_ptr<openr::body::ImageSource> ImageSource(
        std::unique_ptr<openr::body::ImageSource> fallback);
    // One line on what was replayed and the first difference in the outputs, if any.
    std::string Summary() const;

    // For the image source: the logged image for `now` into vector; false if none.
    bool Image(aperios::Micros now, longword frame, OFbkImageVectorData* vector, std::size_t size);

private:
    void Tell(const std::string& line) {
        if (m_notice) m_notice(line);
    }
    void ReadOrDie(std::size_t i, std::string* payload);

    sense_log::Reader m_reader;
    sense_log::LogMeta m_meta;
    std::vector<std::size_t> m_sensors;  // index entries, in time order
    std::vector<std::size_t> m_images;
    std::size_t m_next_sensor = 0;
    std::size_t m_next_image = 0;
    std::vector<sense_log::CommandRecord> m_commands;
    std::size_t m_next_command = 0;
    std::optional<std::string> m_difference;
    bool m_told_sensors = false;
    bool m_told_images = false;
    unsigned long m_sensors_replayed = 0;
    unsigned long m_images_replayed = 0;
    word m_field_counter = 0;
    Notice m_notice;
};

}  // namespace aibo_robot
