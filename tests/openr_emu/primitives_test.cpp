// Tests of the ERS-210 primitive table (src/body/ers210_primitives.h) against
// Sony's Model Information for ERS-210, of OPENR::OpenPrimitive and
// ClosePrimitive, and of the command vectors OPENR::NewCommandVectorData lays
// out in the kernel's shared memory.
#include <OPENR/OPENRAPI.h>
#include <OPENR/OUnits.h>

#include <MCOOP.h>

#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <set>
#include <string>

#include "aperios/kernel.h"
#include "body/ers210_primitives.h"

namespace {

using openr::body::Ers210Primitives;
using openr::body::FindPrimitive;
using openr::body::PrimitiveSpec;
using openr::body::PrimitiveTable;

const PrimitiveSpec& Spec(const char* locator) {
    const PrimitiveTable table = Ers210Primitives();
    const int index = FindPrimitive(table, locator);
    EXPECT_GE(index, 0) << locator;
    return table[index < 0 ? 0 : (size_t)index];
}

// The primitive type a locator's "-Type:" part names.
OPrimitiveType TypeOfLocator(const std::string& locator) {
    const size_t dash = locator.rfind('-');
    const size_t colon = locator.rfind(':');
    const std::string kind = locator.substr(dash + 1, colon - dash - 1);
    if (kind == "Joint2") return oprimitiveJOINT2;
    if (kind == "Joint3") return oprimitiveJOINT3;
    if (kind == "Sensor") return oprimitiveSENSOR;
    if (kind == "LED2") return oprimitiveLED2;
    if (kind == "Mic") return oprimitiveMIC;
    if (kind == "Speaker") return oprimitiveSPEAKER;
    if (kind == "FbkImageSensor") return oprimitiveFBKIMAGESENSOR;
    return oprimitiveUNDEF;
}

// ---------------------------------------------------------------------------
// The table
// ---------------------------------------------------------------------------

TEST(Ers210TableTest, HoldsEveryLocatorOfTheModelInformation) {
    // §2.1: head 20, four legs of 4, tail 6, accelerometers 3.
    const PrimitiveTable table = Ers210Primitives();
    EXPECT_EQ(table.size, 45u);
    std::set<std::string> locators;
    for (const PrimitiveSpec& spec : table) {
        EXPECT_TRUE(locators.insert(spec.locator).second) << "twice: " << spec.locator;
        EXPECT_EQ(std::string(spec.locator).compare(0, 5, "PRM:/"), 0) << spec.locator;
        EXPECT_EQ(spec.type, TypeOfLocator(spec.locator)) << spec.locator;
        EXPECT_EQ(spec.has_limits, spec.type == oprimitiveJOINT2) << spec.locator;
        EXPECT_EQ(spec.has_gains, spec.type == oprimitiveJOINT2) << spec.locator;
        EXPECT_NE(spec.part, static_cast<const char*>(NULL));
    }
    const char* const kSome[] = {
        "PRM:/r1/c1/c2/c3/m1-Mic:M1",
        "PRM:/r1/c1/c2/c3/s1-Speaker:S1",
        "PRM:/r1/c1/c2/c3/i1-FbkImageSensor:F1",
        "PRM:/r1/c1/c2/c3/e1-Joint3:j5",
        "PRM:/r1/c1/c2/c3/e2-Joint3:j6",
        "PRM:/r1/c1/c2/c3/l7-LED2:l7",
        "PRM:/r6/l1-LED2:l1",
        "PRM:/r6/l2-LED2:l2",
    };
    for (const char* locator : kSome) EXPECT_EQ(locators.count(locator), 1u) << locator;
    for (int led = 1; led <= 7; ++led) {
        const std::string locator =
            "PRM:/r1/c1/c2/c3/l" + std::to_string(led) + "-LED2:l" + std::to_string(led);
        EXPECT_EQ(locators.count(locator), 1u) << locator;
    }
}

TEST(Ers210TableTest, SensorFrameOrderIsThatOfPage15) {
    const char* const kOrder[openr::body::ERS210_NUM_SENSOR_FRAMES] = {
        "PRM:/r1/c1-Joint2:j1",
        "PRM:/r1/c1/c2-Joint2:j2",
        "PRM:/r1/c1/c2/c3-Joint2:j3",
        "PRM:/r1/c1/c2/c3/f1-Sensor:f1",
        "PRM:/r1/c1/c2/c3/f2-Sensor:f2",
        "PRM:/r1/c1/c2/c3/p1-Sensor:p1",
        "PRM:/r1/c1/c2/c3/c4-Joint2:j4",
        "PRM:/r1/c1/c2/c3/c4/s5-Sensor:s5",
        "PRM:/r2/c1-Joint2:j1",
        "PRM:/r2/c1/c2-Joint2:j2",
        "PRM:/r2/c1/c2/c3-Joint2:j3",
        "PRM:/r2/c1/c2/c3/c4-Sensor:s4",
        "PRM:/r3/c1-Joint2:j1",
        "PRM:/r3/c1/c2-Joint2:j2",
        "PRM:/r3/c1/c2/c3-Joint2:j3",
        "PRM:/r3/c1/c2/c3/c4-Sensor:s4",
        "PRM:/r4/c1-Joint2:j1",
        "PRM:/r4/c1/c2-Joint2:j2",
        "PRM:/r4/c1/c2/c3-Joint2:j3",
        "PRM:/r4/c1/c2/c3/c4-Sensor:s4",
        "PRM:/r5/c1-Joint2:j1",
        "PRM:/r5/c1/c2-Joint2:j2",
        "PRM:/r5/c1/c2/c3-Joint2:j3",
        "PRM:/r5/c1/c2/c3/c4-Sensor:s4",
        "PRM:/r6/c1-Joint2:j1",
        "PRM:/r6/c2-Joint2:j2",
        "PRM:/r6/t1-Sensor:t1",
        "PRM:/r6/s1-Sensor:s1",
        "PRM:/a1-Sensor:a1",
        "PRM:/a2-Sensor:a2",
        "PRM:/a3-Sensor:a3",
    };
    for (int n = 0; n < openr::body::ERS210_NUM_SENSOR_FRAMES; ++n) {
        EXPECT_EQ(Spec(kOrder[n]).sensor_index, n) << kOrder[n];
    }
    // Nothing else is sensed, and no index is used twice.
    int sensed = 0;
    std::set<int> indices;
    for (const PrimitiveSpec& spec : Ers210Primitives()) {
        if (spec.sensor_index < 0) continue;
        ++sensed;
        EXPECT_TRUE(indices.insert(spec.sensor_index).second) << spec.locator;
        EXPECT_LT(spec.sensor_index, openr::body::ERS210_NUM_SENSOR_FRAMES);
    }
    EXPECT_EQ(sensed, openr::body::ERS210_NUM_SENSOR_FRAMES);
    EXPECT_EQ(Spec("PRM:/r1/c1/c2/c3/e1-Joint3:j5").sensor_index, -1);
    EXPECT_EQ(Spec("PRM:/r1/c1/c2/c3/i1-FbkImageSensor:F1").sensor_index, -1);
    EXPECT_EQ(Spec("PRM:/r6/l2-LED2:l2").sensor_index, -1);
}

TEST(Ers210TableTest, JointLimitsAreThoseOfSection221) {
    // Software limits; the mechanical stops lie 3 degrees beyond.
    const PrimitiveSpec& leg_j1 = Spec("PRM:/r3/c1-Joint2:j1");
    EXPECT_EQ(leg_j1.limits.min, oradians(-117));
    EXPECT_EQ(leg_j1.limits.max, 2042035);  // 117 degrees
    EXPECT_EQ(leg_j1.limits.mechanical_min, oradians(-120));
    EXPECT_EQ(leg_j1.limits.mechanical_max, oradians(120));
    const PrimitiveSpec& leg_j2 = Spec("PRM:/r4/c1/c2-Joint2:j2");
    EXPECT_EQ(leg_j2.limits.min, oradians(-11));
    EXPECT_EQ(leg_j2.limits.max, oradians(89));
    const PrimitiveSpec& leg_j3 = Spec("PRM:/r5/c1/c2/c3-Joint2:j3");
    EXPECT_EQ(leg_j3.limits.min, oradians(-27));
    EXPECT_EQ(leg_j3.limits.max, oradians(147));
    EXPECT_EQ(leg_j3.limits.mechanical_max, oradians(150));
    const PrimitiveSpec& tilt = Spec("PRM:/r1/c1-Joint2:j1");
    EXPECT_EQ(tilt.limits.min, oradians(-82));
    EXPECT_EQ(tilt.limits.max, oradians(43));
    const PrimitiveSpec& pan = Spec("PRM:/r1/c1/c2-Joint2:j2");
    EXPECT_EQ(pan.limits.min, oradians(-89.6));
    EXPECT_EQ(pan.limits.max, oradians(89.6));
    EXPECT_EQ(pan.limits.mechanical_max, oradians(92.6));
    const PrimitiveSpec& mouth = Spec("PRM:/r1/c1/c2/c3/c4-Joint2:j4");
    EXPECT_EQ(mouth.limits.min, oradians(-47));
    EXPECT_EQ(mouth.limits.max, oradians(-3));
    EXPECT_EQ(mouth.limits.mechanical_max, 0);
    const PrimitiveSpec& tail_tilt = Spec("PRM:/r6/c2-Joint2:j2");
    EXPECT_EQ(tail_tilt.limits.min, oradians(-22));
    EXPECT_EQ(tail_tilt.limits.max, oradians(22));
    // Every joint's stops are 3 degrees out; each bound is truncated to a
    // whole microradian on its own, so the difference may be one more.
    for (const PrimitiveSpec& spec : Ers210Primitives()) {
        if (!spec.has_limits) continue;
        EXPECT_LT(spec.limits.min, spec.limits.max) << spec.locator;
        EXPECT_NEAR(spec.limits.min - spec.limits.mechanical_min, oradians(3), 1) << spec.locator;
        EXPECT_NEAR(spec.limits.mechanical_max - spec.limits.max, oradians(3), 1) << spec.locator;
    }
}

TEST(Ers210TableTest, GainsAreThoseOfSection23) {
    const PrimitiveSpec& pan = Spec("PRM:/r1/c1/c2-Joint2:j2");
    EXPECT_EQ(pan.gains.p, 0x0D);
    EXPECT_EQ(pan.gains.i, 0x08);
    EXPECT_EQ(pan.gains.d, 0x0B);
    const PrimitiveSpec& leg_j3 = Spec("PRM:/r2/c1/c2/c3-Joint2:j3");
    EXPECT_EQ(leg_j3.gains.p, 0x23);
    EXPECT_EQ(leg_j3.gains.i, 0x04);
    EXPECT_EQ(leg_j3.gains.d, 0x05);
    const PrimitiveSpec& tail_pan = Spec("PRM:/r6/c1-Joint2:j1");
    EXPECT_EQ(tail_pan.gains.p, 0x0A);
    EXPECT_EQ(tail_pan.gains.i, 0x00);
    EXPECT_EQ(tail_pan.gains.d, 0x18);
    for (const PrimitiveSpec& spec : Ers210Primitives()) {
        if (!spec.has_gains) continue;
        EXPECT_EQ(spec.gains.p_shift, 0x0E) << spec.locator;
        EXPECT_EQ(spec.gains.i_shift, 0x02) << spec.locator;
        EXPECT_EQ(spec.gains.d_shift, 0x0F) << spec.locator;
    }
}

// ---------------------------------------------------------------------------
// OpenPrimitive and ClosePrimitive
// ---------------------------------------------------------------------------

TEST(OpenPrimitiveTest, EveryLocatorOpensWithAUniqueStableID) {
    std::set<OPrimitiveID> ids;
    for (const PrimitiveSpec& spec : Ers210Primitives()) {
        OPrimitiveID id = oprimitiveID_UNDEF;
        ASSERT_EQ(OPENR::OpenPrimitive(spec.locator, &id), oSUCCESS) << spec.locator;
        EXPECT_NE(id, oprimitiveID_UNDEF);
        EXPECT_NE(id, 0u);  // zero-filled command info never names a primitive
        EXPECT_TRUE(ids.insert(id).second) << spec.locator;
        // Opened again (another object, say): the same ID.
        OPrimitiveID again = oprimitiveID_UNDEF;
        EXPECT_EQ(OPENR::OpenPrimitive(spec.locator, &again), oSUCCESS);
        EXPECT_EQ(again, id);
        EXPECT_EQ(OPENR::ClosePrimitive(id), oSUCCESS);
        EXPECT_EQ(OPENR::ClosePrimitive(id), oSUCCESS);
        // Closed as often as opened: a third close has nothing to close.
        EXPECT_EQ(OPENR::ClosePrimitive(id), oINVALID_PRIMITIVE_ID) << spec.locator;
        // Reopened after closing: still the same ID.
        EXPECT_EQ(OPENR::OpenPrimitive(spec.locator, &again), oSUCCESS);
        EXPECT_EQ(again, id);
        EXPECT_EQ(OPENR::ClosePrimitive(id), oSUCCESS);
    }
    EXPECT_EQ(ids.size(), Ers210Primitives().size);
}

TEST(OpenPrimitiveTest, UnknownLocatorsAreNotFound) {
    const char* const kUnknown[] = {
        "",
        "PRM:/r1/c1-Joint2:j9",
        "prm:/r1/c1-Joint2:j1",   // locators are case-sensitive
        "PRM:/r1/c1-Joint2:j1 ",  // exact match only
        "PRM:/r1/c1-Joint2",
        "RPM:/r6/l1-LED2:l1",  // the manual's misprint of the tail light
        "PRM:/r1/c1/c2/c3/c4-Joint2:j4/x",
    };
    for (const char* locator : kUnknown) {
        OPrimitiveID id = 5;
        EXPECT_EQ(OPENR::OpenPrimitive(locator, &id), oNOT_FOUND) << locator;
        EXPECT_EQ(id, oprimitiveID_UNDEF) << locator;
    }
}

TEST(OpenPrimitiveTest, NullArgumentsAreInvalid) {
    OPrimitiveID id = 5;
    EXPECT_EQ(OPENR::OpenPrimitive(NULL, &id), oINVALID_ARG);
    EXPECT_EQ(id, oprimitiveID_UNDEF);
    EXPECT_EQ(OPENR::OpenPrimitive("PRM:/r1/c1-Joint2:j1", NULL), oINVALID_ARG);
}

TEST(OpenPrimitiveTest, ClosingAnUnknownOrUnopenedIDFails) {
    EXPECT_EQ(OPENR::ClosePrimitive(oprimitiveID_UNDEF), oINVALID_PRIMITIVE_ID);
    EXPECT_EQ(OPENR::ClosePrimitive(0), oINVALID_PRIMITIVE_ID);
    EXPECT_EQ(OPENR::ClosePrimitive(1000), oINVALID_PRIMITIVE_ID);
    EXPECT_EQ(OPENR::ClosePrimitive((OPrimitiveID)Ers210Primitives().size + 1),
              oINVALID_PRIMITIVE_ID);
    // A known ID nobody has opened.
    OPrimitiveID id = oprimitiveID_UNDEF;
    ASSERT_EQ(OPENR::OpenPrimitive("PRM:/a3-Sensor:a3", &id), oSUCCESS);
    ASSERT_EQ(OPENR::ClosePrimitive(id), oSUCCESS);
    EXPECT_EQ(OPENR::ClosePrimitive(id), oINVALID_PRIMITIVE_ID);
}

TEST(OpenPrimitiveTest, IDsFollowTheTableOrder) {
    const PrimitiveTable table = Ers210Primitives();
    for (size_t n = 0; n < table.size; ++n) {
        OPrimitiveID id = oprimitiveID_UNDEF;
        ASSERT_EQ(OPENR::OpenPrimitive(table[n].locator, &id), oSUCCESS);
        EXPECT_EQ(id, openr::body::PrimitiveIDOfIndex(n));
        EXPECT_EQ(openr::body::IndexOfPrimitiveID(table, id), (int)n);
        EXPECT_EQ(OPENR::ClosePrimitive(id), oSUCCESS);
    }
}

// ---------------------------------------------------------------------------
// Command vectors
// ---------------------------------------------------------------------------

// Command vectors live in the active kernel's shared memory.
class CommandVectorTest : public ::testing::Test {
protected:
    void SetUp() override { aperios::SetActiveKernel(&kernel); }
    void TearDown() override { aperios::SetActiveKernel(nullptr); }

