// The camera's pose: the rotations of the body over the floor and of the
// head chain, composed as 3x3 matrices.
#include "camera_pose.h"

#include <cmath>

namespace openr {
namespace body {

namespace {

struct Mat3 {
    double m[3][3];  // row, column
};

Mat3 Mul(const Mat3& a, const Mat3& b) {
    Mat3 r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) r.m[i][j] += a.m[i][k] * b.m[k][j];
    return r;
}

Vec3 Apply(const Mat3& a, const Vec3& v) {
    return {a.m[0][0] * v.x + a.m[0][1] * v.y + a.m[0][2] * v.z,
            a.m[1][0] * v.x + a.m[1][1] * v.y + a.m[1][2] * v.z,
            a.m[2][0] * v.x + a.m[2][1] * v.y + a.m[2][2] * v.z};
}

// Right-handed rotations about x, y and z.
Mat3 Rx(double a) {
    const double c = std::cos(a), s = std::sin(a);
    return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
}
Mat3 Ry(double a) {
    const double c = std::cos(a), s = std::sin(a);
    return {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
}
Mat3 Rz(double a) {
    const double c = std::cos(a), s = std::sin(a);
    return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}

}  // namespace

CameraPose CameraPoseOnFloor(const Ers210Geometry& geometry, const BodyOnFloor& body, double tilt,
                             double pan, double roll) {
    // Body to floor: heading about the vertical, then the stance's tilt,
    // Ry(-pitch) Rx(roll) (stance.h), so positive pitch lifts the nose.
    const Mat3 body_to_floor =
        Mul(Rz(body.heading_rad), Mul(Ry(-body.pitch_rad), Rx(body.roll_rad)));
    // Head to body: a positive tilt lifts the nose, a right-handed turn
    // about y would lower it.
    const Mat3 head_to_body = Mul(Ry(-tilt), Mul(Rz(pan), Rx(roll)));
    // Camera axes in the head frame: x right (head -y), y down (head -z),
    // z forward (head x).
    const Mat3 camera_to_head = {{{0, 0, 1}, {-1, 0, 0}, {0, -1, 0}}};
    const Mat3 camera_to_floor = Mul(body_to_floor, Mul(head_to_body, camera_to_head));
    // The camera sits on the roll axis, so roll does not move it.
    const Vec3 offset = Apply(Mul(Ry(-tilt), Rz(pan)), geometry.camera_from_tilt);
    const Vec3 in_body{geometry.neck_tilt_pivot.x + offset.x, geometry.neck_tilt_pivot.y + offset.y,
                       geometry.neck_tilt_pivot.z + offset.z};
    const Vec3 in_floor = Apply(body_to_floor, in_body);
    CameraPose pose;
    pose.position[0] = body.x_mm + in_floor.x;
    pose.position[1] = body.y_mm + in_floor.y;
    pose.position[2] = body.height_mm + in_floor.z;
    for (int column = 0; column < 3; ++column)
        for (int row = 0; row < 3; ++row)
            pose.rotation[column * 3 + row] = camera_to_floor.m[row][column];
    return pose;
}

}  // namespace body
}  // namespace openr
