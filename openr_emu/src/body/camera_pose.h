// Where the head's camera is and where it looks, in the floor's frame, from
// the body's pose on the floor and the neck's three joints.
//
// The output is camera_model's CameraPose (camera/image.h) field for field;
// openr_emu does not depend on camera_model, so the struct is declared here
// again and the two must stay identical: position in mm (x, y on the floor,
// z up); rotation column-major, taking camera-frame vectors to floor-frame
// vectors; camera frame x to the image's right, y down the image, z along
// the optical axis.
#pragma once

#include "ers210_geometry.h"

namespace openr {
namespace body {

struct CameraPose {
    double position[3] = {0.0, 0.0, 0.0};
    double rotation[9] = {0.0, -1.0, 0.0, 0.0, 0.0, -1.0, 1.0, 0.0, 0.0};  // level, along +x
};

// The body on the floor: its origin's place and heading (counter-clockwise
// from the floor's x axis), its height above the floor, and its tilt (pitch
// positive nose-up, roll positive left side up, as in stance.h).
struct BodyOnFloor {
    double x_mm = 0.0;
    double y_mm = 0.0;
    double heading_rad = 0.0;
    double height_mm = 0.0;
    double pitch_rad = 0.0;
    double roll_rad = 0.0;
};

// The ERS-210's head chain ([TK] ERS-210.kin, as in ers210_geometry.cpp):
// tilt turns the head about the body's lateral axis through
// geometry.neck_tilt_pivot, positive raising the nose (OPEN-R's range -82
// to 43 deg, negative looking down); pan turns it about the tilted head's
// vertical axis through the same pivot, positive to the left; roll turns it
// about its forward axis, positive lifting the left side. The camera sits
// geometry.camera_from_tilt from the pivot, on the roll axis, looking along
// the head's forward axis. Angles in radians.
CameraPose CameraPoseOnFloor(const Ers210Geometry& geometry, const BodyOnFloor& body, double tilt,
                             double pan, double roll);

}  // namespace body
}  // namespace openr
