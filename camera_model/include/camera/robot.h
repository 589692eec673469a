// The ERS-210 as the camera sees it: a simple figure of boxes (body, neck,
// head and two segments per leg) posed by its joint angles, and the pose of
// the camera in its head.
//
// The dimensions are those of openr_emu's body model (Tekkotsu's ERS-210
// kinematic chain and Sony's Model Information for ERS-210), copied here so
// that camera_model stands alone; the boxes around the links are
// approximations of the robot's outline. The body is drawn level, at the
// height where its lowest paw touches the floor.
#pragma once

#include <vector>

#include "camera/image.h"
#include "camera/pose.h"
#include "camera/scene.h"

namespace camera {

// A box turned into the field: centre, three unit axes (field frame) and the
// half sizes along them.
struct OrientedBox {
    Vec3d centre;
    Vec3d axis[3];
    double half[3] = {0, 0, 0};
};

enum class RobotPart { BODY, NECK, HEAD, LEG };

struct RobotFigure {
    std::vector<OrientedBox> boxes;
    std::vector<RobotPart> parts;  // what each box is
    Vec3d bound_centre;            // a sphere holding every box
    double bound_radius = 0.0;
};

// The body centre's height over the floor for these joint angles: the
// lowest paw ball rests on the floor.
double BodyHeight(const JointAngles& joints);

// The robot's boxes in the field frame.
RobotFigure PoseRobot(const RobotState& robot);

// The camera in the robot's head: tilt about the neck pivot, then pan, then
// roll, the optical centre 66.6 mm ahead of and 48 mm above the tilt pivot
// (all joints zero) and the optical axis along the muzzle.
CameraPose RobotCameraPose(const RobotState& robot);

}  // namespace camera
