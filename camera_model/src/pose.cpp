// CameraPose construction and the one place that knows its storage order.
#include "camera/pose.h"

#include <cmath>

namespace camera {

Vec3d CameraToField(const CameraPose& pose, const Vec3d& v) {
    const double* m = pose.rotation;
    return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
            m[6] * v.x + m[7] * v.y + m[8] * v.z};
}

Vec3d FieldPointToCamera(const CameraPose& pose, const Vec3d& p) {
    const double* m = pose.rotation;
    const double dx = p.x - pose.position[0];
    const double dy = p.y - pose.position[1];
    const double dz = p.z - pose.position[2];
    // The inverse of a rotation is its transpose.
    return {m[0] * dx + m[3] * dy + m[6] * dz, m[1] * dx + m[4] * dy + m[7] * dz,
            m[2] * dx + m[5] * dy + m[8] * dz};
}

CameraPose PoseFromAxes(const Vec3d& position, const Vec3d& right, const Vec3d& down,
                        const Vec3d& forward) {
    CameraPose pose;
    pose.position[0] = position.x;
    pose.position[1] = position.y;
    pose.position[2] = position.z;
    const Vec3d cols[3] = {right, down, forward};
    for (int c = 0; c < 3; ++c) {
        pose.rotation[0 * 3 + c] = cols[c].x;
        pose.rotation[1 * 3 + c] = cols[c].y;
        pose.rotation[2 * 3 + c] = cols[c].z;
    }
    return pose;
}

CameraPose MakeCameraPose(double x, double y, double z, double yaw, double pitch, double roll) {
    // The camera's forward, left and up axes in the field frame, turned by
    // yaw about z, then pitch about the new left axis, then roll about the
    // new forward axis.
    const double cy = std::cos(yaw), sy = std::sin(yaw);
    const double cp = std::cos(pitch), sp = std::sin(pitch);
    const double cr = std::cos(roll), sr = std::sin(roll);
    const Vec3d forward{cy * cp, sy * cp, sp};
    const Vec3d left0{-sy, cy, 0.0};
    const Vec3d up0{-cy * sp, -sy * sp, cp};
    const Vec3d left{cr * left0.x + sr * up0.x, cr * left0.y + sr * up0.y,
                     cr * left0.z + sr * up0.z};
    const Vec3d up{cr * up0.x - sr * left0.x, cr * up0.y - sr * left0.y, cr * up0.z - sr * left0.z};
    return PoseFromAxes({x, y, z}, Vec3d{-left.x, -left.y, -left.z}, Vec3d{-up.x, -up.y, -up.z},
                        forward);
}

}  // namespace camera
