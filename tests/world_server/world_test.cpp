// Tests the world's step (world/step.h, world/state.h): robots that stop at
// walls and at each other, the ball's friction and its bounces off walls,
// posts and robots with coefficient 0.5, kicks, goals and the ball's
// replacement when it leaves the field; moves cut to what legs can do and swept
// against walls; placements refused with a reason; and the determinism test: 10,000
// ticks of 4 robots chasing and kicking the ball give the same state hash
// twice with one seed and a different one with another seed.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "world/field.h"
#include "world/rng.h"
#include "world/state.h"
#include "world/step.h"

namespace world {
namespace {

constexpr double PI = 3.14159265358979323846;

Robot MakeRobot(int id, double x, double y, double heading, Team team = Team::Red) {
    Robot r;
    r.id = id;
    r.name = "robot" + std::to_string(id);
    r.team = team;
    r.x = x;
    r.y = y;
    r.heading = heading;
    return r;
}

RobotInput Walk(double dx, double dy = 0.0, double dtheta = 0.0) {
    RobotInput in;
    in.dx = dx;
    in.dy = dy;
    in.dtheta = dtheta;
    return in;
}

// A spec whose ball rolls without friction, so speeds before and after a
// bounce compare exactly.
FieldSpec FrictionlessSpec() {
    FieldSpec spec = DefaultField2004();
    spec.ball_deceleration = 0.0;
    return spec;
}

// Steps with no robots' input until pred holds or max_ticks pass.
template <class Pred>
int StepUntil(const FieldSpec& spec, WorldState& state, Rng& rng, Pred pred, int max_ticks) {
    for (int t = 0; t < max_ticks; ++t) {
        Step(spec, state, {}, rng);
        if (pred(state)) return t + 1;
    }
    return -1;
}

TEST(WorldStepTest, RobotStopsAtWall) {
    const FieldSpec spec = DefaultField2004();
    const double wall_y = spec.HalfWidth() + spec.wall_margin;
    WorldState state;
    state.robots.push_back(MakeRobot(1, 0.0, wall_y - ERS210_BODY_WIDTH / 2.0 - 10.0, 0.0));
    Rng rng(1);
    // Sideways towards the wall, 3 mm a tick: three moves fit, the fourth does not.
    for (int t = 0; t < 10; ++t) Step(spec, state, {Walk(0.0, 3.0)}, rng);
    const Robot& robot = state.robots[0];
    EXPECT_TRUE(robot.blocked);
    EXPECT_NEAR(robot.y, wall_y - ERS210_BODY_WIDTH / 2.0 - 1.0, 1e-9);
    EXPECT_NEAR(robot.distance_walked, 9.0, 1e-9);
    // A move away from the wall is allowed again.
    Step(spec, state, {Walk(0.0, -3.0)}, rng);
    EXPECT_FALSE(state.robots[0].blocked);
    EXPECT_NEAR(state.robots[0].y, wall_y - ERS210_BODY_WIDTH / 2.0 - 4.0, 1e-9);
}

TEST(WorldStepTest, TurnIntoWallIsRefusedToo) {
    const FieldSpec spec = DefaultField2004();
    const double wall_y = spec.HalfWidth() + spec.wall_margin;
    WorldState state;
    // Lying along the wall, its long side 5 mm from it: turning would swing a corner into it.
    state.robots.push_back(MakeRobot(1, 0.0, wall_y - ERS210_BODY_WIDTH / 2.0 - 5.0, 0.0));
    Rng rng(1);
    Step(spec, state, {Walk(0.0, 0.0, 0.3)}, rng);
    EXPECT_TRUE(state.robots[0].blocked);
    EXPECT_EQ(state.robots[0].heading, 0.0);
}

TEST(WorldStepTest, AMoveIsCutToWhatLegsCanDoInATick) {
    const FieldSpec spec = DefaultField2004();
    WorldState state;
    state.robots.push_back(MakeRobot(1, 0.0, 0.0, 0.0));
    Rng rng(1);
    // 100 m forward and a full turn asked for in one tick: the legs give 40 mm and 0.1 rad.
    Step(spec, state, {Walk(100000.0, 0.0, 6.0)}, rng);
    EXPECT_NEAR(state.robots[0].x, 40.0, 1e-9);
    EXPECT_NEAR(state.robots[0].heading, 0.1, 1e-12);
    EXPECT_NEAR(state.robots[0].distance_walked, 40.0, 1e-9);
    // A move within the bound is not touched.
    Step(spec, state, {Walk(20.0)}, rng);
    EXPECT_NEAR(std::hypot(state.robots[0].x - 40.0, state.robots[0].y), 20.0, 1e-9);
}

// The legs rock the body to and fro within each step; walking is where it gets to. A robot
// that sways 10 mm sideways every tick while it goes 1 mm forward walks about the 250 mm it
// went in 2 s, not the 5 m its sway adds up to; placed elsewhere, it walks on from there.
TEST(WorldStepTest, TheBodysSwayIsNotCountedAsWalking) {
    const FieldSpec spec = DefaultField2004();
    WorldState state;
    state.robots.push_back(MakeRobot(1, 0.0, 0.0, 0.0));
    Rng rng(1);
    const int ticks = static_cast<int>(2.0 / spec.tick_s);
    for (int t = 0; t < ticks; ++t) Step(spec, state, {Walk(1.0, t % 2 == 0 ? 10.0 : -10.0)}, rng);
    const Robot& robot = state.robots[0];
    EXPECT_NEAR(robot.x, 250.0, 1e-9);
    EXPECT_NEAR(robot.distance_walked, 250.0, 12.0);
    // Straight on, every millimetre counts, at once (not only at the half-second marks).
    const double before = robot.distance_walked;
    Step(spec, state, {Walk(7.0)}, rng);
    EXPECT_NEAR(state.robots[0].distance_walked - before, 7.0, 0.2);
}

TEST(WorldStepTest, AMoveIsSweptSoItCannotJumpAWall) {
    // Legs far faster than the default: 320 mm a tick. A robot in the strip beside the +x
    // goal, lengthwise along y, 10 mm from the goal's side wall, steps backwards into the
    // goal box: the end pose alone touches nothing, the way there crosses the side wall.
    FieldSpec spec = DefaultField2004();
    spec.max_robot_speed = 40000.0;
    const FieldGeometry geometry = BuildGeometry(spec);
    const double x = spec.HalfLength() + 100.0;
    const double y0 = spec.goal_width / 2.0 + ERS210_BODY_LENGTH / 2.0 + 10.0;
    ASSERT_FALSE(RobotPlacementError(spec, geometry, x, y0, PI / 2.0));
    ASSERT_FALSE(RobotPlacementError(spec, geometry, x, y0 - 320.0, PI / 2.0));
    WorldState state;
    state.robots.push_back(MakeRobot(1, x, y0, PI / 2.0));
    Rng rng(1);
    Step(spec, geometry, state, {Walk(-320.0)}, rng);
    EXPECT_TRUE(state.robots[0].blocked);
    EXPECT_EQ(state.robots[0].y, y0);
}

TEST(WorldStepTest, PlacementsInAWallOrOffTheFieldAreRefusedWithAReason) {
    const FieldSpec spec = DefaultField2004();
    const FieldGeometry geometry = BuildGeometry(spec);
    EXPECT_FALSE(RobotPlacementError(spec, geometry, 0.0, 0.0, 0.0));
    EXPECT_FALSE(RobotPlacementError(spec, geometry, -1000.0, 600.0, PI / 2.0));
    const auto off = RobotPlacementError(spec, geometry, 99999.0, 0.0, PI);
    ASSERT_TRUE(off);
    EXPECT_NE(off->find("off the field"), std::string::npos) << *off;
    // The centre inside the walls, the body through one: 289 mm long facing the end wall.
    const auto through = RobotPlacementError(spec, geometry, 2250.0, 1000.0, 0.0);
    ASSERT_TRUE(through);
    EXPECT_NE(through->find("overlaps a wall"), std::string::npos) << *through;
    EXPECT_TRUE(RobotPlacementError(spec, geometry, 0.0, std::nan(""), 0.0));
    EXPECT_FALSE(BallPlacementError(spec, geometry, 0.0, 0.0));
    // In the goal box it would be a goal at the next tick; over the side line, out.
    const auto in_goal = BallPlacementError(spec, geometry, spec.HalfLength() + 150.0, 0.0);
    ASSERT_TRUE(in_goal);
    EXPECT_NE(in_goal->find("off the field"), std::string::npos) << *in_goal;
    EXPECT_TRUE(BallPlacementError(spec, geometry, 0.0, spec.HalfWidth() + 100.0));
    EXPECT_TRUE(BallPlacementError(spec, geometry, spec.HalfLength(), spec.goal_width / 2.0));
}

TEST(WorldStepTest, TwoRobotsStopOnContact) {
    const FieldSpec spec = DefaultField2004();
    WorldState state;
    state.robots.push_back(MakeRobot(1, -400.0, 0.0, 0.0));
    state.robots.push_back(MakeRobot(2, 400.0, 0.0, PI, Team::Blue));
    Rng rng(1);
    // Head on at 5 mm a tick each: the gap of 800 - 289 mm closes in 51 ticks,
    // and the 52nd move of either would overlap.
    for (int t = 0; t < 100; ++t) Step(spec, state, {Walk(5.0), Walk(5.0)}, rng);
    const Robot& a = state.robots[0];
    const Robot& b = state.robots[1];
    EXPECT_TRUE(a.blocked);
    EXPECT_TRUE(b.blocked);
    EXPECT_GE(b.x - a.x, ERS210_BODY_LENGTH);
    EXPECT_LT(b.x - a.x, ERS210_BODY_LENGTH + 10.0);
    EXPECT_NEAR(a.x, -400.0 + 51 * 5.0, 1e-9);
    EXPECT_NEAR(b.x, 400.0 - 51 * 5.0, 1e-9);
}

TEST(WorldStepTest, RobotStopsAtStandingRobot) {
    const FieldSpec spec = DefaultField2004();
    WorldState state;
    state.robots.push_back(MakeRobot(1, -300.0, 0.0, 0.0));
    state.robots.push_back(MakeRobot(2, 300.0, 0.0, PI / 2.0));
    Rng rng(1);
    for (int t = 0; t < 200; ++t) Step(spec, state, {Walk(4.0), RobotInput{}}, rng);
    EXPECT_TRUE(state.robots[0].blocked);
    EXPECT_FALSE(state.robots[1].blocked);
    // The standing robot lies across: its near side is 76 mm from its centre.
    const double gap =
        300.0 - ERS210_BODY_WIDTH / 2.0 - (state.robots[0].x + ERS210_BODY_LENGTH / 2.0);
    EXPECT_GE(gap, 0.0);
    EXPECT_LT(gap, 4.0);
    EXPECT_EQ(state.robots[1].x, 300.0);
}

TEST(WorldStepTest, FrozenAndOffFieldRobotsIgnoreInput) {
    const FieldSpec spec = DefaultField2004();
    WorldState state;
    state.robots.push_back(MakeRobot(1, 0.0, 500.0, 0.0));
    state.robots.push_back(MakeRobot(2, 0.0, -500.0, 0.0));
    state.robots[0].frozen = true;
    state.robots[1].off_field = true;
    Rng rng(1);
    Step(spec, state, {Walk(5.0), Walk(5.0)}, rng);
    EXPECT_EQ(state.robots[0].x, 0.0);
    EXPECT_EQ(state.robots[1].x, 0.0);
}

TEST(WorldStepTest, BallReflectsOffWallWithHalfItsNormalSpeed) {
    // Walls at the lines: the ball meets them before it could be out.
    FieldSpec spec = FrictionlessSpec();
    spec.wall_margin = 0.0;
    WorldState state;
    state.ball = {0.0, spec.HalfWidth() - 100.0, 300.0, 1000.0};
    Rng rng(1);
    const int ticks = StepUntil(
        spec, state, rng, [](const WorldState& s) { return s.ball.vy < 0.0; }, 100);
    ASSERT_GT(ticks, 0);
    EXPECT_NEAR(state.ball.vy, -500.0, 1e-9);
    EXPECT_NEAR(state.ball.vx, 300.0, 1e-9);
    EXPECT_LE(state.ball.y, spec.HalfWidth() - spec.ball_radius);
}

TEST(WorldStepTest, BallReflectsOffGoalPost) {
    const FieldSpec spec = FrictionlessSpec();
    WorldState state;
    const double post_y = spec.goal_width / 2.0;
    // Straight at the post's centre along x, from inside the field.
    state.ball = {spec.HalfLength() - 300.0, post_y, 1000.0, 0.0};
    Rng rng(1);
    const int ticks = StepUntil(
        spec, state, rng, [](const WorldState& s) { return s.ball.vx < 0.0; }, 100);
    ASSERT_GT(ticks, 0);
    EXPECT_NEAR(state.ball.vx, -500.0, 1e-9);
    EXPECT_NEAR(state.ball.vy, 0.0, 1e-9);
}

TEST(WorldStepTest, BallReflectsOffStandingRobot) {
    const FieldSpec spec = FrictionlessSpec();
    WorldState state;
    state.robots.push_back(MakeRobot(7, 0.0, 0.0, 0.0));
    state.ball = {400.0, 0.0, -1000.0, 0.0};
    Rng rng(1);
    const int ticks = StepUntil(
        spec, state, rng, [](const WorldState& s) { return s.ball.vx > 0.0; }, 100);
    ASSERT_GT(ticks, 0);
    EXPECT_NEAR(state.ball.vx, 500.0, 1e-9);
    EXPECT_GE(state.ball.x, ERS210_BODY_LENGTH / 2.0 + spec.ball_radius - 1e-9);
    EXPECT_EQ(state.robots[0].ball_touches, 1u);
    EXPECT_EQ(state.last_touch_id, 7);
}

TEST(WorldStepTest, WalkingRobotPushesBallAhead) {
    const FieldSpec spec = DefaultField2004();
    WorldState state;
    state.robots.push_back(MakeRobot(1, 0.0, 0.0, 0.0));
    state.ball = {ERS210_BODY_LENGTH / 2.0 + spec.ball_radius + 1.0, 0.0, 0.0, 0.0};
    Rng rng(1);
    for (int t = 0; t < 100; ++t) Step(spec, state, {Walk(2.0)}, rng);
    EXPECT_FALSE(state.robots[0].blocked);
    EXPECT_GE(state.ball.x, state.robots[0].x + ERS210_BODY_LENGTH / 2.0 + spec.ball_radius - 1e-6);
    EXPECT_GE(state.robots[0].ball_touches, 1u);
}

TEST(WorldStepTest, RobotSqueezingBallAgainstWallDoesNotPushItThrough) {
    // Walls at the lines, so the ball is never out and must stay inside them.
    FieldSpec spec = DefaultField2004();
    spec.wall_margin = 0.0;
    WorldState state;
    state.robots.push_back(MakeRobot(1, 300.0, 700.0, PI / 2.0));  // facing the +y wall
    state.ball = {300.0, 700.0 + ERS210_BODY_LENGTH / 2.0 + spec.ball_radius + 1.0, 0.0, 0.0};
    Rng rng(1);
    for (int t = 0; t < 400; ++t) {
        const StepEvents events = Step(spec, state, {Walk(3.0)}, rng);
        ASSERT_EQ(events.out, BallOut::None) << "tick " << t;
        ASSERT_LE(state.ball.y, spec.HalfWidth() - spec.ball_radius + 1e-9) << "tick " << t;
    }
    EXPECT_TRUE(state.robots[0].blocked);
}

TEST(WorldStepTest, RollingBallDeceleratesAndStops) {
    const FieldSpec spec = DefaultField2004();
    WorldState state;
    state.ball = {-1500.0, 0.0, 1000.0, 0.0};
    Rng rng(1);
    double last_speed = 1000.0;
    int ticks = 0;
    while (state.ball.vx > 0.0 && ticks < 1000) {
        Step(spec, state, {}, rng);
        EXPECT_LT(state.ball.vx, last_speed);
        last_speed = state.ball.vx;
        ++ticks;
    }
    // 1000 mm/s at 500 mm/s^2: 2 s, 250 ticks, about 1 m.
    EXPECT_EQ(ticks, 250);
    EXPECT_EQ(state.ball.vx, 0.0);
    EXPECT_NEAR(state.ball.x, -1500.0 + 1000.0, 10.0);
    const double rest = state.ball.x;
    Step(spec, state, {}, rng);
    EXPECT_EQ(state.ball.x, rest);
}

// A robot at the origin facing +x whose right front paw strikes forward.
RobotInput PawStrike(double speed) {
    RobotInput in;
    ContactPoint paw;
    paw.x = 160.0;
    paw.y = 0.0;
    paw.vx = speed;
    paw.radius = 20.0;
    in.contacts.push_back(paw);
    return in;
}

TEST(WorldStepTest, KickMovesBallInTheContactDirection) {
    const FieldSpec spec = DefaultField2004();
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        WorldState state;
        state.robots.push_back(MakeRobot(1, 0.0, 0.0, PI / 2.0));  // facing +y
        state.ball = {0.0, 160.0 + 50.0, 0.0, 0.0};
        Rng rng(seed);
        const StepEvents events = Step(spec, state, {PawStrike(800.0)}, rng);
        EXPECT_EQ(events.kicks, 1);
        const double speed = std::hypot(state.ball.vx, state.ball.vy);
        const double slowed = spec.ball_deceleration * spec.tick_s;
        EXPECT_GE(speed, spec.kick_gain_min * 800.0 - slowed - 1e-9);
        EXPECT_LE(speed, spec.kick_gain_max * 800.0 - slowed + 1e-9);
        EXPECT_LE(std::fabs(std::atan2(state.ball.vy, state.ball.vx) - PI / 2.0),
                  spec.kick_angle_spread + 1e-12);
        EXPECT_EQ(state.robots[0].ball_touches, 1u);
    }
}

TEST(WorldStepTest, KickDistanceDependsOnTheSeed) {
    const FieldSpec spec = DefaultField2004();
    std::vector<double> speeds;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        WorldState state;
        state.robots.push_back(MakeRobot(1, 0.0, 0.0, 0.0));
        state.ball = {210.0, 0.0, 0.0, 0.0};
        Rng rng(seed);
        Step(spec, state, {PawStrike(800.0)}, rng);
        speeds.push_back(std::hypot(state.ball.vx, state.ball.vy));
    }
    EXPECT_NE(speeds[0], speeds[1]);
    EXPECT_NE(speeds[1], speeds[2]);
}

