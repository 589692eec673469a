// Tests the subject/observer handshake of libObjectComm, rule by rule, on a
// kernel pumped by hand: initial, asserted, sent and deasserted states; data
// kept until the first assert and dropped after a deassert; several data in
// one notify; SetData reference counting and region reuse; SetBufCtrlParam;
// AssertReady to one subject; several subjects on one observer.
#include <OPENR/OObserver.h>
#include <OPENR/OSubject.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "aperios/kernel.h"

namespace {

using aperios::Kernel;

const Selector CONTROL = 4, READY = 5, CONNECT = 6, NOTIFY = 7;

struct Delivery {
    int observer;
    std::vector<std::string> data;
    int num_notify;
    SubjectID sender;
};

// Two subject objects and two observer objects, wired by hand as the runner
// wires them from CONNECT.CFG.
class Handshake : public ::testing::Test {
protected:
    static Handshake* self;

    void SetUp() override {
        self = this;
        aperios::SetActiveKernel(&kernel);
        for (int i = 0; i < 2; ++i) {
            subject_oid[i] = kernel.AddObject("subject" + std::to_string(i), "<test>");
            kernel.SetEntry(subject_oid[i], CONTROL, i == 0 ? Control<0> : Control<1>, "Control");
            kernel.SetEntry(subject_oid[i], READY, i == 0 ? Ready<0> : Ready<1>, "Ready");
            subject[i] = std::make_unique<OSubject>();
            subject[i]->SetReadyEntry(OServiceEntry(subject_oid[i], READY));
        }
        for (int i = 0; i < 2; ++i) {
            observer_oid[i] = kernel.AddObject("observer" + std::to_string(i), "<test>");
            kernel.SetEntry(observer_oid[i], CONNECT, i == 0 ? Connect<0> : Connect<1>, "Connect");
            kernel.SetEntry(observer_oid[i], NOTIFY, i == 0 ? Notify<0> : Notify<1>, "Notify");
            observer[i] = std::make_unique<OObserver>();
            observer[i]->SetNotifyEntry(OServiceEntry(observer_oid[i], NOTIFY));
        }
    }
    void TearDown() override {
        observer[0].reset();
        observer[1].reset();
        subject[0].reset();
        subject[1].reset();
        aperios::SetActiveKernel(nullptr);
    }

    template <int I>
    static void Control(void* msg) {
        self->subject[I]->ControlHandler(*static_cast<OControlMessage*>(msg));
    }
    template <int I>
    static void Ready(void* msg) {
        auto* m = static_cast<OReadyMessage*>(msg);
        self->subject[I]->ReadyHandler(*m);
        self->ready_events.push_back(m->command);
    }
    template <int I>
    static void Connect(void* msg) {
        self->observer[I]->ConnectHandler(*static_cast<OConnectMessage*>(msg));
    }
    template <int I>
    static void Notify(void* msg) {
        ONotifyEvent event;
        event.SetIndex(I);
        self->observer[I]->NotifyHandler(*static_cast<ONotifyMessage*>(msg), &event);
        Delivery d{I, {}, event.NumOfNotify(), event.SenderID()};
        for (int k = 0; k < event.NumOfData(); ++k) {
            d.data.push_back(static_cast<const char*>(event.Data(k)));
        }
        self->deliveries.push_back(d);
        if (self->reassert) self->observer[I]->AssertReady();
    }

    void Wire(int s, int o) {
        OConnectMessage msg(oconnectcmdCONNECT);
        msg.entry = OServiceEntry(subject_oid[s], CONTROL);
        std::snprintf(msg.subName, sizeof(msg.subName), "S%d.Out.Text.S", s);
        kernel.Send(observer_oid[o], CONNECT, &msg, sizeof(msg));
        kernel.Drain();
    }

    void Put(int s, const char* text) { subject[s]->SetData(text, std::strlen(text) + 1); }

