// How the legs carry the body over flat ground: the pose the body takes on
// its four paws, and how far it moves when the paws that touch the ground
// move in the body frame. Pure functions of the geometry and the paw
// positions; no kernel, no clock, no global state.
//
// Paws are given in the body frame of ers210_geometry.h (x forward, y left,
// z up, mm), as arrays indexed by Leg: LEFT_FORE, LEFT_HIND, RIGHT_FORE,
// RIGHT_HIND.
//
// Sign conventions: pitch is positive nose-up, roll is positive left side up
// (right side down), both relative to the ground; a heading change is
// positive counter-clockwise seen from above (a left turn).
#pragma once

#include <random>

#include "ers210_geometry.h"

namespace openr {
namespace body {

// A paw whose ball is within this of the ground plane counts as touching it:
// the model is rigid, and a real leg's compliance closes gaps of this size.
constexpr double CONTACT_TOLERANCE_MM = 1.0;

struct Stance {
    double height_mm = 0.0;  // body origin to the ground plane, along its normal
    double pitch_rad = 0.0;  // positive nose-up
    double roll_rad = 0.0;   // positive left side up
    bool contact[4] = {false, false, false, false};
    // No set of paws holds the centre of mass over its support polygon: the
    // body would tip over. The pose is still the one on the lowest paws, the
    // supporting plane whose polygon comes nearest to the centre of mass.
    bool falls = false;
    Vec3 up{0.0, 0.0, 1.0};  // the ground's upward normal, in the body frame
};

// The pose of the body resting on its paws on flat ground. The ground is the
// supporting plane under the paw balls (radius geometry.paw_radius): through
// three paws with every paw on or above it, and among those the one whose
// support polygon holds the centre of mass projected along the plane's
// normal (if two do, the one nearer the body's own level). Only when no three paws span a plane
// (collinear paws) is the body balanced on two, or on one. The centre of
// mass is in the body frame; the ERS-210 description gives none, so it
// defaults to the body origin.
Stance StanceOnFlatGround(const Ers210Geometry& geometry, const Vec3 paws[4],
                          const Vec3& centre_of_mass = Vec3{});

// A planar rigid motion of the body: translation in mm and heading change in
// radians, expressed in the body frame before the motion.
struct Step2D {
    double dx_mm = 0.0;
    double dy_mm = 0.0;
    double dtheta_rad = 0.0;
};

// How the body moves between two frames of paw positions. Paws in contact in
// both frames do not slip, so their apparent motion in the body frame is the
// inverse of the body's motion: the least-squares rigid fit (2D Procrustes)
// of their x-y positions, inverted. The z coordinate is dropped rather than
// projected onto the ground plane; the error is of the order of (1 - cos)
// of the body's tilt, well under a percent at the tilts a stance takes. One
// such paw gives a translation only; none gives no motion.
Step2D ContactDisplacement(const Vec3 before[4], const Vec3 after[4], const bool contact_before[4],
                           const bool contact_after[4]);

// The step with seeded slip noise: each translation component is perturbed
// with standard deviation slip_sigma times the translation's length, the
// heading change with slip_sigma times its size, so a body that does not
// move does not drift. slip_sigma is a fraction (0.05 = 5 %).
Step2D AddSlipNoise(const Step2D& step, double slip_sigma, std::mt19937& rng);

}  // namespace body
}  // namespace openr