TEST(WorldStepTest, PawMovingAwayDoesNotKick) {
    const FieldSpec spec = DefaultField2004();
    WorldState state;
    state.robots.push_back(MakeRobot(1, 0.0, 0.0, 0.0));
    state.ball = {210.0, 0.0, 0.0, 0.0};
    Rng rng(1);
    const StepEvents events = Step(spec, state, {PawStrike(-300.0)}, rng);
    EXPECT_EQ(events.kicks, 0);
    EXPECT_EQ(state.ball.vx, 0.0);
}

TEST(WorldStepTest, GoalScoredAndBallReplacedAtCentre) {
    const FieldSpec spec = DefaultField2004();
    WorldState state;
    state.ball = {spec.HalfLength() - 20.0, 0.0, 1000.0, 0.0};
    Rng rng(1);
    StepEvents events;
    for (int t = 0; t < 50 && !events.goal; ++t) events = Step(spec, state, {}, rng);
    ASSERT_TRUE(events.goal);
    EXPECT_EQ(events.scorer, Team::Red);
    EXPECT_EQ(state.score[static_cast<int>(Team::Red)], 1u);
    EXPECT_EQ(state.score[static_cast<int>(Team::Blue)], 0u);
    EXPECT_EQ(state.ball.x, 0.0);
    EXPECT_EQ(state.ball.y, 0.0);
    EXPECT_EQ(state.ball.vx, 0.0);

    state.ball = {-spec.HalfLength() + 20.0, 100.0, -1000.0, 0.0};
    events = StepEvents{};
    for (int t = 0; t < 50 && !events.goal; ++t) events = Step(spec, state, {}, rng);
    ASSERT_TRUE(events.goal);
    EXPECT_EQ(events.scorer, Team::Blue);
    EXPECT_EQ(state.score[static_cast<int>(Team::Blue)], 1u);
}

