// Tests OVirtualRobotComm's sensor frames: a notify every 32 ms carrying the
// 31 ERS-210 sensors in the Model Information's order, four 8 ms frames each,
// numbered on the motion-frame counter; joints read their servos, the
// accelerometer reads the floor's push as the stance tilts the body;
// GetSensorValue reads the same sensors.
#include <OPENR/OObserver.h>
#include <OPENR/OPENRAPI.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "aperios/kernel.h"
#include "body/ers210_primitives.h"
#include "body/joints.h"
#include "body/sensors.h"
#include "body/virtual_robot.h"

namespace {

using aperios::Micros;

const Selector CONNECT = 4, NOTIFY = 5;

struct Frame {
    Micros at;
    std::vector<OPrimitiveID> ids;
    std::vector<longword> first_frames;
    std::vector<longword> num_frames;
    slongword pan_last;  // pan's value in the last frame
    slongword accel_z;
};

class SensorFramesTest : public ::testing::Test {
protected:
    static SensorFramesTest* self;

    void SetUp() override {
        self = this;
        aperios::SetActiveKernel(&kernel);
        me = kernel.AddObject("sensors", "<test>");
        kernel.SetEntry(me, CONNECT, Connect, "Connect");
        kernel.SetEntry(me, NOTIFY, Notify, "Notify");
        observer = std::make_unique<OObserver>();
        observer->SetNotifyEntry(OServiceEntry(me, NOTIFY));
        robot = std::make_unique<openr::body::VirtualRobot>(kernel);
        OID robot_oid = robot->Install();
        auto sensor = kernel.FindService("OVirtualRobotComm.Sensor.OSensorFrameVectorData.S");
        ASSERT_TRUE(sensor.has_value());
        OConnectMessage connect(oconnectcmdCONNECT);
        connect.entry = *sensor;
        std::snprintf(connect.subName, sizeof(connect.subName), "%s",
                      "OVirtualRobotComm.Sensor.OSensorFrameVectorData.S");
        kernel.Call(me, CONNECT, &connect, sizeof(connect), nullptr, 0);
        ASSERT_EQ(observer->NumberOfSubjects(), 1);
        ASSERT_EQ(OPENR::OpenPrimitive("PRM:/r1/c1/c2-Joint2:j2", &pan), oSUCCESS);
        OReasonMessage start(oreasonBOOT);
        kernel.Call(robot_oid, oentrySTART, &start, sizeof(start), nullptr, 0);
        observer->AssertReady();
    }
    void TearDown() override {
        robot.reset();
        observer.reset();
        aperios::SetActiveKernel(nullptr);
    }

    static void Connect(void* msg) {
        self->observer->ConnectHandler(*static_cast<OConnectMessage*>(msg));
    }
    static void Notify(void* msg) {
        ONotifyEvent event;
        self->observer->NotifyHandler(*static_cast<ONotifyMessage*>(msg), &event);
        auto* v = reinterpret_cast<OSensorFrameVectorData*>(event.RCData(0)->Base());
        Frame f{self->kernel.Now(), {}, {}, {}, 0, 0};
        for (longword i = 0; i < v->vectorInfo.numData; ++i) {
            OSensorFrameInfo* info = v->GetInfo(static_cast<int>(i));
            f.ids.push_back(info->primitiveID);
            f.first_frames.push_back(info->frameNumber);
            f.num_frames.push_back(info->numFrames);
            OSensorFrameData* data = v->GetData(static_cast<int>(i));
            if (info->primitiveID == self->pan) {
                OJointValue joint;
                std::memcpy(static_cast<void*>(&joint), &data->frame[3], sizeof(joint));
                f.pan_last = joint.value;
            }
            if (i == 30) f.accel_z = data->frame[0].value;
        }
        self->frames.push_back(f);
        if (self->answer) self->observer->AssertReady();
    }

    aperios::Kernel kernel{aperios::KernelOptions{10}};
    OID me;
    std::unique_ptr<OObserver> observer;
    std::unique_ptr<openr::body::VirtualRobot> robot;
    OPrimitiveID pan = 0;
    std::vector<Frame> frames;
    bool answer = true;  // assert again after each notify
};

SensorFramesTest* SensorFramesTest::self = nullptr;

TEST_F(SensorFramesTest, EveryThirtyTwoMillisecondsFourFrames) {
    kernel.RunUntil(32000 * 10 + 1000);
    ASSERT_EQ(frames.size(), 10u);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        EXPECT_EQ(frames[i].at / 1000, static_cast<Micros>(32 * (i + 1))) << i;
        EXPECT_EQ(frames[i].first_frames[0], 1 + 4 * i);  // the 8 ms counter
        EXPECT_EQ(frames[i].num_frames[0], 4u);
    }
}

TEST_F(SensorFramesTest, ThirtyOneSensorsInTheModelInformationsOrder) {
    kernel.RunUntil(40000);
    ASSERT_EQ(frames.size(), 1u);
    ASSERT_EQ(frames[0].ids.size(), 31u);
    openr::body::PrimitiveTable table = openr::body::Ers210Primitives();
    const char* const ORDER[] = {"PRM:/r1/c1-Joint2:j1", "PRM:/r1/c1/c2-Joint2:j2",
                                 "PRM:/r1/c1/c2/c3-Joint2:j3"};
    for (int k = 0; k < 3; ++k) {
        int index = openr::body::FindPrimitive(table, ORDER[k]);
        EXPECT_EQ(frames[0].ids[k], openr::body::PrimitiveIDOfIndex(index)) << ORDER[k];
    }
    int accel_z = openr::body::FindPrimitive(table, "PRM:/a3-Sensor:a3");
    EXPECT_EQ(frames[0].ids[30], openr::body::PrimitiveIDOfIndex(accel_z));
    // Standing on straight legs the body pitches 0.46 degrees nose-down (the
    // hind legs are 1 mm longer): a3 reads g cos(pitch).
    EXPECT_NEAR(frames[0].accel_z, openr::body::GRAVITY_UM_S2, 1000);
    EXPECT_LT(frames[0].accel_z, openr::body::GRAVITY_UM_S2);
}

TEST_F(SensorFramesTest, JointsReadTheirServos) {
    openr::body::ProcessJoints().MoveByHand(pan, 123456);
    kernel.RunUntil(33000);
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0].pan_last, 123456);
    OSensorValue v;
    ASSERT_EQ(OPENR::GetSensorValue(pan, &v), oSUCCESS);
    EXPECT_EQ(v.value, 123456);
    openr::body::ProcessJoints().MoveByHand(pan, 0);
}

TEST_F(SensorFramesTest, OnlyTheNewestVectorWaitsForASlowObserver) {
    answer = false;
    kernel.RunUntil(33000);
    ASSERT_EQ(frames.size(), 1u);
    frames.clear();
    kernel.RunUntil(33000 + 32000 * 3);
    EXPECT_TRUE(frames.empty());  // not asserted: nothing sent
    observer->AssertReady();
    kernel.Drain();
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(frames[0].first_frames[0], 13u);  // the newest of the three waiting
}

}  // namespace
