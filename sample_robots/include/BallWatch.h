// BallWatch: what the Chaser and the Goalie keep of the ball. It opens the
// camera and sets the ball's colour table (design data BALL_COLOUR); each
// image it looks for the ball and, when it is there, turns the head towards
// it by a share of its angle in the image and notes where it is from the
// body; the ball counts as lost after some images without it.
#ifndef BallWatch_h_DEFINED
#define BallWatch_h_DEFINED

#include <OPENR/OPENRAPI.h>
#include <OPENR/OSyslog.h>
#include "BallSight.h"
#include "PlayerBody.h"

static const char* const BALL_WATCH_CAMERA = "PRM:/r1/c1/c2/c3/i1-FbkImageSensor:F1";

struct BallWatch {
    OPrimitiveID camera;
    int images;
    int lastSeen;      // the image the ball was last seen in
    double bearing;    // the ball's direction from the body, degrees, left positive
    double elevation;  // below the horizon negative, degrees
    bool seen;

    BallWatch()
        : camera(oprimitiveID_UNDEF), images(0), lastSeen(0), bearing(0.0), elevation(0.0),
          seen(false) {}

    // Opens the camera and loads the colour table; false (logged as who) on failure.
    bool Open(const char* who) {
        if (OPENR::OpenPrimitive(BALL_WATCH_CAMERA, &camera) != oSUCCESS) {
            OSYSLOG1((osyslogERROR, "%s: cannot open %s", who, BALL_WATCH_CAMERA));
            return false;
        }
        return LoadBallColours(who, "BALL_COLOUR", camera);
    }

    // One image: where the ball is in it. Seen, the head turns towards it by
    // gain of its angle, from where the head was when the image was taken;
    // unseen for more than lostImages images, it is lost. Found and lost are
    // said on the console as who.
    BallSight See(const char* who, OFbkImageVectorData* image, PlayerBody& body, double gain,
                  int lostImages) {
        images++;
        BallSight ball = FindBall(image);
        if (ball.seen) {
            double pan = body.Head(PLAYER_PAN), tilt = body.Head(PLAYER_TILT);
            bearing = pan - ball.rightDeg;
            elevation = tilt - ball.downDeg;
            body.AimHead(tilt - gain * ball.downDeg, pan - gain * ball.rightDeg);
            if (!seen) OSYSPRINT(("%s: ball found at %.0f degrees\n", who, bearing));
            seen = true;
            lastSeen = images;
        } else if (images - lastSeen > lostImages) {
            if (seen) OSYSPRINT(("%s: ball lost\n", who));
            seen = false;
        }
        return ball;
    }

    // The last words of a run: images, kicks, and where the ball was.
    void Report(const char* who, int kicks) const {
        OSYSPRINT(("%s: %d images, %d kicks, ball %s at %.0f degrees\n", who, images, kicks,
                   seen ? "seen" : "not seen", bearing));
    }
};

#endif
