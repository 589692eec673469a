// FindDesignData and DeleteDesignData: files named in DESIGNDB.CFG, read
// into memory the object may keep until it deletes them.
#include <OPENR/OPENRAPI.h>
#include <OPENR/OSyslog.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <vector>

#include "aperios/kernel.h"
#include "aperios/loader.h"
#include "aperios/ms_path.h"

namespace {

struct DesignData {
    std::vector<byte> bytes;
};

std::map<ODesignDataID, DesignData>& Loaded() {
    static std::map<ODesignDataID, DesignData> loaded;
    return loaded;
}

ODesignDataID g_next_id = 1;

// The ERS-210's R4000-class CPU runs at 192 MHz; programs that ask use it to
// scale timing loops.
const longword ERS210_CPU_HZ = 192000000;

}  // namespace

OStatus OPENR::FindDesignData(const char* keyword, ODesignDataID* dataID, byte** data,
                              size_t* size) {
    if (keyword == NULL || dataID == NULL || data == NULL || size == NULL) return oINVALID_ARG;
    DesignData found;
    if (std::strcmp(keyword, odesignkeywordCPUINFO) == 0) {
        OCPUInfo info;
        std::memset(&info, 0, sizeof(info));
        info.sclk = ERS210_CPU_HZ;
        info.pclk = ERS210_CPU_HZ;
        const byte* p = reinterpret_cast<const byte*>(&info);
        found.bytes.assign(p, p + sizeof(info));
    } else {
        aperios::Kernel* k = aperios::ActiveKernel();
        std::optional<std::string> robot_path;
        if (k != NULL) robot_path = k->DesignDataPath(keyword);
        if (!robot_path) return oNOT_FOUND;
        const aperios::MsPath* ms = aperios::ProcessMsRoot();
        std::optional<std::filesystem::path> host;
        if (ms != NULL) host = ms->Resolve(*robot_path);
        if (!host) {
            osyslog(osyslogERROR, "FindDesignData: %s names %s, which is not on the memory stick",
                    keyword, robot_path->c_str());
            return oNOT_FOUND;
        }
        // The runner refuses a DESIGNDB.CFG entry that is not a regular file at boot; one
        // that became something else since (a folder, a FIFO) is not read.
        std::error_code ec;
        if (!std::filesystem::is_regular_file(*host, ec)) return oNOT_FOUND;
        std::ifstream in(*host, std::ios::binary);
        if (!in) return oNOT_FOUND;
        found.bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        if (found.bytes.empty()) return oDESIGNDATA_SIZE_ZERO;
        // The robot hands gzipped design data over inflated (Sony's
        // SoundPlay plays its ERS200GZ.WAV so).
        if (aperios::IsGzip(found.bytes)) {
            std::vector<byte> inflated;
            std::string error;
            if (!aperios::Gunzip(found.bytes, &inflated, &error)) {
                osyslog(osyslogERROR, "FindDesignData: %s (%s): %s", keyword, robot_path->c_str(),
                        error.c_str());
                return oFAIL;
            }
            found.bytes = std::move(inflated);
        }
    }
    ODesignDataID id = g_next_id++;
    DesignData& stored = Loaded()[id];
    stored = std::move(found);
    *dataID = id;
    *data = stored.bytes.data();
    *size = stored.bytes.size();
    return oSUCCESS;
}

OStatus OPENR::DeleteDesignData(ODesignDataID dataID) {
    return Loaded().erase(dataID) > 0 ? oSUCCESS : oINVALID_ARG;
}
