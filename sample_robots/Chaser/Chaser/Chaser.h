// Chaser: the sample team's forward. It finds the orange ball with its own
// colour table (design data BALL_COLOUR in channel 0 of the colour detection
// engine), keeps it in the middle of the image with its head, and walks
// towards it: straight when the ball is ahead, on a curve when it is off to
// a side, turning on the spot when it is far round. With the head tilted
// well down at a large ball it kicks with the fore leg on the ball's side.
// With the ball lost for a second it turns on the spot, towards where it
// saw the ball last, until it finds it again.
#ifndef Chaser_h_DEFINED
#define Chaser_h_DEFINED

#include <OPENR/OObject.h>
#include <OPENR/OSubject.h>
#include <OPENR/OObserver.h>
#include "def.h"
#include "BallWatch.h"
#include "PlayerBody.h"
#include "TeamTalk.h"

const double CHASER_GAIN = 0.6;              // share of the ball's image angle the head turns
const double CHASER_AHEAD_DEG = 15.0;        // ball bearing within this: walk straight
const double CHASER_ROUND_DEG = 40.0;        // beyond this: turn on the spot
const double CHASER_CLOSE_TILT_DEG = -45.0;  // the ball this far below the horizon is close
const int CHASER_CLOSE_PIXELS = 300;         // and this large in layer C
const double CHASER_KICK_DEG = 25.0;         // and within this bearing: kick
const int CHASER_LOST_IMAGES = 25;           // a second
const int CHASER_TALK_IMAGES = 5;            // a sighting to the team every 0.2 s
const int CHASER_LOOK_IMAGES = 60;           // the head alone looks round first

class Chaser : public OObject {
public:
    Chaser();
    virtual ~Chaser() {}

    OSubject* subject[numOfSubject];
    OObserver* observer[numOfObserver];

    virtual OStatus DoInit(const OSystemEvent& event);
    virtual OStatus DoStart(const OSystemEvent& event);
    virtual OStatus DoStop(const OSystemEvent& event);
    virtual OStatus DoDestroy(const OSystemEvent& event);

    void Ready(const OReadyEvent& event);
    void Notify(const ONotifyEvent& event);
    void TalkCont(ANTENVMSG msg);

private:
    PlayerBody body_;
    TeamTalk talk_;  // tells the teammates where it sees the ball
    BallWatch ball_;  // where it sees the ball
};

#endif
