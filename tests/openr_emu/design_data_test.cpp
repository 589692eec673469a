// Tests OPENR::FindDesignData on files of the memory stick: the bytes as the
// file holds them, gzipped files handed over inflated (as the robot does for
// Sony's ERS200GZ.WAV), a corrupt gzip refused, an unknown keyword.
#include <OPENR/OPENRAPI.h>

#include <gtest/gtest.h>

#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "aperios/kernel.h"
#include "aperios/ms_path.h"

namespace {

namespace fs = std::filesystem;

class DesignDataTest : public ::testing::Test {
protected:
    void SetUp() override {
        root = fs::temp_directory_path() / ("design_data_test_" + std::to_string(::getpid()));
        fs::create_directories(root / "OPEN-R/MW/DATA/P");
        Write("OPEN-R/MW/DATA/P/PLAIN.TXT", TEXT);
        WriteGzip("OPEN-R/MW/DATA/P/PACKED.GZ", TEXT);
        Write("OPEN-R/MW/DATA/P/BROKEN.GZ", std::string("\x1f\x8b\x08\x00garbage", 12));
        aperios::SetProcessMsRoot(root);
        kernel.SetDesignDb({{"PLAIN", "/MS/OPEN-R/MW/DATA/P/PLAIN.TXT"},
                            {"PACKED", "/MS/OPEN-R/MW/DATA/P/PACKED.GZ"},
                            {"BROKEN", "/MS/OPEN-R/MW/DATA/P/BROKEN.GZ"}});
        aperios::SetActiveKernel(&kernel);
    }
    void TearDown() override {
        aperios::SetActiveKernel(nullptr);
        aperios::SetProcessMsRoot(std::nullopt);
        fs::remove_all(root);
    }
    void Write(const std::string& rel, const std::string& bytes) {
        std::ofstream(root / rel, std::ios::binary) << bytes;
    }
    void WriteGzip(const std::string& rel, const std::string& bytes) {
        gzFile f = gzopen((root / rel).c_str(), "wb");
        gzwrite(f, bytes.data(), static_cast<unsigned>(bytes.size()));
        gzclose(f);
    }
    std::string Find(const char* keyword, OStatus* status) {
        ODesignDataID id;
        byte* data = nullptr;
        size_t size = 0;
        *status = OPENR::FindDesignData(keyword, &id, &data, &size);
        if (*status != oSUCCESS) return "";
        std::string bytes(reinterpret_cast<char*>(data), size);
        OPENR::DeleteDesignData(id);
        return bytes;
    }

    const std::string TEXT = "RIFF and more: the bytes a program reads\n";
    fs::path root;
    aperios::Kernel kernel;
};

TEST_F(DesignDataTest, PlainFilesComeAsTheyAre) {
    OStatus status;
    EXPECT_EQ(Find("PLAIN", &status), TEXT);
    EXPECT_EQ(status, oSUCCESS);
}

TEST_F(DesignDataTest, GzippedFilesComeInflated) {
    OStatus status;
    EXPECT_EQ(Find("PACKED", &status), TEXT);
    EXPECT_EQ(status, oSUCCESS);
}

TEST_F(DesignDataTest, ACorruptGzipAndAnUnknownKeywordAreRefused) {
    OStatus status;
    Find("BROKEN", &status);
    EXPECT_EQ(status, oFAIL);
    Find("NOSUCH", &status);
    EXPECT_EQ(status, oNOT_FOUND);
}

}  // namespace
