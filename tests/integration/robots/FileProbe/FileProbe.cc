#include <OPENR/OSyslog.h>
#include <OPENR/core_macro.h>
#include <fstream>
#include <string>
#include <zlib.h>
#include "FileProbe.h"

FileProbe::FileProbe() {}

OStatus FileProbe::DoInit(const OSystemEvent& event)
{
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    return oSUCCESS;
}

OStatus FileProbe::DoStart(const OSystemEvent& event)
{
    std::ifstream in("/MS/open-r/mw/data/p/hello.txt");
    std::string line;
    std::getline(in, line);
    OSYSPRINT(("FileProbe: ifstream %s '%s'\n", in ? "read" : "failed", line.c_str()));

    {
        std::ofstream stream("/MS/OPEN-R/MW/DATA/E/STREAM.TXT");
        stream << line << " again";
    }
    std::ifstream again("/ms/open-r/mw/data/e/stream.txt");
    std::getline(again, line);
    OSYSPRINT(("FileProbe: ofstream wrote '%s'\n", line.c_str()));

    gzFile out = gzopen("/MS/OPEN-R/MW/DATA/E/COPY.GZ", "wb");
    int written = out != 0 ? gzputs(out, line.c_str()) : -1;
    if (out != 0) gzclose(out);
    OSYSPRINT(("FileProbe: gzopen wrote %d\n", written));

    char buf[64] = {0};
    gzFile back = gzopen("/ms/Open-R/MW/Data/E/copy.gz", "rb");
    int n = back != 0 ? gzread(back, buf, sizeof buf - 1) : -1;
    if (back != 0) gzclose(back);
    OSYSPRINT(("FileProbe: gzopen read %d '%s'\n", n, buf));
    return oSUCCESS;
}

OStatus FileProbe::DoStop(const OSystemEvent& event)
{
    return oSUCCESS;
}

OStatus FileProbe::DoDestroy(const OSystemEvent& event)
{
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}
