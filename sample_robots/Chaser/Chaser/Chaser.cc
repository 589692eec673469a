#include <math.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/core_macro.h>
#include "Chaser.h"
#include "entry.h"

static const char* const CAMERA_LOCATOR = "PRM:/r1/c1/c2/c3/i1-FbkImageSensor:F1";

Chaser::Chaser()
    : camera_(oprimitiveID_UNDEF), images_(0), lastSeen_(0), bearing_(0.0), elevation_(0.0),
      seen_(false) {}

OStatus Chaser::DoInit(const OSystemEvent& event) {
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    if (!body_.Open("Chaser")) return oFAIL;
    if (OPENR::OpenPrimitive(CAMERA_LOCATOR, &camera_) != oSUCCESS) {
        OSYSLOG1((osyslogERROR, "Chaser: cannot open %s", CAMERA_LOCATOR));
        return oFAIL;
    }
    if (!LoadBallColours("Chaser", "BALL_COLOUR", camera_)) return oFAIL;
    talk_.Open("Chaser");  // without it the Chaser plays on, alone
    return oSUCCESS;
}

OStatus Chaser::DoStart(const OSystemEvent& event) {
    body_.Start();
    body_.SendNext(subject[sbjMove]);
    body_.SendNext(subject[sbjMove]);
    subject[sbjMove]->NotifyObservers();
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    return oSUCCESS;
}

OStatus Chaser::DoStop(const OSystemEvent& event) {
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    OSYSPRINT(("Chaser: %d images, %d kicks, ball %s at %.0f degrees\n", images_, body_.legs.kicks,
               seen_ ? "seen" : "not seen", bearing_));
    OSYSPRINT(("Chaser: %d team messages sent\n", talk_.Sent()));
    return oSUCCESS;
}

OStatus Chaser::DoDestroy(const OSystemEvent& event) {
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void Chaser::Notify(const ONotifyEvent& event) {
    images_++;
    BallSight ball = FindBall((OFbkImageVectorData*)event.Data(0));
    if (ball.seen) {
        // From where the head was when the image was taken.
        double pan = body_.Head(PLAYER_PAN), tilt = body_.Head(PLAYER_TILT);
        bearing_ = pan - ball.rightDeg;
        elevation_ = tilt - ball.downDeg;
        body_.AimHead(tilt - CHASER_GAIN * ball.downDeg, pan - CHASER_GAIN * ball.rightDeg);
        if (!seen_) OSYSPRINT(("Chaser: ball found at %.0f degrees\n", bearing_));
        seen_ = true;
        lastSeen_ = images_;
        if (images_ % CHASER_TALK_IMAGES == 0) {
            talk_.Tell(myOID_, Extra_Entry[entryTalkCont], images_, bearing_, elevation_);
        }
    } else if (images_ - lastSeen_ > CHASER_LOST_IMAGES) {
        if (seen_) OSYSPRINT(("Chaser: ball lost\n"));
        seen_ = false;
    }
    bool lost = !seen_ && images_ - lastSeen_ > CHASER_LOST_IMAGES;
    // Searching, the head sweeps from side to side, now far and now near.
    if (lost || lastSeen_ == 0)
        body_.AimHead((images_ / 63) % 2 ? -55.0 : -20.0, PLAYER_PAN_LIMIT * sin(images_ * 0.1));
    if (lastSeen_ == 0 && images_ < CHASER_LOOK_IMAGES) {
        // At first only the head looks round.
        body_.legs.Request(GAIT_STAND);
    } else if (lost || lastSeen_ == 0) {
        body_.legs.Request(bearing_ >= 0.0 ? GAIT_TURN_LEFT : GAIT_TURN_RIGHT);
    } else if (fabs(bearing_) > CHASER_ROUND_DEG) {
        body_.legs.Request(bearing_ > 0.0 ? GAIT_TURN_LEFT : GAIT_TURN_RIGHT);
    } else if (fabs(bearing_) > CHASER_AHEAD_DEG) {
        body_.legs.Request(bearing_ > 0.0 ? GAIT_ARC_LEFT : GAIT_ARC_RIGHT);
    } else {
        body_.legs.Request(GAIT_WALK);
    }
    if (ball.seen && elevation_ < CHASER_CLOSE_TILT_DEG && ball.pixels >= CHASER_CLOSE_PIXELS &&
        fabs(bearing_) < CHASER_KICK_DEG && body_.legs.kickLeg < 0) {
        body_.legs.RequestKick(bearing_ >= 0.0 ? GAIT_LEFT_FORE : GAIT_RIGHT_FORE);
    }
    observer[event.ObsIndex()]->AssertReady();
}

void Chaser::Ready(const OReadyEvent& event) {
    if (!event.IsAssert()) return;
    body_.SendNext(subject[sbjMove]);
    subject[sbjMove]->NotifyObservers();
}

void Chaser::TalkCont(ANTENVMSG msg) { talk_.SendCont(msg); }