TEST(WorldStepTest, BallOnTheGoalLineIsNoGoal) {
    const FieldSpec spec = FrictionlessSpec();
    WorldState state;
    // Halfway over the line, at rest: not wholly over it.
    state.ball = {spec.HalfLength(), 0.0, 0.0, 0.0};
    Rng rng(1);
    const StepEvents events = Step(spec, state, {}, rng);
    EXPECT_FALSE(events.goal);
    EXPECT_EQ(events.out, BallOut::None);
    EXPECT_EQ(state.ball.x, spec.HalfLength());
}

TEST(WorldStepTest, BallOverSideLineIsThrownIn) {
    const FieldSpec spec = DefaultField2004();
    WorldState state;
    state.ball = {500.0, spec.HalfWidth() - 30.0, 0.0, 1000.0};
    Rng rng(1);
    StepEvents events;
    for (int t = 0; t < 50 && events.out == BallOut::None; ++t) events = Step(spec, state, {}, rng);
    EXPECT_EQ(events.out, BallOut::SideLine);
    EXPECT_EQ(state.ball.y, spec.HalfWidth() - spec.throw_in_inset);
    EXPECT_EQ(state.ball.x, 500.0);
    EXPECT_EQ(state.ball.vy, 0.0);
}

TEST(WorldStepTest, BallOverEndLineBesideTheGoalIsReplaced) {
    const FieldSpec spec = DefaultField2004();
    WorldState state;
    state.ball = {-spec.HalfLength() + 30.0, -800.0, -1000.0, -100.0};
    Rng rng(1);
    StepEvents events;
    for (int t = 0; t < 50 && events.out == BallOut::None; ++t) events = Step(spec, state, {}, rng);
    EXPECT_EQ(events.out, BallOut::EndLine);
    EXPECT_FALSE(events.goal);
    EXPECT_EQ(state.ball.x, -spec.HalfLength() + spec.throw_in_inset);
    EXPECT_LT(state.ball.y, -800.0);
    EXPECT_EQ(state.ball.vx, 0.0);
    EXPECT_EQ(state.ball.vy, 0.0);
}

