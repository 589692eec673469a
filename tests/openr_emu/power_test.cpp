// Tests the power status observers (openr_emu/src/body/power.cpp): the
// status an observer gets at once, and which changes of robot and battery
// bits, remaining capacity, temperature, time difference and volume notify
// an observation status (PowerStatusNotifies), through a kernel of its own.
#include "body/power.h"

#include <gtest/gtest.h>

#include <OPENR/OPENRMessages.h>

#include <vector>

#include "aperios/kernel.h"

namespace openr {
namespace body {
namespace {

std::vector<OPowerStatus>* g_heard = nullptr;

void HearEntry(void* msg) {
    g_heard->push_back(static_cast<OPowerStatusMessage*>(msg)->powerStatus);
}

const word EVERY_CAPACITY = opsoREMAINING_CAPACITY_NOTIFY_EVERY_CHANGE;
const word NO_CAPACITY = opsoREMAINING_CAPACITY_NOT_NOTIFY;
const word NO_TEMPERATURE = opsoTEMPERATURE_NOT_NOTIFY;
const sbyte NO_TIME_DIF = opsoTIME_DIF_NOT_NOTIFY;
const byte NO_VOLUME = opsoVOLUME_NOT_NOTIFY;

OPowerStatus Watch(longword robot, word battery, word capacity, word temperature, sbyte time_dif,
                   byte volume) {
    OPowerStatus watch;
    watch.Set(robot, battery, capacity, temperature, time_dif, volume);
    return watch;
}

class PowerTest : public ::testing::Test {
protected:
    void SetUp() override {
        g_heard = &heard;
        aperios::SetActiveKernel(&kernel);
        observer = kernel.AddObject("Listener", "/MS/OPEN-R/MW/OBJS/LISTENER.BIN");
        kernel.SetEntry(observer, 4, HearEntry, "Hear");
    }
    void TearDown() override { aperios::SetActiveKernel(nullptr); }

    // Delivers what was sent; returns how many notices arrived.
    size_t Deliver() {
        size_t before = heard.size();
        kernel.RunUntil(kernel.Now() + 1000);
        return heard.size() - before;
    }

    aperios::Kernel kernel{aperios::KernelOptions{10}};
    OID observer;
    std::vector<OPowerStatus> heard;
};

TEST_F(PowerTest, AnObserverHearsTheStatusAtOnce) {
    Power power;
    power.Observe(Watch(orsbPAUSE, 0, NO_CAPACITY, NO_TEMPERATURE, NO_TIME_DIF, NO_VOLUME),
                  OServiceEntry(observer, 4));
    ASSERT_EQ(Deliver(), 1u);
    EXPECT_EQ(heard[0].remainingCapacity, 100);
    EXPECT_EQ(heard[0].robotStatus & orsbPAUSE, 0u);
    EXPECT_NE(heard[0].robotStatus & orsbBATTERY_CONNECTED, 0u);
}

TEST_F(PowerTest, WatchedBitsNotifyAndOthersDoNot) {
    Power power;
    power.Observe(Watch(orsbPAUSE, obsbFULLY_CHARGED, NO_CAPACITY, NO_TEMPERATURE, NO_TIME_DIF,
                        NO_VOLUME),
                  OServiceEntry(observer, 4));
    Deliver();
    power.SetRobotStatus(orsbSTATION_CONNECTED, true);
    EXPECT_EQ(Deliver(), 0u);
    power.SetRobotStatus(orsbPAUSE, true);
    ASSERT_EQ(Deliver(), 1u);
    EXPECT_NE(heard.back().robotStatus & orsbPAUSE, 0u);
    power.SetRobotStatus(orsbPAUSE, true);  // no change
    EXPECT_EQ(Deliver(), 0u);
    OPowerStatus charged = power.Status();
    charged.batteryStatus |= obsbFULLY_CHARGED;
    power.Update(charged);
    EXPECT_EQ(Deliver(), 1u);
}

TEST_F(PowerTest, CapacityNotifiesOnEveryChangeOrOnReachingAValue) {
    Power power;
    OServiceEntry every(observer, 4);
    power.Observe(Watch(0, 0, EVERY_CAPACITY, NO_TEMPERATURE, NO_TIME_DIF, NO_VOLUME), every);
    Deliver();
    OPowerStatus status = power.Status();
    status.remainingCapacity = 99;
    power.Update(status);
    ASSERT_EQ(Deliver(), 1u);
    EXPECT_EQ(heard.back().remainingCapacity, 99);

    // Re-observing replaces the watch: now only reaching 20 %.
    power.Observe(Watch(0, 0, 20, NO_TEMPERATURE, NO_TIME_DIF, NO_VOLUME), every);
    Deliver();
    for (word capacity : {50, 21}) {
        status.remainingCapacity = capacity;
        power.Update(status);
        EXPECT_EQ(Deliver(), 0u) << capacity;
    }
    status.remainingCapacity = 19;  // passes 20 on the way down
    power.Update(status);
    EXPECT_EQ(Deliver(), 1u);
}

TEST(PowerStatusNotifies, EachFieldAsItsWatchAsks) {
    OPowerStatus before;
    before.Set(orsbBATTERY_CONNECTED, obsbDISCHARGING, 80, 3000, 9, 2);
    OPowerStatus none = Watch(0, 0, NO_CAPACITY, NO_TEMPERATURE, NO_TIME_DIF, NO_VOLUME);

    OPowerStatus warmer = before;
    warmer.temperature = 3010;
    EXPECT_FALSE(PowerStatusNotifies(none, before, warmer));
    OPowerStatus watch_temperature = none;
    watch_temperature.temperature = opsoTEMPERATURE_NOTIFY_EVERY_CHANGE;
    EXPECT_TRUE(PowerStatusNotifies(watch_temperature, before, warmer));
    watch_temperature.temperature = 3005;  // reached on the way up
    EXPECT_TRUE(PowerStatusNotifies(watch_temperature, before, warmer));
    watch_temperature.temperature = 3100;
    EXPECT_FALSE(PowerStatusNotifies(watch_temperature, before, warmer));

    OPowerStatus travelled = before;
    travelled.timeDif = -5;
    OPowerStatus watch_time = none;
    watch_time.timeDif = opsoTIME_DIF_NOTIFY_EVERY_CHANGE;
    EXPECT_TRUE(PowerStatusNotifies(watch_time, before, travelled));
    EXPECT_FALSE(PowerStatusNotifies(none, before, travelled));

    OPowerStatus louder = before;
    louder.volume = 3;
    OPowerStatus watch_volume = none;
    watch_volume.volume = opsoVOLUME_NOTIFY_EVERY_CHANGE;
    EXPECT_TRUE(PowerStatusNotifies(watch_volume, before, louder));
    watch_volume.volume = 3;
    EXPECT_TRUE(PowerStatusNotifies(watch_volume, before, louder));
    EXPECT_FALSE(PowerStatusNotifies(watch_volume, louder, louder));

    OPowerStatus low = before;
    low.batteryStatus |= obsbREMAINING_CAPACITY_ALARM;
    OPowerStatus watch_alarm = none;
    watch_alarm.batteryStatus = obsbREMAINING_CAPACITY_ALARM;
    EXPECT_TRUE(PowerStatusNotifies(watch_alarm, before, low));
    EXPECT_FALSE(PowerStatusNotifies(none, before, low));
}

}  // namespace
}  // namespace body
}  // namespace openr
