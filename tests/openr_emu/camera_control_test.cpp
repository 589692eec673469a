// Tests OPENR::ControlPrimitive's camera requests (white balance, gain,
// shutter speed on the FbkImageSensor): the settings the image sensor reads,
// the ERS-210's power-on values, and the documented errors for a bad
// primitive, a request to the wrong primitive and a bad parameter.
#include <OPENR/OPENRAPI.h>
#include <OPENR/OPrimitiveControl.h>

#include <gtest/gtest.h>

#include "camera/camera_settings.h"

namespace {

using openr::image::ProcessCameraSettings;

class CameraControlTest : public ::testing::Test {
protected:
    void SetUp() override {
        ProcessCameraSettings().Reset();
        ASSERT_EQ(OPENR::OpenPrimitive("PRM:/r1/c1/c2/c3/i1-FbkImageSensor:F1", &camera), oSUCCESS);
        ASSERT_EQ(OPENR::OpenPrimitive("PRM:/r1/c1/c2-Joint2:j2", &pan), oSUCCESS);
    }
    OStatus Set(OPrimitiveID id, OPrimitiveRequest request, longword value) {
        OPrimitiveControl_CameraParam param(value);
        return OPENR::ControlPrimitive(id, request, &param, sizeof(param), 0, 0);
    }
    OPrimitiveID camera = 0, pan = 0;
};

TEST_F(CameraControlTest, StartsWithTheModelInformationDefaults) {
    openr::image::CameraParams p = ProcessCameraSettings().Get();
    EXPECT_EQ(p.white_balance, ocamparamWB_FL_MODE);
    EXPECT_EQ(p.gain, ocamparamGAIN_MID);
    EXPECT_EQ(p.shutter, ocamparamSHUTTER_MID);
}

TEST_F(CameraControlTest, EachRequestSetsItsOwnParameter) {
    EXPECT_EQ(Set(camera, oprmreqCAM_SET_WHITE_BALANCE, ocamparamWB_OUTDOOR_MODE), oSUCCESS);
    EXPECT_EQ(Set(camera, oprmreqCAM_SET_GAIN, ocamparamGAIN_HIGH), oSUCCESS);
    EXPECT_EQ(Set(camera, oprmreqCAM_SET_SHUTTER_SPEED, ocamparamSHUTTER_SLOW), oSUCCESS);
    openr::image::CameraParams p = ProcessCameraSettings().Get();
    EXPECT_EQ(p.white_balance, ocamparamWB_OUTDOOR_MODE);
    EXPECT_EQ(p.gain, ocamparamGAIN_HIGH);
    EXPECT_EQ(p.shutter, ocamparamSHUTTER_SLOW);
}

TEST_F(CameraControlTest, BadRequestsAreRefusedAndChangeNothing) {
    EXPECT_EQ(Set(camera, oprmreqCAM_SET_GAIN, 7), oINVALID_ARG);
    EXPECT_EQ(Set(camera, oprmreqCAM_SET_WHITE_BALANCE, ocamparamUNDEF), oINVALID_ARG);
    EXPECT_EQ(OPENR::ControlPrimitive(camera, oprmreqCAM_SET_GAIN, 0, 0, 0, 0), oINVALID_ARG);
    EXPECT_EQ(Set(pan, oprmreqCAM_SET_GAIN, ocamparamGAIN_LOW), oINVALID_ARG);
    EXPECT_EQ(Set(0x7fffffff, oprmreqCAM_SET_GAIN, ocamparamGAIN_LOW), oINVALID_PRIMITIVE_ID);
    EXPECT_EQ(ProcessCameraSettings().Get().gain, ocamparamGAIN_MID);
}

}  // namespace
