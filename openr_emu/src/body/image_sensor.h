// OVirtualRobotComm.FbkImageSensor.OFbkImageVectorData.S: the camera's
// subject. Every 40 ms (25 fps, every fifth 8 ms motion frame) it asks its
// image source for one OFbkImageVectorData (layers H, M, L and C, numbered on
// the motion-frame counter that the sensor vectors share) and notifies its
// observers. The source does the work (render, CMOS model, multiresolution
// filter, colour detection); this class does the timing and the regions.
// With no source, or no observer, nothing is made: a program that never
// looks at the camera costs nothing.
#pragma once

#include <OPENR/ODataFormats.h>
#include <OPENR/OSubject.h>

#include <cstddef>
#include <memory>
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "aperios/kernel.h"

namespace openr {
namespace body {

// Motion frames per camera frame: 5 x 8 ms = 40 ms.
constexpr unsigned IMAGE_FRAMES_PER_CAPTURE = 5;

// What fills the image vectors.
class ImageSource {
public:
    virtual ~ImageSource() = default;
    // The bytes one OFbkImageVectorData takes, header and layers.
    virtual std::size_t VectorSize() const = 0;
    // Fills `vector` (VectorSize() bytes, zeroed) with the image taken at
    // virtual time `now`, numbered `frame` on the 8 ms counter.
    virtual void Capture(aperios::Micros now, longword frame, OFbkImageVectorData* vector) = 0;
};

class ImageSensor {
public:
    ImageSensor();
    ~ImageSensor();
    ImageSensor(const ImageSensor&) = delete;
    ImageSensor& operator=(const ImageSensor&) = delete;

    OSubject& Subject() { return *m_subject; }
    void SetSource(std::unique_ptr<ImageSource> source) { m_source = std::move(source); }
    bool HasSource() const { return m_source != nullptr; }
    // Called every motion frame after the sensors; captures on every fifth.
    void OnFrame(aperios::Micros now, longword frame);
    // Frames captured and sent so far, and frames skipped because every
    // region was still held by an observer.
    unsigned long Sent() const { return m_sent; }
    unsigned long Skipped() const { return m_skipped; }
    // Images an observer missed because it was still busy with the one before.
    unsigned long SkippedBusy() const { return m_skipped_busy; }

private:
    RCRegion* FreeRegion(std::size_t size);

    std::unique_ptr<OSubject> m_subject;
    std::unique_ptr<ImageSource> m_source;
    std::vector<RCRegion*> m_regions;
    unsigned m_phase = 0;
    unsigned long m_sent = 0;
    unsigned long m_skipped = 0;
    unsigned long m_skipped_busy = 0;
    // Observers (OID address, selector) sent an image at least once.
    std::set<std::pair<std::uintptr_t, Selector>> m_served;
};

}  // namespace body
}  // namespace openr