TEST(WorldStepTest, BallNeverLeavesTheWalls) {
    // A closed field, a fast ball and many bounces: it stays inside the walls.
    FieldSpec spec = FrictionlessSpec();
    spec.wall_margin = 0.0;
    spec.restitution = 1.0;
    WorldState state;
    state.ball = {0.0, 0.0, 9000.0, 7000.0};
    Rng rng(1);
    for (int t = 0; t < 5000; ++t) {
        const StepEvents events = Step(spec, state, {}, rng);
        if (events.goal) state.ball = {0.0, 0.0, 9000.0, 7000.0};
        ASSERT_LE(std::fabs(state.ball.y), spec.HalfWidth() - spec.ball_radius + 1e-6);
        ASSERT_LE(std::fabs(state.ball.x), spec.HalfLength() + spec.goal_depth);
    }
}

// ---- determinism ----

// A scripted player with a home on its half: it goes for the ball when the
// ball is within 1200 mm of home and back home otherwise, swings its front
// paws forward every 40 ticks for 8 ticks, and backs off turning for a while
// whenever its move was refused, so robots do not lock each other up.
struct Player {
    double home_x = 0.0, home_y = 0.0;
    int backoff = 0;
};

RobotInput Play(Player& player, const Robot& robot, const Ball& ball, std::uint64_t tick,
                int index) {
    RobotInput in;
    const int phase = static_cast<int>((tick + 10 * static_cast<std::uint64_t>(index)) % 40);
    const bool swinging = phase < 8;
    if (robot.blocked) player.backoff = 30 + 5 * index;
    if (player.backoff > 0) {
        --player.backoff;
        in.dx = -1.5;
        in.dtheta = index % 2 == 0 ? 0.03 : -0.03;
    } else {
        const bool chase = std::hypot(ball.x - player.home_x, ball.y - player.home_y) < 1200.0;
        const double tx = chase ? ball.x : player.home_x;
        const double ty = chase ? ball.y : player.home_y;
        const double bearing = std::atan2(ty - robot.y, tx - robot.x) - robot.heading;
        const double turn = std::remainder(bearing, 2.0 * PI);
        const bool there = !chase && std::hypot(tx - robot.x, ty - robot.y) < 50.0;
        in.dtheta = std::clamp(turn, -0.02, 0.02);
        in.dx = there ? 0.0 : (std::fabs(turn) < 0.5 ? 2.0 + 0.25 * index : 0.3);
        in.dy = (index % 2 == 0 ? 0.4 : -0.4) * std::sin(static_cast<double>(tick) * 0.01);
    }
    for (const double side : {-1.0, 1.0}) {
        ContactPoint paw;
        paw.x = swinging ? 150.0 + 3.0 * phase : 150.0;
        paw.y = side * 50.0;
        paw.vx = swinging ? 375.0 : 0.0;
        paw.radius = 20.0;
        in.contacts.push_back(paw);
    }
    ContactPoint head;
    head.x = 170.0;
    head.radius = 30.0;
    in.contacts.push_back(head);
    return in;
}

