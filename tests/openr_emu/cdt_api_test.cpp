// Tests OPENR::NewCdtVectorData, SetCdtVectorData and DeleteCdtVectorData
// (Level2 reference §4.4.1, ch.5): the vector's layout in shared memory, the
// tables reaching the FbkImageSensor's process-wide state
// (src/camera/cdt_state.h) as Sony's BallTrackingHead sets them, and every
// documented error (bad channel, bad primitive ID, bad type, foreign or null
// regions) leaving the tables as they were.
#include <OPENR/OPENRAPI.h>

#include <MCOOP.h>

#include <gtest/gtest.h>

#include <cstddef>

#include "aperios/kernel.h"
#include "camera/cdt_state.h"

namespace {

using openr::image::ProcessCdt;

class CdtApiTest : public ::testing::Test {
protected:
    void SetUp() override {
        aperios::SetActiveKernel(&kernel);
        ProcessCdt().Reset();
        ASSERT_EQ(OPENR::OpenPrimitive(openr::image::FBK_IMAGE_SENSOR_LOCATOR, &fbk), oSUCCESS);
        ASSERT_EQ(OPENR::NewCdtVectorData(&mem, &vec), oSUCCESS);
    }
    void TearDown() override {
        if (vec != NULL) OPENR::DeleteCdtVectorData(mem);
        OPENR::ClosePrimitive(fbk);
        ProcessCdt().Reset();
        aperios::SetActiveKernel(nullptr);
    }

    // Fills record index with a pink-ball-like table on channel chan.
    void PinkTable(int index, OCdtChannel chan) {
        OCdtInfo* cdt = vec->GetInfo(index);
        cdt->Init(fbk, chan);
        for (int seg = 0; seg < ocdtMAX_Y_SEGMENT; ++seg) cdt->Set(seg, 230, 150, 190, 120);
    }

    std::uint32_t Entry(int channel, int segment) {
        return ProcessCdt().Engine()->Table().entry[channel][segment];
    }

