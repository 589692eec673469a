// The ERS-210 figure and its head camera. Link lengths from openr_emu's body
// model (src/body/ers210_geometry.cpp, where their sources are discussed).
#include "camera/robot.h"

#include <algorithm>
#include <cmath>

namespace camera {

namespace {

// Leg links in the leg's own frame (forward, outward, up) at all joints zero.
struct LegLinks {
    double mount_x, mount_y;  // magnitudes; the signs come from the leg
    double upper_forward, upper_up;
    double lower_forward, lower_outward, lower_up;
};
constexpr LegLinks FORE = {65.0, 62.5, 9.0, -69.5, -5.030, 4.7, -65.240};
constexpr LegLinks HIND = {65.0, 62.5, 9.0, -69.5, -13.530, 4.7, -66.280};
constexpr double PAW_RADIUS = 13.0;
constexpr Vec3d NECK_TILT_PIVOT = {75.0, 0.0, 50.0};
constexpr Vec3d CAMERA_FROM_TILT = {66.6, 0.0, 48.0};

// The outline boxes (body frame for body and neck, head frame for the head):
// about the ERS-210's torso, neck and head, which Model Information for
// ERS-210 draws but does not dimension part by part.
constexpr double BODY_LO[3] = {-100.0, -50.0, -30.0};
constexpr double BODY_HI[3] = {90.0, 50.0, 40.0};
constexpr double NECK_LO[3] = {55.0, -14.0, 25.0};
constexpr double NECK_HI[3] = {90.0, 14.0, 55.0};
// Behind the camera: the optical centre sits 0.6 mm ahead of the face.
constexpr double HEAD_LO[3] = {-5.0, -30.0, 18.0};
constexpr double HEAD_HI[3] = {66.0, 30.0, 76.0};
constexpr double UPPER_LEG_HALF = 15.0;
constexpr double LOWER_LEG_HALF = 12.0;

Vec3d Add(const Vec3d& a, const Vec3d& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3d Sub(const Vec3d& a, const Vec3d& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3d Scale(const Vec3d& a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double Dot(const Vec3d& a, const Vec3d& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3d Cross(const Vec3d& a, const Vec3d& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec3d Normalised(const Vec3d& a) {
    const double n = std::sqrt(Dot(a, a));
    return n > 0.0 ? Scale(a, 1.0 / n) : Vec3d{1.0, 0.0, 0.0};
}

// A rotation as three columns (the rotated x, y, z axes).
struct Rot {
    Vec3d c[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    Vec3d operator*(const Vec3d& v) const {
        return Add(Add(Scale(c[0], v.x), Scale(c[1], v.y)), Scale(c[2], v.z));
    }
    Rot operator*(const Rot& o) const {
        Rot r;
        for (int i = 0; i < 3; ++i) r.c[i] = (*this) * o.c[i];
        return r;
    }
};
Rot RotX(double a) {
    Rot r;
    r.c[1] = {0, std::cos(a), std::sin(a)};
    r.c[2] = {0, -std::sin(a), std::cos(a)};
    return r;
}
Rot RotY(double a) {
    Rot r;
    r.c[0] = {std::cos(a), 0, -std::sin(a)};
    r.c[2] = {std::sin(a), 0, std::cos(a)};
    return r;
}
Rot RotZ(double a) {
    Rot r;
    r.c[0] = {std::cos(a), std::sin(a), 0};
    r.c[1] = {-std::sin(a), std::cos(a), 0};
    return r;
}

// Turns (forward, up) by angle a in the leg's sagittal plane, as the body
// model does: positive takes a downward vector towards "forward".
void Swing(double a, double& forward, double& up) {
    const double f = forward * std::cos(a) - up * std::sin(a);
    const double u = forward * std::sin(a) + up * std::cos(a);
    forward = f;
    up = u;
}

struct LegPoints {
    Vec3d mount, knee, paw;  // body frame
};

LegPoints LegChain(int leg, const std::array<double, 3>& j) {
    const bool fore = leg == 0 || leg == 2;
    const bool left = leg == 0 || leg == 1;
    const LegLinks& l = fore ? FORE : HIND;
    const double fs = fore ? 1.0 : -1.0;
    const double ss = left ? 1.0 : -1.0;
    auto to_body = [&](double f, double o, double u) {
        return Vec3d{fs * (l.mount_x + f), ss * (l.mount_y + o), u};
    };
    double kf = l.upper_forward, ko = 0.0, ku = l.upper_up;
    Swing(j[1], ko, ku);
    Swing(j[0], kf, ku);
    double pf = l.lower_forward, po = l.lower_outward, pu = l.lower_up;
    Swing(j[2], pf, pu);
    pf += l.upper_forward;
    pu += l.upper_up;
    Swing(j[1], po, pu);
    Swing(j[0], pf, pu);
    return {to_body(0, 0, 0), to_body(kf, ko, ku), to_body(pf, po, pu)};
}

OrientedBox AxisBox(const Rot& r, const Vec3d& origin, const double lo[3], const double hi[3]) {
    OrientedBox b;
    const Vec3d local{(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
    b.centre = Add(origin, r * local);
    for (int i = 0; i < 3; ++i) {
        b.axis[i] = r.c[i];
        b.half[i] = (hi[i] - lo[i]) / 2;
    }
    return b;
}

// A box around the segment a..b, `half` thick, its second axis as close to
// `side` as the segment allows.
OrientedBox SegmentBox(const Vec3d& a, const Vec3d& b, double half, const Vec3d& side) {
    OrientedBox box;
    const Vec3d d = Sub(b, a);
    box.axis[0] = Normalised(d);
    box.axis[1] = Normalised(Sub(side, Scale(box.axis[0], Dot(side, box.axis[0]))));
    box.axis[2] = Cross(box.axis[0], box.axis[1]);
    box.centre = Scale(Add(a, b), 0.5);
    box.half[0] = std::sqrt(Dot(d, d)) / 2 + half * 0.5;
    box.half[1] = half;
    box.half[2] = half;
    return box;
}

Rot HeadRotation(const JointAngles& j) {
    // Positive tilt looks up, positive pan looks left, positive roll lifts
    // the head's left side: OPEN-R's signs for PRM:/r1/c1-Joint2:j1..j3.
    return RotY(-j.tilt) * RotZ(j.pan) * RotX(j.roll);
}

Rot BodyRotation(const RobotState& robot) { return RotZ(robot.heading); }

Vec3d BodyOrigin(const RobotState& robot) { return {robot.x, robot.y, BodyHeight(robot.joints)}; }

}  // namespace

JointAngles StandingJoints() {
    constexpr double DEG = 3.14159265358979323846 / 180.0;
    JointAngles j;
    for (auto& leg : j.legs) leg = {0.0 * DEG, 8.0 * DEG, 30.0 * DEG};
    return j;
}

double BodyHeight(const JointAngles& joints) {
    double lowest = 0.0;
    for (int leg = 0; leg < 4; ++leg)
        lowest = std::min(lowest, LegChain(leg, joints.legs[leg]).paw.z);
    return -lowest + PAW_RADIUS;
}

RobotFigure PoseRobot(const RobotState& robot) {
    RobotFigure fig;
    const Rot body = BodyRotation(robot);
    const Vec3d origin = BodyOrigin(robot);
    fig.boxes.push_back(AxisBox(body, origin, BODY_LO, BODY_HI));
    fig.parts.push_back(RobotPart::BODY);
    fig.boxes.push_back(AxisBox(body, origin, NECK_LO, NECK_HI));
    fig.parts.push_back(RobotPart::NECK);
    const Rot head = body * HeadRotation(robot.joints);
    fig.boxes.push_back(AxisBox(head, Add(origin, body * NECK_TILT_PIVOT), HEAD_LO, HEAD_HI));
    fig.parts.push_back(RobotPart::HEAD);
    for (int leg = 0; leg < 4; ++leg) {
        const LegPoints p = LegChain(leg, robot.joints.legs[leg]);
        const Vec3d side = body.c[1];
        const Vec3d mount = Add(origin, body * p.mount);
        const Vec3d knee = Add(origin, body * p.knee);
        const Vec3d paw = Add(origin, body * p.paw);
        fig.boxes.push_back(SegmentBox(mount, knee, UPPER_LEG_HALF, side));
        fig.parts.push_back(RobotPart::LEG);
        fig.boxes.push_back(SegmentBox(knee, paw, LOWER_LEG_HALF, side));
        fig.parts.push_back(RobotPart::LEG);
    }
    // Every box lies within this sphere around the body centre.
    fig.bound_centre = origin;
    double radius = 0.0;
    for (const OrientedBox& b : fig.boxes) {
        const Vec3d d = Sub(b.centre, origin);
        const double reach =
            std::sqrt(Dot(d, d)) +
            std::sqrt(b.half[0] * b.half[0] + b.half[1] * b.half[1] + b.half[2] * b.half[2]);
        radius = std::max(radius, reach);
    }
    fig.bound_radius = radius;
    return fig;
}

CameraPose RobotCameraPose(const RobotState& robot) {
    const Rot body = BodyRotation(robot);
    const Rot head = body * HeadRotation(robot.joints);
    const Vec3d eye = Add(Add(BodyOrigin(robot), body * NECK_TILT_PIVOT), head * CAMERA_FROM_TILT);
    // Camera axes in the head frame: x right = -left, y down = -up, z forward.
    return PoseFromAxes(eye, Scale(head.c[1], -1.0), Scale(head.c[2], -1.0), head.c[0]);
}

}  // namespace camera