struct RunResult {
    std::uint64_t final_hash = 0;
    std::uint64_t trajectory_hash = 0;  // every tick's hash folded in
    int kicks = 0;
    int goals = 0;
    int outs = 0;
    int touches = 0;
};

RunResult RunMatch(std::uint64_t seed, int ticks) {
    const FieldSpec spec = DefaultField2004();
    const FieldGeometry geometry = BuildGeometry(spec);
    WorldState state;
    state.robots.push_back(MakeRobot(1, -1000.0, 300.0, 0.0, Team::Red));
    state.robots.push_back(MakeRobot(2, -1000.0, -600.0, 0.5, Team::Red));
    state.robots.push_back(MakeRobot(3, 1000.0, 400.0, PI, Team::Blue));
    state.robots.push_back(MakeRobot(4, 1200.0, -500.0, -2.5, Team::Blue));
    state.ball = {0.0, 0.0, 200.0, 150.0};
    Rng rng(seed);
    std::vector<Player> players(state.robots.size());
    for (std::size_t i = 0; i < players.size(); ++i) {
        players[i].home_x = state.robots[i].team == Team::Red ? -600.0 : 600.0;
        players[i].home_y = i % 2 == 0 ? 400.0 : -400.0;
    }
    RunResult result;
    std::vector<RobotInput> inputs(state.robots.size());
    for (int t = 0; t < ticks; ++t) {
        for (std::size_t i = 0; i < state.robots.size(); ++i) {
            inputs[i] =
                Play(players[i], state.robots[i], state.ball, state.tick, static_cast<int>(i));
        }
        const StepEvents events = Step(spec, geometry, state, inputs, rng);
        result.kicks += events.kicks;
        result.goals += events.goal ? 1 : 0;
        result.outs += events.out != BallOut::None ? 1 : 0;
        result.trajectory_hash = result.trajectory_hash * 0x100000001B3ull ^ HashWorldState(state);
    }
    result.final_hash = HashWorldState(state);
    for (const Robot& robot : state.robots) result.touches += static_cast<int>(robot.ball_touches);
    return result;
}

