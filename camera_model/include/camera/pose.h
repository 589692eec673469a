// Building and reading a CameraPose (image.h) without touching its storage.
//
// CameraPose::rotation holds the camera-to-field rotation M so that
// rotation[3 * r + c] is M's row r, column c: its default value {0,0,1,
// -1,0,0, 0,-1,0} then reads "camera z (the optical axis) along field +x,
// camera x (image right) along field -y, camera y (image down) along field
// -z", the level camera looking along +x that image.h names. Read as
// column-major M it would not be level, so every user of the pose goes
// through these functions and the convention lives in this one place.
#pragma once

#include "camera/image.h"

namespace camera {

struct Vec3d {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
};

// A pose from the camera's position and its axes in the field frame: image
// right, image down and the optical axis (orthonormal, right handed).
CameraPose PoseFromAxes(const Vec3d& position, const Vec3d& right, const Vec3d& down,
                        const Vec3d& forward);

// The field-frame direction of a camera-frame vector.
Vec3d CameraToField(const CameraPose& pose, const Vec3d& v);
// A field-frame point in the camera frame (x right, y down, z forward).
Vec3d FieldPointToCamera(const CameraPose& pose, const Vec3d& p);

// A camera at (x, y, z) mm, turned from the level camera looking along +x:
// first `yaw` about field z (radians, counter-clockwise seen from above),
// then `pitch` about its own left axis (positive looks up), then `roll`
// about its own optical axis (right-hand rule about "forward": positive
// lifts the image's left side, so the scene appears turned clockwise).
CameraPose MakeCameraPose(double x, double y, double z, double yaw, double pitch, double roll);

}  // namespace camera
