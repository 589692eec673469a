// Tests OVirtualRobotComm's effector: vectors play in 8 ms frames and the
// effector asks for the next one when the frames it received have been
// played (a subject may keep a second one waiting); Joint3 values last 128 ms and LED2 values their
// period; joint targets are clipped to the software limits; commands it
// cannot play are skipped and the rest plays on.
#include <MCOOP.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/OSubject.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <memory>
#include <vector>

#include "aperios/kernel.h"
#include "body/virtual_robot.h"

namespace {

using aperios::Kernel;
using aperios::Micros;
using openr::body::EffectorEvent;
using openr::body::VirtualRobot;

const Selector CONTROL = 4, READY = 5;

// A motion object: a subject wired to the effector, sending a prepared vector
// whenever the effector asserts ready.
class EffectorTest : public ::testing::Test {
protected:
    static EffectorTest* self;

    void SetUp() override {
        self = this;
        aperios::SetActiveKernel(&kernel);
        motion = kernel.AddObject("motion", "<test>");
        kernel.SetEntry(motion, CONTROL, Control, "Control");
        kernel.SetEntry(motion, READY, Ready, "Ready");
        subject = std::make_unique<OSubject>();
        subject->SetReadyEntry(OServiceEntry(motion, READY));
        robot = std::make_unique<VirtualRobot>(kernel);
        robot_oid = robot->Install();
        robot->SetEventSink([this](const EffectorEvent& e) { events.push_back(e); });
        ASSERT_EQ(OPENR::OpenPrimitive("PRM:/r1/c1/c2-Joint2:j2", &pan), oSUCCESS);
        ASSERT_EQ(OPENR::OpenPrimitive("PRM:/r1/c1/c2/c3/l1-LED2:l1", &led), oSUCCESS);
        ASSERT_EQ(OPENR::OpenPrimitive("PRM:/r1/c1/c2/c3/e1-Joint3:j5", &ear), oSUCCESS);
        OConnectMessage connect(oconnectcmdCONNECT);
        connect.entry = OServiceEntry(motion, CONTROL);
        std::snprintf(connect.subName, sizeof(connect.subName), "Motion.Move.OCommandVectorData.S");
        auto effector = kernel.FindService("OVirtualRobotComm.Effector.OCommandVectorData.O");
        ASSERT_TRUE(effector.has_value());
        kernel.Call(effector->oid, effector->selector, &connect, sizeof(connect), nullptr, 0);
        ASSERT_EQ(subject->NumberOfObservers(), 1);
    }
    void TearDown() override {
        robot.reset();
        subject.reset();
        for (RCRegion* r : regions) r->RemoveReference();
        for (auto& v : vectors) OPENR::DeleteCommandVectorData(v.first);
        aperios::SetActiveKernel(nullptr);
    }

    static void Control(void* msg) {
        self->subject->ControlHandler(*static_cast<OControlMessage*>(msg));
    }
    static void Ready(void* msg) {
        auto* m = static_cast<OReadyMessage*>(msg);
        self->subject->ReadyHandler(*m);
        if (m->command != objcommCMD_ASSERT_READY) return;
        self->ready_at.push_back(self->kernel.Now());
        if (self->on_ready) {
            self->on_ready();
            return;
        }
        if (self->next < self->regions.size()) {
            self->subject->SetData(self->regions[self->next++]);
            self->subject->NotifyObservers();
        }
    }

    // A vector with one element; fill gets its info and data.
    template <class Fill>
    void AddVector(Fill fill) {
        MemoryRegionID id;
        OCommandVectorData* v = nullptr;
        ASSERT_EQ(OPENR::NewCommandVectorData(2, &id, &v), oSUCCESS);
        v->SetNumData(1);
        fill(v);
        vectors.push_back({id, v});
        regions.push_back(new RCRegion(id, 0, v, v->vectorInfo.totalSize));
    }

    void AddPan(int frames, slongword value) {
        AddVector([&](OCommandVectorData* v) {
            v->GetInfo(0)->Set(odataJOINT_COMMAND2, pan, frames);
            auto* jv = reinterpret_cast<OJointCommandValue2*>(v->GetData(0));
            for (int f = 0; f < frames; ++f) jv[f].value = value + f;
        });
    }