    aperios::Kernel kernel;
};

TEST_F(CommandVectorTest, LayoutIsHeaderThenInfoThenData) {
    const size_t n = 18;
    MemoryRegionID mem = 0;
    OCommandVectorData* vec = NULL;
    ASSERT_EQ(OPENR::NewCommandVectorData(n, &mem, &vec), oSUCCESS);
    ASSERT_NE(vec, static_cast<OCommandVectorData*>(NULL));
    EXPECT_NE(mem, 0u);

    void* base = NULL;
    ASSERT_EQ(AttachMemoryRegion(mem, MEMPROTINFO_RW, &base), sSUCCESS);
    EXPECT_EQ(base, static_cast<void*>(vec));

    const ODataVectorInfo& header = vec->vectorInfo;
    const size_t info_offset = 192;
    const size_t data_offset = info_offset + n * sizeof(OCommandInfo);
    EXPECT_EQ(header.memRegionID, mem);
    EXPECT_EQ(header.physAddr, 0u);
    EXPECT_EQ(header.offset, 0u);
    EXPECT_EQ(header.totalSize, data_offset + n * sizeof(OCommandData));
    EXPECT_EQ(header.totalSize, 192u + 18u * (32u + 128u));
    EXPECT_EQ(header.type, odataCOMMAND_VECTOR);
    EXPECT_EQ(header.infoOffset, info_offset);
    EXPECT_EQ(header.infoSize, sizeof(OCommandInfo));
    EXPECT_EQ(header.maxNumData, n);
    EXPECT_EQ(header.numData, 0u);  // Level2 p.68
    EXPECT_EQ(header.syncKey, ovrsynckeyUNDEF);
    EXPECT_EQ(header.wait, 0u);

    byte* const start = reinterpret_cast<byte*>(vec);
    for (size_t i = 0; i < n; ++i) {
        OCommandInfo* info = vec->GetInfo((int)i);
        EXPECT_EQ(reinterpret_cast<byte*>(info), start + info_offset + i * sizeof(OCommandInfo));
        EXPECT_EQ(info->dataOffset, data_offset + i * sizeof(OCommandData));
        EXPECT_EQ(info->frameSize, 8u);
        EXPECT_EQ(info->dataSize, 128u);
        EXPECT_EQ(info->primitiveID, oprimitiveID_UNDEF);
        EXPECT_EQ(reinterpret_cast<byte*>(vec->GetData((int)i)),
                  start + data_offset + i * sizeof(OCommandData));
    }
    // The last element's data ends where the vector does.
    EXPECT_EQ(reinterpret_cast<byte*>(vec->GetData((int)n - 1)) + sizeof(OCommandData),
              start + header.totalSize);

    // Filled the way the samples fill it: writing every element's frames
    // stays inside the region and leaves the records intact.
    OPrimitiveID tilt = oprimitiveID_UNDEF;
    ASSERT_EQ(OPENR::OpenPrimitive("PRM:/r1/c1-Joint2:j1", &tilt), oSUCCESS);
    for (size_t i = 0; i < n; ++i) {
        vec->GetInfo((int)i)->Set(odataJOINT_COMMAND2, tilt, ocommandMAX_FRAMES);
        OJointCommandValue2* frames = reinterpret_cast<OJointCommandValue2*>(vec->GetData((int)i));
        for (size_t f = 0; f < ocommandMAX_FRAMES; ++f) frames[f].value = (slongword)(i * 100 + f);
    }
    for (size_t i = 0; i < n; ++i) {
        EXPECT_EQ(vec->GetInfo((int)i)->dataOffset, data_offset + i * sizeof(OCommandData));
        EXPECT_EQ(vec->GetInfo((int)i)->numFrames, ocommandMAX_FRAMES);
        const OJointCommandValue2* frames =
            reinterpret_cast<const OJointCommandValue2*>(vec->GetData((int)i));
        EXPECT_EQ(frames[ocommandMAX_FRAMES - 1].value, (slongword)(i * 100 + 15));
    }
    EXPECT_EQ(OPENR::ClosePrimitive(tilt), oSUCCESS);

    vec->SetNumData(5);
    EXPECT_EQ(vec->vectorInfo.numData, 5u);
    EXPECT_EQ(vec->vectorInfo.maxNumData, n);

    EXPECT_EQ(OPENR::DeleteCommandVectorData(mem), oSUCCESS);
    EXPECT_EQ(AttachMemoryRegion(mem, MEMPROTINFO_RW, &base), sINVALIDSHAREDMEMID);
    // Deleted once: a second delete has nothing to free.
    EXPECT_EQ(OPENR::DeleteCommandVectorData(mem), oFAIL);
}

TEST_F(CommandVectorTest, EachVectorGetsItsOwnRegion) {
    MemoryRegionID a = 0, b = 0;
    OCommandVectorData* va = NULL;
    OCommandVectorData* vb = NULL;
    ASSERT_EQ(OPENR::NewCommandVectorData(1, &a, &va), oSUCCESS);
    ASSERT_EQ(OPENR::NewCommandVectorData(3, &b, &vb), oSUCCESS);
    EXPECT_NE(a, b);
    EXPECT_NE(va, vb);
    EXPECT_EQ(va->vectorInfo.totalSize, 192u + 32u + 128u);
    EXPECT_EQ(va->GetInfo(0)->dataOffset, 192u + 32u);
    EXPECT_EQ(vb->vectorInfo.maxNumData, 3u);
    EXPECT_EQ(OPENR::DeleteCommandVectorData(a), oSUCCESS);
    EXPECT_EQ(vb->vectorInfo.memRegionID, b);  // untouched by the other's delete
    EXPECT_EQ(OPENR::DeleteCommandVectorData(b), oSUCCESS);
}

TEST_F(CommandVectorTest, BadArgumentsGiveTheDocumentedErrors) {
    MemoryRegionID mem = 7;
    OCommandVectorData* vec = reinterpret_cast<OCommandVectorData*>(&mem);
    EXPECT_EQ(OPENR::NewCommandVectorData(0, &mem, &vec), oINVALID_ARG);
    EXPECT_EQ(mem, 0u);
    EXPECT_EQ(vec, static_cast<OCommandVectorData*>(NULL));
    EXPECT_EQ(OPENR::NewCommandVectorData(16, NULL, &vec), oINVALID_ARG);
    EXPECT_EQ(OPENR::NewCommandVectorData(16, &mem, NULL), oINVALID_ARG);
    // More than could ever be reserved: the manual's one failure, oNO_MEMORY.
    mem = 7;
    EXPECT_EQ(OPENR::NewCommandVectorData((size_t)-1, &mem, &vec), oNO_MEMORY);
    EXPECT_EQ(mem, 0u);
    EXPECT_EQ(vec, static_cast<OCommandVectorData*>(NULL));
    EXPECT_EQ(OPENR::NewCommandVectorData(1025, &mem, &vec), oNO_MEMORY);
    ASSERT_EQ(OPENR::NewCommandVectorData(1024, &mem, &vec), oSUCCESS);
    EXPECT_EQ(OPENR::DeleteCommandVectorData(mem), oSUCCESS);

    // Deleting what is not a command vector fails (Level2 p.68: oFAIL) and
    // leaves the region alone.
    EXPECT_EQ(OPENR::DeleteCommandVectorData(0), oFAIL);
    EXPECT_EQ(OPENR::DeleteCommandVectorData(12345), oFAIL);
    MemoryRegionID other = 0;
    void* other_base = NULL;
    ASSERT_EQ(NewSharedMemoryRegion(64, MEMPROTINFO_RW, &other, &other_base), sSUCCESS);
    EXPECT_EQ(OPENR::DeleteCommandVectorData(other), oFAIL);
    void* base = NULL;
    EXPECT_EQ(AttachMemoryRegion(other, MEMPROTINFO_RW, &base), sSUCCESS);
    EXPECT_EQ(DeleteSharedMemoryRegion(other), sSUCCESS);
}

TEST_F(CommandVectorTest, ARegionFreedElsewhereIsNotFreedAgain) {
    MemoryRegionID mem = 0;
    OCommandVectorData* vec = NULL;
    ASSERT_EQ(OPENR::NewCommandVectorData(2, &mem, &vec), oSUCCESS);
    ASSERT_EQ(DeleteSharedMemoryRegion(mem), sSUCCESS);
    EXPECT_EQ(OPENR::DeleteCommandVectorData(mem), oFAIL);
}

TEST(CommandVectorWithoutKernelTest, NoKernelMeansNoMemory) {
    MemoryRegionID mem = 7;
    OCommandVectorData* vec = NULL;
    EXPECT_EQ(OPENR::NewCommandVectorData(4, &mem, &vec), oNO_MEMORY);
    EXPECT_EQ(mem, 0u);
    EXPECT_EQ(vec, static_cast<OCommandVectorData*>(NULL));
    EXPECT_EQ(OPENR::DeleteCommandVectorData(1), oFAIL);
}

}  // namespace
