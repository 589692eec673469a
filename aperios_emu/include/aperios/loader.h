// Loading a robot object (a .BIN) into the process.
//
// A .BIN is a shared object, gzipped or not (Sony-style Makefiles install it
// with gzip). The loader inflates it into an anonymous in-memory file and opens
// it with RTLD_LOCAL | RTLD_DEEPBIND, so every object keeps its own Self, stubs
// and globals even where names clash; then it reads ObjectEntryTable.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "aperios/kernel.h"

namespace aperios {

struct LoadResult {
    bool ok = false;
    OID oid;
    std::string error;  // why it failed, for a person
};

// Loads host_file as the object listed as robot_path, registers it with the
// kernel and its entries; the object's global constructors run here.
LoadResult LoadObject(Kernel& kernel, const std::filesystem::path& host_file,
                      const std::string& robot_path);

// Whether bytes start like gzip data (1f 8b), as the robot's gzipped files
// (objects, and design data such as Sony's ERS200GZ.WAV) do.
bool IsGzip(const std::vector<unsigned char>& bytes);
// Inflates gzip data; false with the reason in *error if it is corrupt.
bool Gunzip(const std::vector<unsigned char>& in, std::vector<unsigned char>* out,
            std::string* error);

// The readable name of an entry: Init, Start, Stop, Destroy, or the stub's
// symbol (e.g. _notifystub0 is "Notify[0]").
std::string EntryName(Selector selector, const char* symbol);

}  // namespace aperios
