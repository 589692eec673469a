#include <math.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/core_macro.h>
#include "Goalie.h"
#include "entry.h"

static const char* const CAMERA_LOCATOR = "PRM:/r1/c1/c2/c3/i1-FbkImageSensor:F1";

Goalie::Goalie()
    : camera_(oprimitiveID_UNDEF), images_(0), lastSeen_(0), bearing_(0.0), elevation_(0.0),
      seen_(false), lastHeard_(-1000), lookingOut_(false) {}

OStatus Goalie::DoInit(const OSystemEvent& event) {
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    if (!body_.Open("Goalie")) return oFAIL;
    if (OPENR::OpenPrimitive(CAMERA_LOCATOR, &camera_) != oSUCCESS) {
        OSYSLOG1((osyslogERROR, "Goalie: cannot open %s", CAMERA_LOCATOR));
        return oFAIL;
    }
    if (!LoadBallColours("Goalie", "BALL_COLOUR", camera_)) return oFAIL;
    talk_.Open("Goalie");  // without it the Goalie keeps goal on its own camera
    return oSUCCESS;
}

OStatus Goalie::DoStart(const OSystemEvent& event) {
    body_.Start();
    body_.SendNext(subject[sbjMove]);
    body_.SendNext(subject[sbjMove]);
    subject[sbjMove]->NotifyObservers();
    ENABLE_ALL_SUBJECT;
    ASSERT_READY_TO_ALL_OBSERVER;
    talk_.Listen(myOID_, Extra_Entry[entryHearCont]);
    return oSUCCESS;
}

OStatus Goalie::DoStop(const OSystemEvent& event) {
    DISABLE_ALL_SUBJECT;
    DEASSERT_READY_TO_ALL_OBSERVER;
    OSYSPRINT(("Goalie: %d images, %d kicks, ball %s at %.0f degrees\n", images_, body_.legs.kicks,
               seen_ ? "seen" : "not seen", bearing_));
    OSYSPRINT(("Goalie: %d team messages heard\n", talk_.HeardCount()));
    return oSUCCESS;
}

OStatus Goalie::DoDestroy(const OSystemEvent& event) {
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void Goalie::Notify(const ONotifyEvent& event) {
    images_++;
    BallSight ball = FindBall((OFbkImageVectorData*)event.Data(0));
    if (ball.seen) {
        double pan = body_.Head(PLAYER_PAN), tilt = body_.Head(PLAYER_TILT);
        bearing_ = pan - ball.rightDeg;
        elevation_ = tilt - ball.downDeg;
        body_.AimHead(tilt - GOALIE_GAIN * ball.downDeg, pan - GOALIE_GAIN * ball.rightDeg);
        if (!seen_) OSYSPRINT(("Goalie: ball found at %.0f degrees\n", bearing_));
        seen_ = true;
        lastSeen_ = images_;
    } else if (images_ - lastSeen_ > GOALIE_LOST_IMAGES) {
        if (seen_) OSYSPRINT(("Goalie: ball lost\n"));
        seen_ = false;
    }
    bool teamSees = !seen_ && images_ - lastHeard_ <= GOALIE_TEAM_IMAGES;
    if (!seen_ && teamSees != lookingOut_) {
        OSYSPRINT(("Goalie: %s\n", teamSees ? "a teammate sees the ball; looking out for it"
                                              : "sweeping for the ball"));
        lookingOut_ = teamSees;
    }
    if (teamSees) {
        // Out on the field, where the teammate is at it.
        body_.AimHead(-15.0, 0.0);
    } else if (!seen_) {
        // Sweeping, now far and now near.
        body_.AimHead((images_ / 80) % 2 ? -55.0 : -15.0, PLAYER_PAN_LIMIT * sin(images_ * 0.04));
    }
    bool close = seen_ && elevation_ < GOALIE_CLOSE_TILT_DEG && fabs(bearing_) < GOALIE_FACE_DEG;
    if (close && body_.legs.walkCycles < GOALIE_MAX_WALK_CYCLES) {
        body_.legs.Request(GAIT_WALK);
        if (fabs(bearing_) < GOALIE_KICK_DEG && body_.legs.kickLeg < 0)
            body_.legs.RequestKick(bearing_ >= 0.0 ? GAIT_LEFT_FORE : GAIT_RIGHT_FORE);
    } else if (!close && body_.legs.walkCycles > 0) {
        // Back into the goal, as many cycles as it walked out.
        body_.legs.Request(GAIT_BACK);
    } else if (seen_ && fabs(bearing_) > GOALIE_FACE_DEG) {
        body_.legs.Request(bearing_ > 0.0 ? GAIT_TURN_LEFT : GAIT_TURN_RIGHT);
    } else {
        body_.legs.Request(GAIT_STAND);
    }
    observer[event.ObsIndex()]->AssertReady();
}

void Goalie::Ready(const OReadyEvent& event) {
    if (!event.IsAssert()) return;
    body_.SendNext(subject[sbjMove]);
    subject[sbjMove]->NotifyObservers();
}

void Goalie::HearCont(ANTENVMSG msg) {
    TeamSighting s;
    if (talk_.Heard(msg, &s)) {
        SystemTime now;
        GetSystemTime(&now);
        OSYSPRINT(("Goalie: heard %s: ball at %.1f degrees (its image %d) at %lu.%06lu s\n",
                   s.sender, s.bearingDeg, s.image, (unsigned long)now.seconds,
                   (unsigned long)now.useconds));
        lastHeard_ = images_;
    }
    talk_.Listen(myOID_, Extra_Entry[entryHearCont]);
}
