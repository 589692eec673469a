#include <math.h>
#include <OPENR/OSyslog.h>
#include <OPENR/OPENRAPI.h>
#include <OPENR/core_macro.h>
#include "Chaser.h"
#include "entry.h"

Chaser::Chaser() {}

OStatus Chaser::DoInit(const OSystemEvent& event) {
    NEW_ALL_SUBJECT_AND_OBSERVER;
    REGISTER_ALL_ENTRY;
    SET_ALL_READY_AND_NOTIFY_ENTRY;
    if (!body_.Open("Chaser") || !ball_.Open("Chaser")) return oFAIL;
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
    ball_.Report("Chaser", body_.legs.kicks);
    OSYSPRINT(("Chaser: %d team messages sent\n", talk_.Sent()));
    return oSUCCESS;
}

OStatus Chaser::DoDestroy(const OSystemEvent& event) {
    DELETE_ALL_SUBJECT_AND_OBSERVER;
    return oSUCCESS;
}

void Chaser::Notify(const ONotifyEvent& event) {
    BallSight ball = ball_.See("Chaser", (OFbkImageVectorData*)event.Data(0), body_, CHASER_GAIN,
                               CHASER_LOST_IMAGES);
    if (ball.seen && ball_.images % CHASER_TALK_IMAGES == 0) {
        talk_.Tell(myOID_, Extra_Entry[entryTalkCont], ball_.images, ball_.bearing,
                   ball_.elevation);
    }
    bool lost = !ball_.seen && ball_.images - ball_.lastSeen > CHASER_LOST_IMAGES;
    // Searching, the head sweeps from side to side, now far and now near.
    if (lost || ball_.lastSeen == 0)
        body_.AimHead((ball_.images / 63) % 2 ? -55.0 : -20.0,
                      PLAYER_PAN_LIMIT * sin(ball_.images * 0.1));
    if (ball_.lastSeen == 0 && ball_.images < CHASER_LOOK_IMAGES) {
        // At first only the head looks round.
        body_.legs.Request(GAIT_STAND);
    } else if (lost || ball_.lastSeen == 0) {
        body_.legs.Request(ball_.bearing >= 0.0 ? GAIT_TURN_LEFT : GAIT_TURN_RIGHT);
    } else if (fabs(ball_.bearing) > CHASER_ROUND_DEG) {
        body_.legs.Request(ball_.bearing > 0.0 ? GAIT_TURN_LEFT : GAIT_TURN_RIGHT);
    } else if (fabs(ball_.bearing) > CHASER_AHEAD_DEG) {
        body_.legs.Request(ball_.bearing > 0.0 ? GAIT_ARC_LEFT : GAIT_ARC_RIGHT);
    } else {
        body_.legs.Request(GAIT_WALK);
    }
    if (ball.seen && ball_.elevation < CHASER_CLOSE_TILT_DEG &&
        ball.pixels >= CHASER_CLOSE_PIXELS && fabs(ball_.bearing) < CHASER_KICK_DEG &&
        body_.legs.kickLeg < 0) {
        body_.legs.RequestKick(ball_.bearing >= 0.0 ? GAIT_LEFT_FORE : GAIT_RIGHT_FORE);
    }
    observer[event.ObsIndex()]->AssertReady();
}

void Chaser::Ready(const OReadyEvent& event) {
    if (!event.IsAssert()) return;
    body_.SendNext(subject[sbjMove]);
    subject[sbjMove]->NotifyObservers();
}

void Chaser::TalkCont(ANTENVMSG msg) { talk_.SendCont(msg); }
