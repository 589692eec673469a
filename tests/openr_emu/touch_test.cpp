// Tests the scheduled presses of the touch sensors (body/touch, read through
// body/sensors): NAME@T+D parses, bad text gets a sentence saying what is
// wrong, and a sensor reads pressed exactly while its press holds it (the
// chin and back switches 1, the head's pressure sensor its full scale).
#include <gtest/gtest.h>

#include "body/ers210_primitives.h"
#include "body/sensors.h"
#include "body/touch.h"

namespace {

using namespace openr::body;

slongword Read(const char* locator) {
    PrimitiveTable table = Ers210Primitives();
    const int index = FindPrimitive(table, locator);
    EXPECT_GE(index, 0) << locator;
    OSensorValue v;
    ReadSensor(table[index], PrimitiveIDOfIndex(index), &v);
    return v.value;
}

TEST(TouchTest, ParsesNameTimeAndLength) {
    std::string error;
    std::optional<Press> p = ParsePress("head@1.0+0.5", &error);
    ASSERT_TRUE(p) << error;
    EXPECT_EQ(p->name, "head");
    EXPECT_EQ(p->at_s, 1.0);
    EXPECT_EQ(p->for_s, 0.5);
    p = ParsePress("head-front@0+2", &error);
    ASSERT_TRUE(p) << error;
    EXPECT_EQ(p->name, "head-front");
}

TEST(TouchTest, BadPressesSayWhatIsWrong) {
    std::string error;
    EXPECT_FALSE(ParsePress("head", &error));
    EXPECT_EQ(error, "expected NAME@T+D (seconds), e.g. head@1.0+0.5: head");
    EXPECT_FALSE(ParsePress("nose@1+1", &error));
    EXPECT_EQ(error, "unknown sensor 'nose' (head, head-front, chin or back): nose@1+1");
    EXPECT_FALSE(ParsePress("chin@soon+1", &error));
    EXPECT_EQ(error, "the press time is not a number of seconds: chin@soon+1");
    EXPECT_FALSE(ParsePress("back@1+0", &error));
    EXPECT_EQ(error, "the press length is not a positive number of seconds: back@1+0");
    EXPECT_FALSE(ParsePress("back@-1+2", &error));
}

TEST(TouchTest, SensorsReadPressedWhileHeld) {
    Touch& touch = ProcessTouch();
    std::string error;
    touch.Schedule(*ParsePress("chin@1.0+0.5", &error));
    touch.Schedule(*ParsePress("head@2+1", &error));
    const char* CHIN = LocatorOfPress("chin");
    const char* HEAD = LocatorOfPress("head");
    const char* BACK = LocatorOfPress("back");
    touch.SetTime(0.99);
    EXPECT_EQ(Read(CHIN), 0);
    touch.SetTime(1.0);
    EXPECT_EQ(Read(CHIN), 1);
    EXPECT_EQ(Read(BACK), 0);
    EXPECT_EQ(Read(HEAD), 0);
    touch.SetTime(1.49);
    EXPECT_EQ(Read(CHIN), 1);
    touch.SetTime(1.5);
    EXPECT_EQ(Read(CHIN), 0);
    touch.SetTime(2.5);
    EXPECT_EQ(Read(HEAD), HEAD_PRESSED_UN);
    EXPECT_EQ(Read(LocatorOfPress("head-front")), 0);
    touch.SetTime(3.0);
    EXPECT_EQ(Read(HEAD), 0);
}

}  // namespace
