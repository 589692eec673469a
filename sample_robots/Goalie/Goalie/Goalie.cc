#include <math.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/core_macro.h>
#include "Goalie.h"
#include "entry.h"

Goalie::Goalie() : lastHeard_(-1000), lookingOut_(false) {}

OStatus Goalie::DoInit(const OSystemEvent& event) {
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    if (!body_.Open("Goalie") || !ball_.Open("Goalie")) return oFAIL;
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
    ball_.Report("Goalie", body_.legs.kicks);
    OSYSPRINT(("Goalie: %d team messages heard\n", talk_.HeardCount()));
    return oSUCCESS;
}

OStatus Goalie::DoDestroy(const OSystemEvent& event) {
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void Goalie::Notify(const ONotifyEvent& event) {
    ball_.See("Goalie", (OFbkImageVectorData*)event.Data(0), body_, GOALIE_GAIN,
              GOALIE_LOST_IMAGES);
    bool teamSees = !ball_.seen && ball_.images - lastHeard_ <= GOALIE_TEAM_IMAGES;
    if (!ball_.seen && teamSees != lookingOut_) {
        OSYSPRINT(("Goalie: %s\n", teamSees ? "a teammate sees the ball; looking out for it"
                                            : "sweeping for the ball"));
        lookingOut_ = teamSees;
    }
    if (teamSees) {
        // Out on the field, where the teammate is at it.
        body_.AimHead(-15.0, 0.0);
    } else if (!ball_.seen) {
        // Sweeping, now far and now near.
        body_.AimHead((ball_.images / 80) % 2 ? -55.0 : -15.0,
                      PLAYER_PAN_LIMIT * sin(ball_.images * 0.04));
    }
    bool close = ball_.seen && ball_.elevation < GOALIE_CLOSE_TILT_DEG &&
                 fabs(ball_.bearing) < GOALIE_FACE_DEG;
    if (close && body_.legs.walkCycles < GOALIE_MAX_WALK_CYCLES) {
        body_.legs.Request(GAIT_WALK);
        if (fabs(ball_.bearing) < GOALIE_KICK_DEG && body_.legs.kickLeg < 0)
            body_.legs.RequestKick(ball_.bearing >= 0.0 ? GAIT_LEFT_FORE : GAIT_RIGHT_FORE);
    } else if (!close && body_.legs.walkCycles > 0) {
        // Back into the goal, as many cycles as it walked out.
        body_.legs.Request(GAIT_BACK);
    } else if (ball_.seen && fabs(ball_.bearing) > GOALIE_FACE_DEG) {
        body_.legs.Request(ball_.bearing > 0.0 ? GAIT_TURN_LEFT : GAIT_TURN_RIGHT);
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
        lastHeard_ = ball_.images;
    }
    talk_.Listen(myOID_, Extra_Entry[entryHearCont]);
}
