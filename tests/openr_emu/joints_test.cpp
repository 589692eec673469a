// Tests the Joint2 servos behind the OPENR:: gain calls: gains are zero at
// boot (limp), a joint is driven once enabled and given gains, tracks its
// target with a lag set by its P gain, obeys motor power, and a limp joint
// follows a hand.
#include <OPENR/OPENRAPI.h>
#include <OPENR/OUnits.h>

#include <gtest/gtest.h>

#include "body/joints.h"

namespace {

using openr::body::Joints;
using openr::body::ProcessJoints;

const char* const PAN = "PRM:/r1/c1/c2-Joint2:j2";
const char* const TILT = "PRM:/r1/c1-Joint2:j1";

class JointsTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_EQ(OPENR::OpenPrimitive(PAN, &pan), oSUCCESS);
        ASSERT_EQ(OPENR::OpenPrimitive(TILT, &tilt), oSUCCESS);
        OPENR::DisableJointGain(oprimitiveID_UNDEF);
        OPENR::SetMotorPower(opowerON);
        ProcessJoints().MoveByHand(pan, 0);
        ProcessJoints().Command(pan, 0);
    }
    slongword Measured(OPrimitiveID id) {
        OJointValue v;
        EXPECT_EQ(OPENR::GetJointValue(id, &v), oSUCCESS);
        return v.value;
    }
    void Drive(OPrimitiveID id) {
        ASSERT_EQ(OPENR::EnableJointGain(id), oSUCCESS);
        ASSERT_EQ(OPENR::SetDefaultJointGain(id), oSUCCESS);
    }
    void Run(int frames) {
        for (int i = 0; i < frames; ++i) ProcessJoints().Step(8000);
    }

    OPrimitiveID pan = 0, tilt = 0;
};

TEST_F(JointsTest, GainsAreZeroAndTheJointLimpUntilSet) {
    word pg = 9;
    ASSERT_EQ(OPENR::GetJointGain(pan, &pg, NULL, NULL, NULL, NULL, NULL), oSUCCESS);
    EXPECT_EQ(pg, 0);
    ProcessJoints().Command(pan, oradians(30));
    Run(50);
    EXPECT_EQ(Measured(pan), 0);  // limp: does not move
}

TEST_F(JointsTest, SetJointGainNeedsEnableJointGain) {
    EXPECT_EQ(OPENR::SetJointGain(pan, 0x0D, 0x08, 0x0B, 0x0E, 0x02, 0x0F), oGAIN_DISABLED);
    ASSERT_EQ(OPENR::EnableJointGain(pan), oSUCCESS);
    EXPECT_EQ(OPENR::SetJointGain(pan, 0x0D, 0x08, 0x0B, 0x0E, 0x02, 0x0F), oSUCCESS);
    word pg = 0, dg = 0;
    ASSERT_EQ(OPENR::GetJointGain(pan, &pg, NULL, &dg, NULL, NULL, NULL), oSUCCESS);
    EXPECT_EQ(pg, 0x0D);
    EXPECT_EQ(dg, 0x0B);
    ASSERT_EQ(OPENR::DisableJointGain(pan), oSUCCESS);
    ASSERT_EQ(OPENR::GetJointGain(pan, &pg, NULL, NULL, NULL, NULL, NULL), oSUCCESS);
    EXPECT_EQ(pg, 0);
}

TEST_F(JointsTest, UndefMeansEveryOpenedJoint) {
    ASSERT_EQ(OPENR::EnableJointGain(oprimitiveID_UNDEF), oSUCCESS);
    ASSERT_EQ(OPENR::SetDefaultJointGain(oprimitiveID_UNDEF), oSUCCESS);
    word pan_p = 0, tilt_p = 0;
    OPENR::GetJointGain(pan, &pan_p, NULL, NULL, NULL, NULL, NULL);
    OPENR::GetJointGain(tilt, &tilt_p, NULL, NULL, NULL, NULL, NULL);
    EXPECT_EQ(pan_p, 0x0D);  // Model Information §2.3 defaults
    EXPECT_EQ(tilt_p, 0x0A);
}

TEST_F(JointsTest, ADrivenJointTracksItsTargetWithALag) {
    Drive(pan);
    ProcessJoints().Command(pan, oradians(40));
    Run(1);
    slongword after_one = Measured(pan);
    EXPECT_GT(after_one, 0);
    EXPECT_LT(after_one, oradians(40) / 2);  // a lag, not a jump
    Run(60);                                 // ~20 time constants
    EXPECT_NEAR(Measured(pan), oradians(40), 1000);
    OJointValue v;
    OPENR::GetJointValue(pan, &v);
    EXPECT_EQ(v.refValue, oradians(40));
}

TEST_F(JointsTest, AHigherPGainTracksFaster) {
    ASSERT_EQ(OPENR::EnableJointGain(pan), oSUCCESS);
    ASSERT_EQ(OPENR::SetJointGain(pan, 0x0D, 0x08, 0x0B, 0x0E, 0x02, 0x0F), oSUCCESS);
    ProcessJoints().Command(pan, oradians(40));
    Run(2);
    slongword normal = Measured(pan);
    ProcessJoints().MoveByHand(pan, 0);  // driven: the hand cannot move it
    EXPECT_EQ(Measured(pan), normal);
    OPENR::DisableJointGain(pan);
    ProcessJoints().MoveByHand(pan, 0);
    ASSERT_EQ(OPENR::EnableJointGain(pan), oSUCCESS);
    ASSERT_EQ(OPENR::SetJointGain(pan, 0x1A, 0x08, 0x0B, 0x0E, 0x02, 0x0F), oSUCCESS);
    Run(2);
    EXPECT_GT(Measured(pan), normal);
}

TEST_F(JointsTest, MotorPowerOffStopsTheServos) {
    Drive(pan);
    ProcessJoints().Command(pan, oradians(20));
    ASSERT_EQ(OPENR::SetMotorPower(opowerOFF), oSUCCESS);
    Run(20);
    EXPECT_EQ(Measured(pan), 0);
    OPENR::SetMotorPower(opowerON);
    Run(20);
    EXPECT_GT(Measured(pan), oradians(19));
}

TEST_F(JointsTest, ALimpJointFollowsAHand) {
    ProcessJoints().MoveByHand(pan, oradians(-25));
    EXPECT_EQ(Measured(pan), oradians(-25));
}

TEST_F(JointsTest, NotAJointIsAnInvalidPrimitive) {
    OPrimitiveID led;
    ASSERT_EQ(OPENR::OpenPrimitive("PRM:/r1/c1/c2/c3/l1-LED2:l1", &led), oSUCCESS);
    EXPECT_EQ(OPENR::EnableJointGain(led), oINVALID_PRIMITIVE_ID);
    OJointValue v;
    EXPECT_EQ(OPENR::GetJointValue(led, &v), oINVALID_PRIMITIVE_ID);
    EXPECT_EQ(OPENR::GetJointValue(pan, NULL), oINVALID_ARG);
}

}  // namespace
