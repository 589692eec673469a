// Tests the Joint2 servos behind the OPENR:: gain calls: gains are zero at
// boot (limp), a joint is driven once enabled and given gains, tracks its
// target with a lag set by its P gain, D damps overshoot, obeys motor power,
// a limp joint follows a hand; gravity sinks a limp head or leg until
// friction or a stop holds it, and a driven joint holds against it with a
// sag that I removes.
#include <OPENR/OPENRAPI.h>
#include <OPENR/OUnits.h>

#include <gtest/gtest.h>

#include <algorithm>

#include "body/joints.h"

namespace {

using openr::body::Joints;
using openr::body::ProcessJoints;

const char* const PAN = "PRM:/r1/c1/c2-Joint2:j2";
const char* const TILT = "PRM:/r1/c1-Joint2:j1";
const char* const FORE_J1 = "PRM:/r2/c1-Joint2:j1";
const char* const FORE_J2 = "PRM:/r2/c1/c2-Joint2:j2";
const char* const FORE_J3 = "PRM:/r2/c1/c2/c3-Joint2:j3";

class JointsTest : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_EQ(OPENR::OpenPrimitive(PAN, &pan), oSUCCESS);
        ASSERT_EQ(OPENR::OpenPrimitive(TILT, &tilt), oSUCCESS);
        ASSERT_EQ(OPENR::OpenPrimitive(FORE_J1, &j1), oSUCCESS);
        ASSERT_EQ(OPENR::OpenPrimitive(FORE_J2, &j2), oSUCCESS);
        ASSERT_EQ(OPENR::OpenPrimitive(FORE_J3, &j3), oSUCCESS);
        OPENR::DisableJointGain(oprimitiveID_UNDEF);
        OPENR::SetMotorPower(opowerON);
        for (OPrimitiveID id : {pan, tilt, j1, j2, j3}) {
            ProcessJoints().MoveByHand(id, 0);
            ProcessJoints().Command(id, 0);
        }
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

    // Runs frames and returns the largest measured angle seen.
    slongword Peak(OPrimitiveID id, int frames) {
        slongword peak = Measured(id);
        for (int i = 0; i < frames; ++i) {
            ProcessJoints().Step(8000);
            peak = std::max(peak, Measured(id));
        }
        return peak;
    }

    OPrimitiveID pan = 0, tilt = 0, j1 = 0, j2 = 0, j3 = 0;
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

TEST_F(JointsTest, DDampsOvershoot) {
    // P and D only, so the integral's slow tail does not blur the peak.
    ASSERT_EQ(OPENR::EnableJointGain(pan), oSUCCESS);
    ASSERT_EQ(OPENR::SetJointGain(pan, 0x0D, 0x00, 0x0B, 0x0E, 0x02, 0x0F), oSUCCESS);
    ProcessJoints().Command(pan, oradians(20));
    slongword damped = Peak(pan, 60);
    EXPECT_LT(damped, oradians(20.1));  // critically damped at the standard D
    EXPECT_GT(damped, oradians(19.9));
    ASSERT_EQ(OPENR::SetJointGain(pan, 0x0D, 0x00, 0x00, 0x0E, 0x02, 0x0F), oSUCCESS);
    ProcessJoints().Command(pan, 0);
    Run(60);
    ProcessJoints().Command(pan, oradians(20));
    EXPECT_GT(Peak(pan, 60), oradians(20.5));  // no D: zeta 0.69, about 5 % overshoot
    EXPECT_NEAR(Measured(pan), oradians(20), 2000);
}

TEST_F(JointsTest, ALimpHeadSinksUnderGravityToItsStop) {
    ProcessJoints().MoveByHand(tilt, 0);
    Run(25);
    slongword early = Measured(tilt);
    EXPECT_LT(early, oradians(-2));
    Run(250);
    EXPECT_LT(Measured(tilt), oradians(-75));      // friction holds it below about -78
    EXPECT_GE(Measured(tilt), oradians(-85) - 1);  // the mechanical stop
    ProcessJoints().SetGravity(false);
    ProcessJoints().MoveByHand(tilt, 0);
    Run(50);
    EXPECT_EQ(Measured(tilt), 0);
    ProcessJoints().SetGravity(true);
}

TEST_F(JointsTest, ALimpLegSwingsDownUntilFrictionHoldsIt) {
    ProcessJoints().MoveByHand(j1, oradians(80));
    Run(10);
    slongword falling = Measured(j1);
    EXPECT_LT(falling, oradians(80));
    Run(750);  // it slows as the load nears the friction
    slongword rest = Measured(j1);
    EXPECT_LT(rest, oradians(12));  // friction holds it near hanging...
    EXPECT_GT(rest, oradians(-20));
    Run(100);
    EXPECT_EQ(Measured(j1), rest);  // ...and then it stays
    // Abducted, the leg falls back inward the same way.
    ProcessJoints().MoveByHand(j2, oradians(70));
    Run(500);
    EXPECT_LT(Measured(j2), oradians(15));
    // A small angle off hanging is held by friction from the start.
    ProcessJoints().MoveByHand(j1, oradians(2));
    Run(100);
    EXPECT_EQ(Measured(j1), oradians(2));
}

TEST_F(JointsTest, ADrivenJointSagsUnderGravityAndIRemovesTheError) {
    // Without I: a steady sag below the command, a P controller's balance.
    ASSERT_EQ(OPENR::EnableJointGain(tilt), oSUCCESS);
    ASSERT_EQ(OPENR::SetJointGain(tilt, 0x0A, 0x00, 0x0C, 0x0E, 0x02, 0x0F), oSUCCESS);
    ProcessJoints().Command(tilt, 0);
    Run(250);
    slongword sag = Measured(tilt);
    EXPECT_LT(sag, oradians(-1));
    EXPECT_GT(sag, oradians(-5));
    Run(50);
    EXPECT_NEAR(Measured(tilt), sag, 100);  // steady
    OJointValue v;
    OPENR::GetJointValue(tilt, &v);
    EXPECT_GT(v.pwmDuty, 10);  // the drive holding the head up
    // A stiffer P halves the sag.
    ASSERT_EQ(OPENR::SetJointGain(tilt, 0x14, 0x00, 0x0C, 0x0E, 0x02, 0x0F), oSUCCESS);
    Run(250);
    EXPECT_NEAR(Measured(tilt), sag / 2, std::abs(sag) / 10);
    // The standard I removes it.
    ASSERT_EQ(OPENR::SetDefaultJointGain(tilt), oSUCCESS);
    Run(250);
    EXPECT_NEAR(Measured(tilt), 0, 200);
    // So does a leg's, though more slowly (its I is smaller for its P).
    Drive(j1);
    ProcessJoints().Command(j1, oradians(90));
    Run(100);
    EXPECT_LT(Measured(j1), oradians(90) - 1000);
    Run(400);
    EXPECT_NEAR(Measured(j1), oradians(90), 200);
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
