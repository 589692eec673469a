// Tests OVirtualRobotComm.FbkImageSensor's timing and regions: an image
// every 40 ms (every fifth 8 ms motion frame) numbered on the counter the
// sensor vectors share; no work without an observer; an observer that keeps
// every image makes the camera skip frames until it lets one go.
#include <OPENR/OObserver.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "aperios/kernel.h"
#include "body/image_sensor.h"
#include "body/virtual_robot.h"

namespace {

using aperios::Micros;
using openr::body::ImageSource;

const Selector CONNECT = 4, NOTIFY = 5;

// Writes the frame number into every layer's info and counts its calls.
class CountingSource : public ImageSource {
public:
    explicit CountingSource(int* calls) : m_calls(calls) {}
    std::size_t VectorSize() const override { return 4096; }
    void Capture(Micros, longword frame, OFbkImageVectorData* vector) override {
        ++*m_calls;
        vector->vectorInfo.numData = 4;
        for (int i = 0; i < 4; ++i) vector->GetInfo(i)->frameNumber = frame;
    }

private:
    int* m_calls;
};

class ImageSensorTest : public ::testing::Test {
protected:
    static ImageSensorTest* self;

    void SetUp() override {
        self = this;
        aperios::SetActiveKernel(&kernel);
        me = kernel.AddObject("camera-user", "<test>");
        kernel.SetEntry(me, CONNECT, Connect, "Connect");
        kernel.SetEntry(me, NOTIFY, Notify, "Notify");
        observer = std::make_unique<OObserver>();
        observer->SetNotifyEntry(OServiceEntry(me, NOTIFY));
        robot = std::make_unique<openr::body::VirtualRobot>(kernel);
        robot_oid = robot->Install();
        robot->SetImageSource(std::make_unique<CountingSource>(&calls));
    }
    void TearDown() override {
        for (RCRegion* r : kept) r->RemoveReference();
        robot.reset();
        observer.reset();
        aperios::SetActiveKernel(nullptr);
    }
    void ConnectAndStart() {
        auto camera = kernel.FindService("OVirtualRobotComm.FbkImageSensor.OFbkImageVectorData.S");
        ASSERT_TRUE(camera.has_value());
        OConnectMessage connect(oconnectcmdCONNECT);
        connect.entry = *camera;
        std::snprintf(connect.subName, sizeof(connect.subName), "%s",
                      "OVirtualRobotComm.FbkImageSensor.OFbkImageVectorData.S");
        kernel.Call(me, CONNECT, &connect, sizeof(connect), nullptr, 0);
        ASSERT_EQ(observer->NumberOfSubjects(), 1);
        Start();
        observer->AssertReady();
    }
    void Start() {
        OReasonMessage start(oreasonBOOT);
        kernel.Call(robot_oid, oentrySTART, &start, sizeof(start), nullptr, 0);
    }

    static void Connect(void* msg) {
        self->observer->ConnectHandler(*static_cast<OConnectMessage*>(msg));
    }
    static void Notify(void* msg) {
        ONotifyEvent event;
        self->observer->NotifyHandler(*static_cast<ONotifyMessage*>(msg), &event);
        RCRegion* region = event.RCData(0);
        auto* v = reinterpret_cast<OFbkImageVectorData*>(region->Base());
        self->times.push_back(self->kernel.Now());
        self->frames.push_back(v->GetInfo(0)->frameNumber);
        if (self->keep_images) {
            region->AddReference();
            self->kept.push_back(region);
        }
        self->observer->AssertReady(event.SenderID());
    }

    aperios::Kernel kernel{aperios::KernelOptions{10}};
    OID me, robot_oid;
    std::unique_ptr<OObserver> observer;
    std::unique_ptr<openr::body::VirtualRobot> robot;
    int calls = 0;
    bool keep_images = false;
    std::vector<RCRegion*> kept;
    std::vector<Micros> times;
    std::vector<longword> frames;
};

ImageSensorTest* ImageSensorTest::self = nullptr;

TEST_F(ImageSensorTest, AnImageEvery40msOnTheMotionFrameCounter) {
    ConnectAndStart();
    kernel.RunUntil(1010000);
    ASSERT_EQ(frames.size(), 25u);  // 25 fps
    for (std::size_t i = 0; i < frames.size(); ++i) {
        EXPECT_EQ(frames[i], 5 * (i + 1)) << i;  // frames 5, 10, 15, ...
        EXPECT_EQ(times[i] / 1000, static_cast<Micros>(40 * (i + 1))) << i;
    }
}

TEST_F(ImageSensorTest, NothingIsMadeWithoutAnObserver) {
    Start();
    kernel.RunUntil(1000000);
    EXPECT_EQ(calls, 0);
}

TEST_F(ImageSensorTest, AnObserverKeepingEveryImageMakesTheCameraSkipFrames) {
    keep_images = true;
    ConnectAndStart();
    kernel.RunUntil(1000000);
    // Four regions, all kept: four images arrive, then frames are skipped.
    EXPECT_EQ(frames.size(), 4u);
    EXPECT_EQ(calls, 4);
    keep_images = false;
    kept.back()->RemoveReference();
    kept.pop_back();
    kernel.RunUntil(1100000);
    ASSERT_GT(frames.size(), 4u);  // the camera goes on with the freed region
    EXPECT_EQ(frames[4] % 5, 0u);
}

}  // namespace