TEST(WorldDeterminismTest, SameSeedAndInputsGiveTheSameWorldBitForBit) {
    const RunResult first = RunMatch(42, 10000);
    const RunResult second = RunMatch(42, 10000);
    EXPECT_GT(first.kicks, 10);  // the run exercises the random kicks
    EXPECT_EQ(first.final_hash, second.final_hash);
    EXPECT_EQ(first.trajectory_hash, second.trajectory_hash);
    EXPECT_EQ(first.kicks, second.kicks);

    const RunResult other = RunMatch(43, 10000);
    EXPECT_NE(first.final_hash, other.final_hash);
    EXPECT_NE(first.trajectory_hash, other.trajectory_hash);
}

TEST(WorldDeterminismTest, HashSeesEveryChange) {
    WorldState state;
    state.robots.push_back(MakeRobot(1, 0.0, 0.0, 0.0));
    const std::uint64_t base = HashWorldState(state);
    WorldState moved = state;
    moved.robots[0].x = std::nextafter(0.0, 1.0);
    WorldState renamed = state;
    renamed.robots[0].name = "robot2";
    WorldState scored = state;
    scored.score[1] = 1;
    WorldState ticked = state;
    ticked.tick = 1;
    EXPECT_EQ(HashWorldState(state), base);
    EXPECT_NE(HashWorldState(moved), base);
    EXPECT_NE(HashWorldState(renamed), base);
    EXPECT_NE(HashWorldState(scored), base);
    EXPECT_NE(HashWorldState(ticked), base);
}

TEST(WorldRngTest, SeededStreamsRepeatAndDiffer) {
    Rng a(7), b(7), c(8);
    for (int i = 0; i < 100; ++i) {
        const std::uint64_t x = a.NextU64();
        EXPECT_EQ(x, b.NextU64());
        EXPECT_NE(x, c.NextU64());
    }
    Rng u(1);
    for (int i = 0; i < 1000; ++i) {
        const double d = u.Uniform(-2.0, 3.0);
        EXPECT_GE(d, -2.0);
        EXPECT_LT(d, 3.0);
    }
}

}  // namespace
}  // namespace world
