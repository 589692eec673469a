// Tests the OPEN-R template library's OPair, OQueue and ODeque
// (openr_emu/include/OPENR/OPair.h, OQueue.h, ODeque.h): order, the fixed
// capacity with its otlOVERFLOW and otlUNDERFLOW, wrapping round the ring,
// the default item of an empty container, and copies.
#include <OPENR/ODeque.h>
#include <OPENR/OPair.h>
#include <OPENR/OQueue.h>
#include <gtest/gtest.h>

namespace {

TEST(OPairTest, HoldsTwoValuesAndAssigns) {
    OPair<int, char> a(3, 'x');
    OPair<int, char> b;
    b = a;
    EXPECT_EQ(b.first, 3);
    EXPECT_EQ(b.second, 'x');
}

TEST(OQueueTest, FirstInFirstOutWithinItsCapacity) {
    OQueue<int, 3> q;
    EXPECT_EQ(q.GetMaxSize(), 3);
    EXPECT_EQ(q.PopFront(), otlUNDERFLOW);
    EXPECT_EQ(q.Front(), 0);
    for (int i = 1; i <= 3; ++i) EXPECT_EQ(q.PushBack(i), otlSUCCESS);
    EXPECT_EQ(q.PushBack(4), otlOVERFLOW);
    EXPECT_EQ(q.GetSize(), 3);
    // Round the ring: out 1 and 2, in 4 and 5.
    EXPECT_EQ(q.Front(), 1);
    q.PopFront();
    q.PopFront();
    EXPECT_EQ(q.PushBack(4), otlSUCCESS);
    EXPECT_EQ(q.PushBack(5), otlSUCCESS);
    OQueue<int, 3> copy(q);
    for (int expected : {3, 4, 5}) {
        EXPECT_EQ(copy.Front(), expected);
        EXPECT_EQ(copy.PopFront(), otlSUCCESS);
    }
    EXPECT_EQ(copy.GetSize(), 0);
    EXPECT_EQ(q.GetSize(), 3);
    q.Clear();
    EXPECT_EQ(q.GetSize(), 0);
}

TEST(ODequeTest, BothEndsWithinItsCapacity) {
    ODeque<int, 4> d;
    EXPECT_EQ(d.PopBack(), otlUNDERFLOW);
    EXPECT_EQ(d.PushBack(2), otlSUCCESS);
    EXPECT_EQ(d.PushFront(1), otlSUCCESS);  // wraps to the last slot
    EXPECT_EQ(d.PushBack(3), otlSUCCESS);
    EXPECT_EQ(d.PushFront(0), otlSUCCESS);
    EXPECT_EQ(d.PushFront(-1), otlOVERFLOW);
    EXPECT_EQ(d.Front(), 0);
    EXPECT_EQ(d.Back(), 3);
    ODeque<int, 4> copy;
    copy = d;
    EXPECT_EQ(copy.PopBack(), otlSUCCESS);
    EXPECT_EQ(copy.Back(), 2);
    EXPECT_EQ(copy.PopFront(), otlSUCCESS);
    EXPECT_EQ(copy.Front(), 1);
    EXPECT_EQ(copy.GetSize(), 2);
    EXPECT_EQ(d.GetSize(), 4);
    while (d.GetSize() > 0) d.PopFront();
    EXPECT_EQ(d.Back(), 0);  // empty: a default item
}

}  // namespace
