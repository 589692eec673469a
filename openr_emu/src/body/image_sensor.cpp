// The camera's subject: one image vector every fifth motion frame.
#include "body/image_sensor.h"

#include <OPENR/OSyslog.h>

#include <cstring>

namespace openr {
namespace body {

namespace {

// Observers that keep images (BallTrackingHead adds a reference to the
// image it is working on) hold regions; a few let the camera go on meanwhile.
constexpr std::size_t MAX_IMAGE_REGIONS = 4;

std::pair<std::uintptr_t, Selector> Key(const ObserverID& id) {
    return {reinterpret_cast<std::uintptr_t>(id.oid.GetAddress()), id.selector};
}

}  // namespace

ImageSensor::ImageSensor() : m_subject(new OSubject) {}

ImageSensor::~ImageSensor() {
    m_subject.reset();
    for (RCRegion* r : m_regions) r->RemoveReference();
}

RCRegion* ImageSensor::FreeRegion(std::size_t size) {
    for (RCRegion* r : m_regions) {
        if (r->NumberOfReference() == 1 && r->Size() >= size) return r;
    }
    if (m_regions.size() >= MAX_IMAGE_REGIONS) return nullptr;
    m_regions.push_back(new RCRegion(size));
    return m_regions.back();
}

void ImageSensor::OnFrame(aperios::Micros now, longword frame) {
    if (++m_phase < IMAGE_FRAMES_PER_CAPTURE) return;
    m_phase = 0;
    if (!m_source || m_subject->NumberOfObservers() == 0) return;
    std::size_t size = m_source->VectorSize();
    RCRegion* region = FreeRegion(size);
    if (region == nullptr) {
        // Every region is still held: the real camera overwrites the oldest
        // frame the same way, and the program simply misses this one.
        if (m_skipped++ == 0) {
            osyslog(osyslogWARNING,
                    "OVirtualRobotComm: FbkImageSensor: observers hold every image region; "
                    "frames are skipped until one is released");
        }
        return;
    }
    // An observer still busy with the last image it was sent (it has not asserted ready
    // since) misses this one, as on the robot: the next image it gets is numbered on, by the
    // frames it was too busy for. One that never asserted yet keeps it until it does.
    std::vector<const OObserverInfo*> takers;
    for (ObserverConstIterator it = m_subject->begin(); it != m_subject->end(); ++it) {
        const ObserverID& id = it->GetObserverID();
        if (m_subject->ReadyStatus(*it) == 0 && m_served.count(Key(id)) > 0) {
            ++m_skipped_busy;
            if (aperios::Kernel* kernel = aperios::ActiveKernel()) {
                kernel->Count(id.oid, "images skipped");
            }
            continue;
        }
        takers.push_back(&*it);
    }
    if (takers.empty()) return;
    auto* vector = reinterpret_cast<OFbkImageVectorData*>(region->Base());
    std::memset(vector, 0, size);
    m_source->Capture(now, frame, vector);
    for (const OObserverInfo* info : takers) {
        m_subject->SetData(*info, region);
        m_subject->NotifyObserver(*info);
        m_served.insert(Key(info->GetObserverID()));
    }
    ++m_sent;
}

}  // namespace body
}  // namespace openr