    aperios::Kernel kernel;
    OPrimitiveID fbk = oprimitiveID_UNDEF;
    MemoryRegionID mem = 0;
    OCdtVectorData* vec = NULL;
};

TEST_F(CdtApiTest, NewLaysOutAnEmptyVectorInSharedMemory) {
    void* base = NULL;
    ASSERT_EQ(AttachMemoryRegion(mem, MEMPROTINFO_RW, &base), sSUCCESS);
    EXPECT_EQ(base, static_cast<void*>(vec));
    EXPECT_EQ(vec->vectorInfo.memRegionID, mem);
    EXPECT_EQ(vec->vectorInfo.type, odataCDT_VECTOR);
    EXPECT_EQ(vec->vectorInfo.numData, 0u);  // Level2 p.69
    EXPECT_EQ(vec->vectorInfo.maxNumData, 8u);
    EXPECT_EQ(vec->vectorInfo.infoOffset, 192u);
    EXPECT_EQ(vec->vectorInfo.infoSize, 144u);
    EXPECT_EQ(vec->vectorInfo.totalSize, 192u + 8u * 144u);
}

TEST_F(CdtApiTest, SetReachesTheCameraAndDeleteKeepsTheTables) {
    vec->SetNumData(1);
    PinkTable(0, ocdtCHANNEL0);
    vec->GetInfo(0)->Set(31, 230, 160, 190, 120);
    ASSERT_EQ(OPENR::SetCdtVectorData(mem), oSUCCESS);
    EXPECT_EQ(Entry(0, 0), 0xbe78e696u);
    EXPECT_EQ(Entry(0, 31), 0xbe78e6a0u);
    EXPECT_EQ(Entry(1, 0), camera::CDT_EMPTY);  // not in the vector: untouched
    // Sony's samples delete the vector right after setting it.
    EXPECT_EQ(OPENR::DeleteCdtVectorData(mem), oSUCCESS);
    vec = NULL;
    EXPECT_EQ(Entry(0, 0), 0xbe78e696u);
    EXPECT_EQ(OPENR::DeleteCdtVectorData(mem), oFAIL);  // deleted once
    EXPECT_EQ(OPENR::SetCdtVectorData(mem), oFAIL);
}

TEST_F(CdtApiTest, SeveralChannelsAndInitTables) {
    vec->SetNumData(2);
    PinkTable(0, ocdtCHANNEL2);
    vec->GetInfo(1)->Init(fbk, ocdtCHANNEL7);
    ASSERT_EQ(OPENR::SetCdtVectorData(mem), oSUCCESS);
    EXPECT_EQ(Entry(2, 5), 0xbe78e696u);
    EXPECT_EQ(Entry(7, 5), camera::CDT_INIT);
    EXPECT_EQ(Entry(0, 5), camera::CDT_EMPTY);
    // The engine the image sensor uses sees them: channel 7's INIT box
    // holds grey, channel 2's holds pink.
    const auto engine = ProcessCdt().Engine();
    std::uint8_t layer[6 * 2] = {100, 100, 200, 0x80, 150, 0x80, 0, 0, 0, 0, 0, 0};
    std::uint8_t c[2];
    std::uint32_t counts[8];
    engine->Detect(layer, 2, 1, 6, c, counts);
    EXPECT_EQ(c[0], 0x04);  // Y 100, Cr 200, Cb 150
    EXPECT_EQ(c[1], 0x80);  // Y 100, Cr 0x80, Cb 0x80
}

TEST_F(CdtApiTest, NumDataZeroChangesNothing) {
    PinkTable(0, ocdtCHANNEL0);
    EXPECT_EQ(OPENR::SetCdtVectorData(mem), oSUCCESS);
    EXPECT_EQ(Entry(0, 0), camera::CDT_EMPTY);
}

TEST_F(CdtApiTest, BadChannelIsInvalidArgAndSetsNothing) {
    vec->SetNumData(2);
    PinkTable(0, ocdtCHANNEL1);
    PinkTable(1, ocdtCHANNEL0 | ocdtCHANNEL1);  // two channels in one record
    EXPECT_EQ(OPENR::SetCdtVectorData(mem), oINVALID_ARG);
    PinkTable(1, ocdtCHANNEL_UNDEF);
    EXPECT_EQ(OPENR::SetCdtVectorData(mem), oINVALID_ARG);
    PinkTable(1, 0x100);
    EXPECT_EQ(OPENR::SetCdtVectorData(mem), oINVALID_ARG);
    EXPECT_EQ(Entry(1, 0), camera::CDT_EMPTY);  // record 0 was good, but not set alone
}

TEST_F(CdtApiTest, BadPrimitiveIdIsInvalidPrimitiveId) {
    vec->SetNumData(1);
    PinkTable(0, ocdtCHANNEL0);
    vec->GetInfo(0)->primitiveID = oprimitiveID_UNDEF;
    EXPECT_EQ(OPENR::SetCdtVectorData(mem), oINVALID_PRIMITIVE_ID);
    // Another primitive, opened: still not the camera.
    OPrimitiveID tilt = oprimitiveID_UNDEF;
    ASSERT_EQ(OPENR::OpenPrimitive("PRM:/r1/c1-Joint2:j1", &tilt), oSUCCESS);
    vec->GetInfo(0)->primitiveID = tilt;
    EXPECT_EQ(OPENR::SetCdtVectorData(mem), oINVALID_PRIMITIVE_ID);
    OPENR::ClosePrimitive(tilt);
    // The camera's ID, but closed.
    vec->GetInfo(0)->primitiveID = fbk;
    ASSERT_EQ(OPENR::ClosePrimitive(fbk), oSUCCESS);
    EXPECT_EQ(OPENR::SetCdtVectorData(mem), oINVALID_PRIMITIVE_ID);
    ASSERT_EQ(OPENR::OpenPrimitive(openr::image::FBK_IMAGE_SENSOR_LOCATOR, &fbk), oSUCCESS);
    EXPECT_EQ(OPENR::SetCdtVectorData(mem), oSUCCESS);
    EXPECT_EQ(Entry(0, 0), 0xbe78e696u);
}

TEST_F(CdtApiTest, BadTypesAreInvalidDataType) {
    vec->SetNumData(1);
    PinkTable(0, ocdtCHANNEL0);
    vec->GetInfo(0)->type = odataFBK_CDT;
    EXPECT_EQ(OPENR::SetCdtVectorData(mem), oINVALID_DATA_TYPE);
    vec->GetInfo(0)->type = odataCDT;
    vec->vectorInfo.type = odataCOMMAND_VECTOR;
    EXPECT_EQ(OPENR::SetCdtVectorData(mem), oINVALID_DATA_TYPE);
    EXPECT_EQ(Entry(0, 0), camera::CDT_EMPTY);
}

TEST_F(CdtApiTest, TooManyRecordsAndForeignRegionsFail) {
    vec->SetNumData(9);
    EXPECT_EQ(OPENR::SetCdtVectorData(mem), oFAIL);
    // A command vector is no CDT vector, whatever it holds.
    MemoryRegionID cmd_mem = 0;
    OCommandVectorData* cmd = NULL;
    ASSERT_EQ(OPENR::NewCommandVectorData(1, &cmd_mem, &cmd), oSUCCESS);
    EXPECT_EQ(OPENR::SetCdtVectorData(cmd_mem), oFAIL);
    EXPECT_EQ(OPENR::DeleteCdtVectorData(cmd_mem), oFAIL);
    EXPECT_EQ(OPENR::DeleteCommandVectorData(cmd_mem), oSUCCESS);
    EXPECT_EQ(OPENR::SetCdtVectorData(123456), oFAIL);
    EXPECT_EQ(OPENR::DeleteCdtVectorData(123456), oFAIL);
}

TEST_F(CdtApiTest, NullArgumentsAreInvalidArg) {
    MemoryRegionID other = 7;
    OCdtVectorData* other_vec = vec;
    EXPECT_EQ(OPENR::NewCdtVectorData(NULL, &other_vec), oINVALID_ARG);
    EXPECT_EQ(other_vec, static_cast<OCdtVectorData*>(NULL));
    EXPECT_EQ(OPENR::NewCdtVectorData(&other, NULL), oINVALID_ARG);
    EXPECT_EQ(other, 0u);
}

}  // namespace
