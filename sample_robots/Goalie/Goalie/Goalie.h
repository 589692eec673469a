// Goalie: the sample team's keeper. It finds the orange ball with the same
// colour table as the Chaser and follows it with its head; it stays in its
// goal, turning on the spot to face the ball when the ball is off to a
// side, so that it stands between ball and goal. A ball that comes close
// (head tilted well down) it walks at and kicks away with the fore leg on
// the ball's side, for a few steps at most, and then walks back as far as
// it came, so that it does not leave its area. With the ball out of sight it
// stands and sweeps its head, unless a teammate (the Chaser, over TeamTalk)
// said it sees the ball in the last second: the ball is then out on the
// field, and the Goalie looks out ahead for it instead.
#ifndef Goalie_h_DEFINED
#define Goalie_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include "def.h"
#include "BallWatch.h"
#include "PlayerBody.h"
#include "TeamTalk.h"

const double GOALIE_GAIN = 0.6;
const double GOALIE_FACE_DEG = 25.0;         // ball bearing beyond this: turn to it
const double GOALIE_CLOSE_TILT_DEG = -35.0;  // the ball this far below the horizon: go for it
const double GOALIE_KICK_DEG = 25.0;
const int GOALIE_MAX_WALK_CYCLES = 3;  // about 225 mm out of the goal
const int GOALIE_LOST_IMAGES = 25;
const int GOALIE_TEAM_IMAGES = 25;  // a teammate's sighting counts for a second

class Goalie : public OObject {
public:
    Goalie();
    virtual ~Goalie() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Ready(const OReadyEvent& event);
    void Notify(const ONotifyEvent& event);
    void HearCont(ANTENVMSG msg);

private:
    PlayerBody body_;
    TeamTalk talk_;
    int lastHeard_;  // the image at which a teammate last reported the ball
    bool lookingOut_;
    BallWatch ball_;  // where it sees the ball
};

#endif
