// FileProbe: a test robot that reaches memory-stick files the ways library
// code does, not through its own libc calls: std::ifstream and std::ofstream
// (libstdc++'s basic_filebuf), and zlib's gzopen (libz.so's own open). It
// reads /MS/open-r/mw/data/p/hello.txt, spelt in another case than the file,
// writes a gzipped copy to /MS/OPEN-R/MW/DATA/E/COPY.GZ and reads that back,
// printing one "FileProbe: ..." line for each step.
#ifndef FileProbe_h_DEFINED
#define FileProbe_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include "def.h"

class FileProbe : public OObject {
public:
    FileProbe();
    virtual ~FileProbe() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);
};

#endif