    Kernel kernel{aperios::KernelOptions{10}};
    OID subject_oid[2], observer_oid[2];
    std::unique_ptr<OSubject> subject[2];
    std::unique_ptr<OObserver> observer[2];
    std::vector<Delivery> deliveries;
    std::vector<ObjcommCommand> ready_events;
    bool reassert = false;
};

Handshake* Handshake::self = nullptr;

TEST_F(Handshake, ConnectingAddsTheObserverToTheSubject) {
    Wire(0, 0);
    EXPECT_EQ(subject[0]->NumberOfObservers(), 1);
    EXPECT_EQ(observer[0]->NumberOfSubjects(), 1);
    EXPECT_EQ(*observer[0]->begin(), subject[0]->GetID());
    EXPECT_EQ(subject[0]->ReadyStatus(observer[0]->GetID()), 0);  // initial
}

TEST_F(Handshake, DataIsKeptUntilTheFirstAssert) {
    Wire(0, 0);
    Put(0, "early");
    subject[0]->NotifyObservers();
    kernel.Drain();
    EXPECT_TRUE(deliveries.empty());
    observer[0]->AssertReady();
    kernel.Drain();
    ASSERT_EQ(deliveries.size(), 1u);
    EXPECT_EQ(deliveries[0].data, std::vector<std::string>{"early"});
}

TEST_F(Handshake, AnAssertedObserverGetsDataAtOnce) {
    Wire(0, 0);
    observer[0]->AssertReady();
    kernel.Drain();
    EXPECT_EQ(subject[0]->ReadyStatus(observer[0]->GetID()), 1);
    Put(0, "now");
    subject[0]->NotifyObservers();
    kernel.Drain();
    ASSERT_EQ(deliveries.size(), 1u);
    EXPECT_EQ(subject[0]->ReadyStatus(observer[0]->GetID()), 0);  // sent
}

TEST_F(Handshake, AfterASendDataWaitsForTheNextAssert) {
    Wire(0, 0);
    observer[0]->AssertReady();
    kernel.Drain();
    Put(0, "one");
    subject[0]->NotifyObservers();
    kernel.Drain();
    Put(0, "two");
    subject[0]->NotifyObservers();
    kernel.Drain();
    ASSERT_EQ(deliveries.size(), 1u);
    observer[0]->AssertReady();
    kernel.Drain();
    ASSERT_EQ(deliveries.size(), 2u);
    EXPECT_EQ(deliveries[1].data, std::vector<std::string>{"two"});
}

TEST_F(Handshake, DataIsDroppedAfterADeassert) {
    Wire(0, 0);
    observer[0]->DeassertReady();
    kernel.Drain();
    EXPECT_EQ(subject[0]->ReadyStatus(observer[0]->GetID()), -1);
    RCRegion* r = new RCRegion(8);
    subject[0]->SetData(r);
    EXPECT_EQ(r->NumberOfReference(), 2);
    subject[0]->NotifyObservers();
    EXPECT_EQ(r->NumberOfReference(), 1);
    observer[0]->AssertReady();
    kernel.Drain();
    EXPECT_TRUE(deliveries.empty());
    r->RemoveReference();
}

TEST_F(Handshake, DeassertDropsWhatWasQueued) {
    Wire(0, 0);
    Put(0, "queued");
    subject[0]->NotifyObservers();
    observer[0]->DeassertReady();
    kernel.Drain();
    observer[0]->AssertReady();
    kernel.Drain();
    EXPECT_TRUE(deliveries.empty());
}

TEST_F(Handshake, DefaultBufferKeepsOnlyTheNewestUnit) {
    Wire(0, 0);
    Put(0, "old");
    Put(0, "new");
    subject[0]->NotifyObservers();
    observer[0]->AssertReady();
    kernel.Drain();
    ASSERT_EQ(deliveries.size(), 1u);
    EXPECT_EQ(deliveries[0].data, std::vector<std::string>{"new"});
}

TEST_F(Handshake, SeveralDataInOneNotify) {
    observer[0]->SetBufCtrlParam(0, 1, 4);
    Wire(0, 0);
    observer[0]->AssertReady();
    kernel.Drain();
    Put(0, "a");
    Put(0, "b");
    subject[0]->NotifyObservers();
    kernel.Drain();
    ASSERT_EQ(deliveries.size(), 1u);
    EXPECT_EQ(deliveries[0].data, (std::vector<std::string>{"a", "b"}));
}

TEST_F(Handshake, OverflowDropsTheOldest) {
    observer[0]->SetBufCtrlParam(0, 1, 2);
    Wire(0, 0);
    ObserverConstIterator it = subject[0]->begin();
    EXPECT_EQ(subject[0]->RemainBuffer(*it), 2u);
    Put(0, "a");
    Put(0, "b");
    Put(0, "c");
    EXPECT_EQ(subject[0]->RemainBuffer(*it), 0u);
    subject[0]->NotifyObservers();
    observer[0]->AssertReady();
    kernel.Drain();
    ASSERT_EQ(deliveries.size(), 1u);
    EXPECT_EQ(deliveries[0].data, (std::vector<std::string>{"b", "c"}));
}

TEST_F(Handshake, MinWaitsForEnoughUnits) {
    observer[0]->SetBufCtrlParam(0, 2, 4);
    Wire(0, 0);
    observer[0]->AssertReady();
    kernel.Drain();
    Put(0, "a");
    subject[0]->NotifyObservers();
    kernel.Drain();
    EXPECT_TRUE(deliveries.empty());
    Put(0, "b");
    subject[0]->NotifyObservers();
    kernel.Drain();
    ASSERT_EQ(deliveries.size(), 1u);
    EXPECT_EQ(deliveries[0].data.size(), 2u);
    EXPECT_EQ(deliveries[0].num_notify, 2);
}

TEST_F(Handshake, SkipSamplesEveryNthSetData) {
    observer[0]->SetBufCtrlParam(1, 1, 4);
    Wire(0, 0);
    observer[0]->AssertReady();
    kernel.Drain();
    for (const char* t : {"0", "1", "2", "3"}) Put(0, t);
    subject[0]->NotifyObservers();
    kernel.Drain();
    ASSERT_EQ(deliveries.size(), 1u);
    EXPECT_EQ(deliveries[0].data, (std::vector<std::string>{"0", "2"}));
}

TEST_F(Handshake, SetDataCountsReferencesAndAssertGivesThemBack) {
    Wire(0, 0);
    Wire(0, 1);
    observer[0]->AssertReady();
    observer[1]->AssertReady();
    kernel.Drain();
    RCRegion* r = new RCRegion(16);
    std::strcpy(r->Base(), "shared");
    EXPECT_EQ(r->NumberOfReference(), 1);
    subject[0]->SetData(r);
    EXPECT_EQ(r->NumberOfReference(), 3);
    subject[0]->NotifyObservers();
    kernel.Drain();
    ASSERT_EQ(deliveries.size(), 2u);
    EXPECT_EQ(r->NumberOfReference(), 3);  // both observers still hold it
    observer[0]->AssertReady();
    kernel.Drain();
    EXPECT_EQ(r->NumberOfReference(), 2);
    observer[1]->AssertReady();
    kernel.Drain();
    EXPECT_EQ(r->NumberOfReference(), 1);  // free for reuse
    r->RemoveReference();
}

TEST_F(Handshake, AddReferenceKeepsDataPastTheAssert) {
    Wire(0, 0);
    observer[0]->AssertReady();
    kernel.Drain();
    RCRegion* r = new RCRegion(16);
    std::strcpy(r->Base(), "kept");
    subject[0]->SetData(r);
    r->RemoveReference();  // the subject lets go; the queue holds it
    subject[0]->NotifyObservers();
    kernel.Drain();
    ASSERT_EQ(deliveries.size(), 1u);
    r->AddReference();  // as an observer keeping RCData(0)
    observer[0]->AssertReady();
    kernel.Drain();
    EXPECT_EQ(r->NumberOfReference(), 1);
    EXPECT_STREQ(r->Base(), "kept");
    r->RemoveReference();
}

TEST_F(Handshake, AssertReadyToOneSubjectOnly) {
    Wire(0, 0);
    Wire(1, 0);
    ASSERT_EQ(observer[0]->NumberOfSubjects(), 2);
    observer[0]->AssertReady(subject[1]->GetID());
    kernel.Drain();
    EXPECT_EQ(subject[0]->ReadyStatus(observer[0]->GetID()), 0);
    EXPECT_EQ(subject[1]->ReadyStatus(observer[0]->GetID()), 1);
}

TEST_F(Handshake, SeveralSubjectsOnOneObserver) {
    Wire(0, 0);
    Wire(1, 0);
    observer[0]->AssertReady();
    kernel.Drain();
    Put(0, "from0");
    subject[0]->NotifyObservers();
    Put(1, "from1");
    subject[1]->NotifyObservers();
    kernel.Drain();
    ASSERT_EQ(deliveries.size(), 2u);
    EXPECT_EQ(deliveries[0].data[0], "from0");
    EXPECT_EQ(deliveries[0].sender, subject[0]->GetID());
    EXPECT_EQ(deliveries[1].data[0], "from1");
    EXPECT_EQ(deliveries[1].sender, subject[1]->GetID());
}

TEST_F(Handshake, ReadyEventsReachTheSubject) {
    Wire(0, 0);
    observer[0]->AssertReady();
    observer[0]->DeassertReady();
    kernel.Drain();
    EXPECT_EQ(ready_events,
              (std::vector<ObjcommCommand>{objcommCMD_ASSERT_READY, objcommCMD_DEASSERT_READY}));
}

TEST_F(Handshake, IsAllReadyNeedsEveryObserverToHaveAnswered) {
    Wire(0, 0);
    Wire(0, 1);
    EXPECT_FALSE(subject[0]->IsAllReady());
    observer[0]->AssertReady();
    kernel.Drain();
    EXPECT_FALSE(subject[0]->IsAllReady());
    EXPECT_TRUE(subject[0]->IsAnyReady());
    observer[1]->DeassertReady();
    kernel.Drain();
    EXPECT_TRUE(subject[0]->IsAllReady());
}

TEST_F(Handshake, ClearBufferDropsQueuedData) {
    Wire(0, 0);
    Put(0, "gone");
    subject[0]->NotifyObservers();
    subject[0]->ClearBuffer();
    observer[0]->AssertReady();
    kernel.Drain();
    EXPECT_TRUE(deliveries.empty());
}

TEST_F(Handshake, PingPongRunsInLockStep) {
    Wire(0, 0);
    reassert = true;
    observer[0]->AssertReady();
    kernel.Drain();
    for (int i = 0; i < 3; ++i) {
        Put(0, "ball");
        subject[0]->NotifyObservers();
        kernel.Drain();
    }
    EXPECT_EQ(deliveries.size(), 3u);
    EXPECT_EQ(subject[0]->ReadyStatus(observer[0]->GetID()), 1);
}

}  // namespace
