// RCRegion: reference-counted regions.
#include <OPENR/RCRegion.h>

#include <cstdlib>

RCRegion::RCRegion()
    : refCounter_(1), status_(UNDEF), memID_(0), offset_(0), size_(0), baseAddr_(NULL) {}

RCRegion::RCRegion(size_t size)
    : refCounter_(1), status_(SELF_ALLOCATED), memID_(0), offset_(0), size_(size),
      baseAddr_(static_cast<char*>(std::calloc(1, size > 0 ? size : 1))) {}

RCRegion::RCRegion(MemoryRegionID memID, offset_t offset, void* baseAddr, size_t size)
    : refCounter_(1), status_(REFERENCE_V20), memID_(memID), offset_(offset), size_(size),
      baseAddr_(static_cast<char*>(baseAddr)) {}

RCRegion::~RCRegion() {
    if (status_ == SELF_ALLOCATED) std::free(baseAddr_);
}

void RCRegion::AddReference() { ++refCounter_; }

void RCRegion::RemoveReference() {
    if (--refCounter_ <= 0) delete this;
}