    void StartRobot() {
        OReasonMessage start(oreasonBOOT);
        kernel.Call(robot_oid, oentrySTART, &start, sizeof(start), nullptr, 0);
    }

    std::vector<Micros> TimesOf(OPrimitiveID id) {
        std::vector<Micros> t;
        for (const auto& e : events) {
            if (e.primitive == id) t.push_back(e.at);
        }
        return t;
    }

    Kernel kernel{aperios::KernelOptions{10}};
    OID motion, robot_oid;
    std::unique_ptr<OSubject> subject;
    std::unique_ptr<VirtualRobot> robot;
    OPrimitiveID pan = 0, led = 0, ear = 0;
    std::vector<std::pair<MemoryRegionID, OCommandVectorData*>> vectors;
    std::vector<RCRegion*> regions;
    std::size_t next = 0;
    std::vector<Micros> ready_at;
    std::vector<EffectorEvent> events;
    std::function<void()> on_ready;  // replaces the one-vector-per-ready motion
};

EffectorTest* EffectorTest::self = nullptr;

TEST_F(EffectorTest, FramesPlayEvery8msAndReadyComesWhenAVectorHasPlayed) {
    for (int i = 0; i < 4; ++i) AddPan(16, 1000 * i);
    StartRobot();
    kernel.RunUntil(600000);
    // Asked at start, then each time a 16-frame vector (128 ms) has played;
    // the next vector arrives before the next frame, so the motion has no gap.
    ASSERT_GE(ready_at.size(), 5u);
    EXPECT_LT(ready_at[0], 1000);
    for (std::size_t i = 1; i < 5; ++i) {
        EXPECT_EQ(ready_at[i] / 8000, static_cast<Micros>(16 * i)) << i;
    }
    std::vector<Micros> t = TimesOf(pan);
    ASSERT_EQ(t.size(), 64u);  // four vectors of 16 frames
    for (std::size_t i = 1; i < t.size(); ++i) EXPECT_EQ(t[i] - t[i - 1], 8000) << i;
    EXPECT_EQ(robot->Output(pan).value(), 3000 + 15);
}

TEST_F(EffectorTest, RegionsComeBackAfterPlaying) {
    AddPan(16, 0);
    AddPan(16, 0);
    StartRobot();
    kernel.RunUntil(100000);
    EXPECT_GT(regions[0]->NumberOfReference(), 1);  // still playing
    kernel.RunUntil(400000);
    EXPECT_EQ(regions[0]->NumberOfReference(), 1);  // free for reuse
    EXPECT_EQ(regions[1]->NumberOfReference(), 1);
}

// Sony's MoNet primes two vectors at every change of motion and then sends
// one per ready, from a pool of four regions that it reuses when free. The
// effector double-buffers: with two vectors in hand it asks for no more, so
// however often a subject primes, no more than two wait and the pool never
// runs dry.
TEST_F(EffectorTest, PrimingAgainAndAgainKeepsAtMostTwoVectorsInHand) {
    for (int i = 0; i < 4; ++i) AddPan(4, 1000 * i);
    int readies = 0;
    int dry = 0;
    auto send_free = [&] {
        for (RCRegion* r : regions) {
            if (r->NumberOfReference() == 1) {
                subject->SetData(r);
                return;
            }
        }
        ++dry;
    };
    on_ready = [&] {
        ++readies;
        send_free();
        if (readies % 5 == 1) send_free();  // prime a second one now and then
        subject->NotifyObservers();
    };
    StartRobot();
    kernel.RunUntil(2000000);
    EXPECT_EQ(dry, 0);
    EXPECT_GT(readies, 40);
    // Every frame of the run played: the motion never starved.
    std::vector<Micros> t = TimesOf(pan);
    ASSERT_GT(t.size(), 200u);
    for (std::size_t i = 1; i < t.size(); ++i) ASSERT_EQ(t[i] - t[i - 1], 8000) << i;
}

TEST_F(EffectorTest, JointTargetsAreClippedToTheSoftwareLimits) {
    AddPan(1, oradians(120));  // the pan limit is 89.6 degrees
    StartRobot();
    kernel.RunUntil(50000);
    ASSERT_TRUE(robot->Output(pan).has_value());
    EXPECT_NEAR(*robot->Output(pan), oradians(89.6), 20);
}

TEST_F(EffectorTest, LedValuesHoldForTheirPeriod) {
    auto blink = [&](OCommandVectorData* v) {
        v->GetInfo(0)->Set(odataLED_COMMAND2, led, 2);
        auto* lv = reinterpret_cast<OLEDCommandValue2*>(v->GetData(0));
        lv[0].led = oledON;
        lv[0].period = 64;
        lv[1].led = oledOFF;
        lv[1].period = 64;
    };
    AddVector(blink);
    AddVector(blink);
    StartRobot();
    kernel.RunUntil(2100000);
    std::vector<Micros> t = TimesOf(led);
    ASSERT_EQ(t.size(), 4u);
    for (std::size_t i = 1; i < t.size(); ++i) EXPECT_EQ(t[i] - t[i - 1], 64 * 8000);  // 512 ms
    EXPECT_EQ(robot->Output(led).value(), static_cast<slongword>(oledOFF));
    // A vector lasts its 128 frames: the effector asked again then.
    ASSERT_GE(ready_at.size(), 3u);
    EXPECT_EQ(ready_at[1] / 8000, 128);
    EXPECT_EQ(ready_at[2] / 8000, 256);
}

TEST_F(EffectorTest, EarValuesLast128ms) {
    AddVector([&](OCommandVectorData* v) {
        v->GetInfo(0)->Set(odataJOINT_COMMAND3, ear, 2);
        auto* ev = reinterpret_cast<OJointCommandValue3*>(v->GetData(0));
        ev[0].value = ojoint3_STATE1;
        ev[1].value = ojoint3_STATE0;
    });
    StartRobot();
    kernel.RunUntil(1000000);
    std::vector<Micros> t = TimesOf(ear);
    ASSERT_EQ(t.size(), 2u);
    EXPECT_EQ(t[1] - t[0], 128000);
}

TEST_F(EffectorTest, CommandsItCannotPlayAreSkippedAndTheRestPlays) {
    AddVector([&](OCommandVectorData* v) {
        v->SetNumData(2);
        v->GetInfo(0)->Set(odataJOINT_COMMAND2, 9999, 4);  // no such primitive
        v->GetInfo(1)->Set(odataJOINT_COMMAND2, pan, 4);
    });
    AddVector([&](OCommandVectorData* v) {
        v->GetInfo(0)->Set(odataJOINT_COMMAND2, pan, 17);  // more than 16 frames
    });
    AddVector([&](OCommandVectorData* v) {
        v->GetInfo(0)->Set(odataLED_COMMAND2, pan, 1);  // LED data for a joint
    });
    AddPan(2, 500);
    StartRobot();
    kernel.RunUntil(1000000);
    std::vector<Micros> t = TimesOf(pan);
    EXPECT_EQ(t.size(), 4u + 2u);  // the good element of the first vector, and the last vector
    EXPECT_EQ(robot->Output(pan).value(), 501);
    EXPECT_EQ(next, regions.size());  // every vector was taken; the run went on
}

// One element of a vector may be wrong while the others are right: only the
// right ones play, and the wrong one never reaches its primitive.
TEST_F(EffectorTest, AWrongElementIsSkippedWithinAVector) {
    AddVector([&](OCommandVectorData* v) {
        v->SetNumData(2);
        v->GetInfo(0)->Set(odataJOINT_COMMAND2, led, 4);  // joint data for an LED
        v->GetInfo(1)->Set(odataJOINT_COMMAND2, pan, 4);
        auto* jv = reinterpret_cast<OJointCommandValue2*>(v->GetData(1));
        for (int f = 0; f < 4; ++f) jv[f].value = 700;
    });
    StartRobot();
    kernel.RunUntil(100000);
    EXPECT_EQ(TimesOf(pan).size(), 4u);
    EXPECT_TRUE(TimesOf(led).empty());
    EXPECT_FALSE(robot->Output(led).has_value());
}

}  // namespace
