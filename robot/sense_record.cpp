// Recording a robot's senses and replaying them (sense_record.h).
#include "sense_record.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "aperios/runner.h"
#include "body/ers210_primitives.h"
#include "camera/cdt_state.h"
#include "camera/fbk_image_vector.h"

namespace aibo_robot {

namespace {

// The sensor vectors go out every 32 ms: the effector's outputs are written in
// chunks of that span, so a reader seeking to a time finds them near it.
std::string Locator(std::uint32_t primitive) {
    static const openr::body::PrimitiveTable table = openr::body::Ers210Primitives();
    int index = openr::body::IndexOfPrimitiveID(table, static_cast<OPrimitiveID>(primitive));
    return index >= 0 ? table[index].locator : "primitive " + std::to_string(primitive);
}

std::string Seconds(std::int64_t us) { return aperios::SecondsText(us); }

}  // namespace

bool SenseRecorder::Open(const std::string& path, const sense_log::LogMeta& meta,
                         std::string* error) {
    if (!m_writer.Open(path, error)) return false;
    m_writer.Append(sense_log::KIND_META, 0, sense_log::EncodeMeta(meta));
    return true;
}

void SenseRecorder::FlushCommands(aperios::Micros now) {
    if (m_commands.empty()) return;
    m_writer.Append(sense_log::KIND_COMMANDS, now, sense_log::EncodeCommands(m_commands));
    m_commands.clear();
}

void SenseRecorder::OnSensors(aperios::Micros now, const OSensorFrameVectorData* vector,
                              std::size_t size, const sense_log::TruthRecord& truth) {
    FlushCommands(now);
    m_writer.Append(sense_log::KIND_TRUTH, now, sense_log::EncodeTruth(truth));
    if (vector != nullptr) m_writer.Append(sense_log::KIND_SENSOR, now, vector, size);
}

void SenseRecorder::OnImage(aperios::Micros now, const OFbkImageVectorData* vector,
                            std::size_t size) {
    m_writer.Append(sense_log::KIND_IMAGE, now, vector, size);
}

void SenseRecorder::OnOutput(const openr::body::EffectorEvent& event) {
    sense_log::CommandRecord r;
    r.at_us = event.at;
    r.primitive = static_cast<std::uint32_t>(event.primitive);
    r.kind = static_cast<std::uint32_t>(event.kind);
    r.value = event.value;
    m_commands.push_back(r);
}

bool SenseRecorder::Close(aperios::Micros end, std::string* error) {
    FlushCommands(end);
    m_writer.Append(sense_log::KIND_END, end, "");
    return m_writer.Close(error);
}

void RecordingImageSource::Capture(aperios::Micros now, longword frame,
                                   OFbkImageVectorData* vector) {
    m_inner->Capture(now, frame, vector);
    m_recorder->OnImage(now, vector, m_inner->VectorSize());
}

bool SenseReplay::Open(const std::string& path, std::string* error) {
    if (!m_reader.Open(path, error)) return false;
    const auto& index = m_reader.Index();
    if (index.empty() || index[0].kind != sense_log::KIND_META) {
        *error = path + ": byte " + std::to_string(sense_log::FILE_HEADER_BYTES) +
                 ": expected the meta chunk first, found " +
                 (index.empty() ? std::string("no chunk") : sense_log::KindName(index[0].kind));
        return false;
    }
    std::string payload;
    std::string why;
    if (!m_reader.Read(0, &payload, &why) || !sense_log::DecodeMeta(payload, &m_meta, &why)) {
        *error = path + ": byte " + std::to_string(index[0].offset) + ": " + why;
        return false;
    }
    for (std::size_t i = 0; i < index.size(); ++i) {
        const sense_log::IndexEntry& e = index[i];
        if (e.kind == sense_log::KIND_SENSOR) m_sensors.push_back(i);
        if (e.kind == sense_log::KIND_IMAGE) m_images.push_back(i);
        if (e.kind == sense_log::KIND_COMMANDS) {
            if (!m_reader.Read(i, &payload, &why) ||
                !sense_log::DecodeCommands(payload, &m_commands, &why)) {
                *error = path + ": byte " + std::to_string(e.offset) + ": " + why;
                return false;
            }
        }
    }
    return true;
}

double SenseReplay::DurationS() const {
    if (m_meta.duration_s > 0) return m_meta.duration_s;
    long end = m_reader.Find(sense_log::KIND_END);
    return end < 0 ? 0.0 : static_cast<double>(m_reader.Index()[end].time_us) * 1e-6;
}

void SenseReplay::ReadOrDie(std::size_t i, std::string* payload) {
    std::string error;
    if (!m_reader.Read(i, payload, &error)) {
        std::fprintf(stderr, "aibo-robot: --replay: %s\n", error.c_str());
        std::fflush(stdout);
        std::_Exit(aperios::EXIT_BAD_INPUT);
    }
}

void SenseReplay::OnSensors(aperios::Micros now, OSensorFrameVectorData* vector, std::size_t size) {
    const auto& index = m_reader.Index();
    while (m_next_sensor < m_sensors.size() && index[m_sensors[m_next_sensor]].time_us < now) {
        ++m_next_sensor;
    }
    if (vector == nullptr) return;
    if (m_next_sensor < m_sensors.size() && index[m_sensors[m_next_sensor]].time_us == now) {
        std::string payload;
        ReadOrDie(m_sensors[m_next_sensor++], &payload);
        if (payload.size() == size) {
            std::memcpy(vector, payload.data(), size);
            ++m_sensors_replayed;
            return;
        }
        if (!m_told_sensors) {
            Tell("the log's sensor vector at " + Seconds(now) + " s has " +
                 std::to_string(payload.size()) + " bytes, the body's " + std::to_string(size) +
                 ": the virtual body's sensors are sent instead");
            m_told_sensors = true;
        }
        return;
    }
    if (!m_told_sensors) {
        Tell(m_sensors.empty()
                 ? "the tree observes the sensors (OVirtualRobotComm.Sensor), the log has no "
                   "sensor vectors: the virtual body's are sent"
                 : "the log has no sensor vector for " + Seconds(now) +
                       " s: the virtual body's are sent from here on where it has none");
        m_told_sensors = true;
    }
}

bool SenseReplay::Image(aperios::Micros now, longword frame, OFbkImageVectorData* vector,
                        std::size_t size) {
    const auto& index = m_reader.Index();
    const bool imported = m_meta.source == "images";
    if (m_meta.image_vector_bytes != size) return false;
    // Recorded: the image of this very time. Imported: the newest at or
    // before now, for as long as it is held.
    auto time_of = [&](std::size_t k) { return index[m_images[k]].time_us; };
    if (imported) {
        while (m_next_image + 1 < m_images.size() && time_of(m_next_image + 1) <= now) {
            ++m_next_image;
        }
    } else {
        while (m_next_image < m_images.size() && time_of(m_next_image) < now) ++m_next_image;
    }
    if (m_next_image >= m_images.size()) return false;
    const std::int64_t at = index[m_images[m_next_image]].time_us;
    const bool usable = imported
                            ? at <= now && now < at + static_cast<std::int64_t>(m_meta.hold_s * 1e6)
                            : at == now;
    if (!usable) return false;
    std::string payload;
    ReadOrDie(m_images[m_next_image], &payload);
    if (!imported) ++m_next_image;
    if (payload.size() != size) return false;
    std::memcpy(vector, payload.data(), size);
    if (imported) {
        // Layer C is the camera's work on the tables the program set, now.
        openr::image::FbkFrame f;
        f.primitive_id = openr::image::FbkImageSensorID();
        f.frame_number = frame;
        f.field_counter = ++m_field_counter;
        openr::image::RedetectFbkImageVector(*openr::image::ProcessCdt().Engine(), f, vector);
    }
    ++m_images_replayed;
    return true;
}

namespace {

class ReplayImageSource : public openr::body::ImageSource {
public:
    ReplayImageSource(SenseReplay* replay, std::unique_ptr<openr::body::ImageSource> fallback,
                      std::function<void(const std::string&)> tell, bool log_has_images)
        : m_replay(replay), m_fallback(std::move(fallback)), m_tell(std::move(tell)),
          m_log_has_images(log_has_images) {}
    std::size_t VectorSize() const override { return m_fallback->VectorSize(); }
    void Capture(aperios::Micros now, longword frame, OFbkImageVectorData* vector) override {
        if (m_replay->Image(now, frame, vector, VectorSize())) return;
        if (!m_told) {
            m_tell(m_log_has_images
                       ? "the log has no image for " + aperios::SecondsText(now) +
                             " s: the camera renders them from here on where it has none"
                       : "the tree observes the camera (OVirtualRobotComm.FbkImageSensor), the "
                         "log has no images: the camera renders them");
            m_told = true;
        }
        m_fallback->Capture(now, frame, vector);
    }

private:
    SenseReplay* m_replay;
    std::unique_ptr<openr::body::ImageSource> m_fallback;
    std::function<void(const std::string&)> m_tell;
    bool m_log_has_images;
    bool m_told = false;
};

}  // namespace

std::unique_ptr<openr::body::ImageSource> SenseReplay::ImageSource(
    std::unique_ptr<openr::body::ImageSource> fallback) {
    if (!m_images.empty() && m_meta.image_vector_bytes != fallback->VectorSize()) {
        Tell("the log's images have " + std::to_string(m_meta.image_vector_bytes) +
             " bytes, this camera's " + std::to_string(fallback->VectorSize()) +
             ": the camera renders them");
    }
    return std::make_unique<ReplayImageSource>(
        this, std::move(fallback), [this](const std::string& line) { Tell(line); },
        !m_images.empty());
}

void SenseReplay::OnOutput(const openr::body::EffectorEvent& event) {
    // Imported images come with no outputs to compare.
    if (m_difference || m_commands.empty()) return;
    const std::string locator = Locator(static_cast<std::uint32_t>(event.primitive));
    if (m_next_command >= m_commands.size()) {
        char text[256];
        std::snprintf(text, sizeof text, "at %s s: %s: logged nothing more, now %d",
                      Seconds(event.at).c_str(), locator.c_str(), event.value);
        m_difference = text;
        return;
    }
    const sense_log::CommandRecord& logged = m_commands[m_next_command++];
    if (logged.at_us == event.at &&
        logged.primitive == static_cast<std::uint32_t>(event.primitive) &&
        logged.kind == static_cast<std::uint32_t>(event.kind) && logged.value == event.value) {
        return;
    }
    char text[384];
    if (logged.primitive == static_cast<std::uint32_t>(event.primitive) &&
        logged.at_us == event.at) {
        std::snprintf(text, sizeof text, "at %s s: %s: logged %d, now %d",
                      Seconds(event.at).c_str(), locator.c_str(), logged.value, event.value);
    } else {
        std::snprintf(text, sizeof text, "at %s s: %s: logged %d (%s at %s s), now %d",
                      Seconds(event.at).c_str(), locator.c_str(), logged.value,
                      Locator(logged.primitive).c_str(), Seconds(logged.at_us).c_str(),
                      event.value);
    }
    m_difference = text;
}

std::string SenseReplay::Summary() const {
    std::string line = "replayed " + std::to_string(m_sensors_replayed) + " sensor vectors and " +
                       std::to_string(m_images_replayed) + " images; ";
    if (m_commands.empty()) return line + "the log holds no effector outputs to compare";
    if (m_difference) return line + "the effector's outputs differ, first " + *m_difference;
    if (m_next_command < m_commands.size()) {
        const sense_log::CommandRecord& c = m_commands[m_next_command];
        return line + "the effector's outputs differ, first at " + Seconds(c.at_us) +
               " s: " + Locator(c.primitive) + ": logged " + std::to_string(c.value) +
               ", now nothing (the run ended or stopped commanding)";
    }
    return line + "the effector's outputs are the log's (" + std::to_string(m_commands.size()) +
           ")";
}

}  // namespace aibo_robot
