// One tick of the world; the rules are in step.h.
#include "world/step.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry.h"

namespace world {
namespace {

using detail::Dot;
using detail::Length;
using detail::Rect;
using detail::Vec;

constexpr double PI = 3.14159265358979323846;
// The most sub-steps of the ball's motion in one tick: enough for 160 m/s.
constexpr int MAX_BALL_SUBSTEPS = 64;

double WrapAngle(double a) {
    if (a > PI) a -= 2.0 * PI;
    if (a <= -PI) a += 2.0 * PI;
    return a;
}

Rect BodyRect(const Robot& r) { return detail::MakeRect(r.x, r.y, r.heading, r.length, r.width); }

// How a robot moved in this tick, for the ball's bounces and kicks.
struct Motion {
    Vec velocity;          // mm/s
    double omega = 0.0;    // rad/s
    bool touched = false;  // touched the ball in this tick
};

// The velocity of a point p fixed to a body moving with m about centre.
Vec PointVelocity(const Motion& m, Vec centre, Vec p) {
    const Vec r = p - centre;
    return m.velocity + Vec{-m.omega * r.y, m.omega * r.x};
}

bool HitsField(const Rect& rect, const FieldGeometry& geometry) {
    for (const Segment& wall : geometry.walls) {
        if (detail::Overlap(rect, wall)) return true;
    }
    for (const Circle& post : geometry.posts) {
        if (detail::Overlap(rect, post)) return true;
    }
    return false;
}

// Whether a point lies within the outer walls (or in a goal box that pokes through them).
bool InsideWalls(const FieldSpec& spec, double x, double y) {
    return std::fabs(x) <= spec.HalfLength() + std::max(spec.wall_margin, spec.goal_depth) &&
           std::fabs(y) <= spec.HalfWidth() + spec.wall_margin;
}

// Rule 1: every robot's move, refused when it runs into a wall, a post or a robot.
void MoveRobots(const FieldSpec& spec, const FieldGeometry& geometry, WorldState& state,
                const std::vector<RobotInput>& inputs, std::vector<Motion>& motions) {
    const std::size_t n = state.robots.size();
    std::vector<Rect> before(n), after(n);
    std::vector<char> moving(n, 0);
    struct Pose {
        double x = 0.0, y = 0.0, heading = 0.0;
    };
    std::vector<Pose> proposed(n);
    std::vector<double> turns(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        Robot& robot = state.robots[i];
        robot.blocked = false;
        before[i] = BodyRect(robot);
        after[i] = before[i];
        if (robot.off_field || robot.frozen || i >= inputs.size()) continue;
        const RobotInput& in = inputs[i];
        if (in.dx == 0.0 && in.dy == 0.0 && in.dtheta == 0.0) continue;
        double dx = in.dx;
        double dy = in.dy;
        // Squared lengths first: this runs for every robot in every tick, and hypot is slow.
        const double max_move = spec.max_robot_speed * spec.tick_s;
        double move2 = dx * dx + dy * dy;
        if (move2 > max_move * max_move) {
            const double k = max_move / std::sqrt(move2);
            dx *= k;
            dy *= k;
            move2 = max_move * max_move;
        }
        const double max_turn = spec.max_robot_turn_rate * spec.tick_s;
        const double dtheta = std::clamp(in.dtheta, -max_turn, max_turn);
        const double c = std::cos(robot.heading);
        const double s = std::sin(robot.heading);
        Pose& p = proposed[i];
        p.x = robot.x + c * dx - s * dy;
        p.y = robot.y + s * dx + c * dy;
        p.heading = WrapAngle(robot.heading + dtheta);
        turns[i] = dtheta;
        after[i] = detail::MakeRect(p.x, p.y, p.heading, robot.length, robot.width);
        moving[i] = 1;
        // Swept: no pose along the move may touch a wall, so that a long move cannot jump one.
        const double quarter = 0.25 * std::min(robot.length, robot.width);
        const int steps = move2 <= quarter * quarter && std::fabs(dtheta) <= 0.1
                              ? 1
                              : static_cast<int>(std::ceil(
                                    std::max(std::sqrt(move2) / quarter, std::fabs(dtheta) / 0.1)));
        bool hits = !InsideWalls(spec, p.x, p.y);
        for (int k = 1; k <= steps && !hits; ++k) {
            const double f = static_cast<double>(k) / steps;
            const Rect along = k == steps ? after[i]
                                          : detail::MakeRect(robot.x + f * (p.x - robot.x),
                                                             robot.y + f * (p.y - robot.y),
                                                             robot.heading + f * dtheta,
                                                             robot.length, robot.width);
            hits = HitsField(along, geometry);
        }
        if (hits) {
            moving[i] = 0;
            after[i] = before[i];
            robot.blocked = true;
        }
    }
    // Refusing one move can put a robot back where another has just gone, so
    // repeat until no pair newly overlaps; each pass refuses at least one move.
    for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t i = 0; i < n; ++i) {
            if (state.robots[i].off_field) continue;
            for (std::size_t j = i + 1; j < n; ++j) {
                if (state.robots[j].off_field || (!moving[i] && !moving[j])) continue;
                if (!detail::Overlap(after[i], after[j])) continue;
                if (detail::Overlap(before[i], before[j])) continue;
                for (const std::size_t k : {i, j}) {
                    if (!moving[k]) continue;
                    moving[k] = 0;
                    after[k] = before[k];
                    state.robots[k].blocked = true;
                    changed = true;
                }
            }
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (!moving[i]) continue;
        Robot& robot = state.robots[i];
        const Pose& p = proposed[i];
        motions[i].velocity = {(p.x - robot.x) / spec.tick_s, (p.y - robot.y) / spec.tick_s};
        motions[i].omega = turns[i] / spec.tick_s;
        if (!robot.walk_marked) {
            robot.walk_marked = true;
            robot.walk_mark_x = robot.x;
            robot.walk_mark_y = robot.y;
            robot.walked_to_mark = robot.distance_walked;
        }
        robot.distance_walked =
            robot.walked_to_mark + std::hypot(p.x - robot.walk_mark_x, p.y - robot.walk_mark_y);
        const auto every = static_cast<std::uint64_t>(std::lround(WALK_SAMPLE_S / spec.tick_s));
        if (every > 0 && (state.tick + 1) % every == 0) {
            robot.walked_to_mark = robot.distance_walked;
            robot.walk_mark_x = p.x;
            robot.walk_mark_y = p.y;
        }
        robot.x = p.x;
        robot.y = p.y;
        robot.heading = p.heading;
    }
}

// Rule 2: paws and heads that strike the ball.
int Kick(const FieldSpec& spec, WorldState& state, const std::vector<RobotInput>& inputs,
         std::vector<Motion>& motions, Rng& rng) {
    int kicks = 0;
    Ball& ball = state.ball;
    for (std::size_t i = 0; i < state.robots.size() && i < inputs.size(); ++i) {
        const Robot& robot = state.robots[i];
        if (robot.off_field || robot.frozen) continue;
        const double c = std::cos(robot.heading);
        const double s = std::sin(robot.heading);
        const Vec centre{robot.x, robot.y};
        for (const ContactPoint& cp : inputs[i].contacts) {
            const Vec p = centre + Vec{c * cp.x - s * cp.y, s * cp.x + c * cp.y};
            const Vec d = Vec{ball.x, ball.y} - p;
            const double reach = spec.ball_radius + cp.radius;
            const double dist = Length(d);
            if (dist >= reach) continue;
            const Vec normal = dist > 0.0 ? (1.0 / dist) * d : Vec{c, s};
            const Vec vc = Vec{c * cp.vx - s * cp.vy, s * cp.vx + c * cp.vy} +
                           PointVelocity(motions[i], centre, p);
            const double contact_speed = Dot(vc, normal);
            Vec v{ball.vx, ball.vy};
            const double ball_speed = Dot(v, normal);
            motions[i].touched = true;
            if (contact_speed > 0.0 && contact_speed > ball_speed) {
                const double gain = rng.Uniform(spec.kick_gain_min, spec.kick_gain_max);
                const double turn = rng.Uniform(-spec.kick_angle_spread, spec.kick_angle_spread);
                const double new_speed = gain * contact_speed;
                if (new_speed > ball_speed) v = v + (new_speed - ball_speed) * normal;
                const double ct = std::cos(turn);
                const double st = std::sin(turn);
                ball.vx = ct * v.x - st * v.y;
                ball.vy = st * v.x + ct * v.y;
                ++kicks;
            }
            const Vec out = p + reach * normal;
            ball.x = out.x;
            ball.y = out.y;
        }
    }
    return kicks;
}

// A bounce off a surface with outward normal n moving at surface_v:
// the normal part of the relative velocity turns round and shrinks.
void Bounce(Vec& v, Vec n, Vec surface_v, double restitution) {
    const double vn = Dot(v - surface_v, n);
    if (vn < 0.0) v = v - (1.0 + restitution) * vn * n;
}

// Rule 3: friction, then the ball's motion with its bounces.
void RollBall(const FieldSpec& spec, const FieldGeometry& geometry, WorldState& state,
              std::vector<Motion>& motions) {
    Ball& ball = state.ball;
    const double speed = std::hypot(ball.vx, ball.vy);
    if (speed > 0.0) {
        const double slower = speed - spec.ball_deceleration * spec.tick_s;
        const double k = slower > 0.0 ? slower / speed : 0.0;
        ball.vx *= k;
        ball.vy *= k;
    }
    const double r = spec.ball_radius;
    const double travel = std::hypot(ball.vx, ball.vy) * spec.tick_s;
    int substeps = static_cast<int>(std::ceil(travel / (0.5 * r)));
    substeps = std::clamp(substeps, 1, MAX_BALL_SUBSTEPS);
    const double dt = spec.tick_s / substeps;
    std::vector<Rect> bodies;
    bodies.reserve(state.robots.size());
    for (const Robot& robot : state.robots) bodies.push_back(BodyRect(robot));

    Vec p{ball.x, ball.y};
    Vec v{ball.vx, ball.vy};
    for (int step = 0; step < substeps; ++step) {
        const Vec before = p;
        p = p + dt * v;
        // Robots first, walls last: a robot that squeezes the ball against a
        // wall must not push it through.
        for (std::size_t i = 0; i < bodies.size(); ++i) {
            if (state.robots[i].off_field) continue;
            const Rect& body = bodies[i];
            const Vec l = detail::ToLocal(body, p);
            Vec q{std::clamp(l.x, -body.half_length, body.half_length),
                  std::clamp(l.y, -body.half_width, body.half_width)};
            Vec n_local;
            if (q.x == l.x && q.y == l.y) {
                // The centre is inside: out through the nearest side.
                const double pen_x = body.half_length - std::fabs(l.x);
                const double pen_y = body.half_width - std::fabs(l.y);
                if (pen_x < pen_y) {
                    n_local = {l.x < 0.0 ? -1.0 : 1.0, 0.0};
                    q.x = n_local.x * body.half_length;
                } else {
                    n_local = {0.0, l.y < 0.0 ? -1.0 : 1.0};
                    q.y = n_local.y * body.half_width;
                }
            } else {
                const Vec d = l - q;
                const double dist = Length(d);
                if (dist >= r) continue;
                n_local = (1.0 / dist) * d;
            }
            const Vec n = n_local.x * body.u + n_local.y * body.v;
            const Vec q_field = detail::ToField(body, q);
            p = q_field + r * n;
            Bounce(v, n, PointVelocity(motions[i], body.centre, q_field), spec.restitution);
            motions[i].touched = true;
        }
        for (const Segment& wall : geometry.walls) {
            const Vec q = detail::ClosestOnSegment(wall, p);
            const Vec d = p - q;
            const double dist = Length(d);
            const Vec a{wall.x0, wall.y0};
            const Vec along = Vec{wall.x1, wall.y1} - a;
            const double len = Length(along);
            if (len == 0.0) continue;
            Vec n{-along.y / len, along.x / len};
            // Along the wall, keep the ball on the side it came from, even if a
            // robot has just pushed its centre over the line.
            if (Dot(before - a, n) < 0.0) n = -1.0 * n;
            const double t = Dot(p - a, along) / (len * len);
            if (t > 0.0 && t < 1.0) {
                const double side = Dot(p - a, n);
                if (side >= r) continue;
                p = p + (r - side) * n;
            } else {
                // At a wall's end: round, as the end of a post would be.
                if (dist >= r || dist == 0.0) continue;
                n = (1.0 / dist) * d;
                p = q + r * n;
            }
            Bounce(v, n, {0.0, 0.0}, spec.restitution);
        }
        for (const Circle& post : geometry.posts) {
            const Vec c{post.x, post.y};
            const Vec d = p - c;
            const double dist = Length(d);
            const double reach = r + post.radius;
            if (dist >= reach || dist == 0.0) continue;
            const Vec n = (1.0 / dist) * d;
            p = c + reach * n;
            Bounce(v, n, {0.0, 0.0}, spec.restitution);
        }
    }
    ball.x = p.x;
    ball.y = p.y;
    ball.vx = v.x;
    ball.vy = v.y;
}

// Rules 4 and 5: goals and the ball out of the field.
void Referee(const FieldSpec& spec, WorldState& state, StepEvents& events) {
    Ball& ball = state.ball;
    const double r = spec.ball_radius;
    const double hl = spec.HalfLength();
    const double hw = spec.HalfWidth();
    const double inset = spec.throw_in_inset;
    const bool over_end = std::fabs(ball.x) - r > hl;
    const bool over_side = std::fabs(ball.y) - r > hw;
    if (over_end && std::fabs(ball.y) < spec.goal_width / 2.0) {
        events.goal = true;
        events.scorer = ball.x > 0.0 ? Team::Red : Team::Blue;
        ++state.score[static_cast<int>(events.scorer)];
        ball = Ball{};
        return;
    }
    if (over_end) {
        events.out = BallOut::EndLine;
        ball.x = (ball.x < 0.0 ? -1.0 : 1.0) * (hl - inset);
        ball.y = std::clamp(ball.y, -(hw - inset), hw - inset);
    } else if (over_side) {
        events.out = BallOut::SideLine;
        ball.y = (ball.y < 0.0 ? -1.0 : 1.0) * (hw - inset);
        ball.x = std::clamp(ball.x, -(hl - inset), hl - inset);
    } else {
        return;
    }
    ball.vx = 0.0;
    ball.vy = 0.0;
}

std::string Mm(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof(buffer), "%.0f", value);
    return buffer;
}

}  // namespace

std::optional<std::string> RobotPlacementError(const FieldSpec& spec, const FieldGeometry& geometry,
                                               double x, double y, double heading, double length,
                                               double width) {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(heading)) {
        return std::string("the pose is not a finite number");
    }
    if (!InsideWalls(spec, x, y) || std::fabs(x) > spec.HalfLength() + spec.wall_margin) {
        return "off the field: " + Mm(x) + ", " + Mm(y) + " mm is outside the walls (x within " +
               Mm(spec.HalfLength() + spec.wall_margin) + ", y within " +
               Mm(spec.HalfWidth() + spec.wall_margin) + " mm of the centre)";
    }
    if (HitsField(detail::MakeRect(x, y, heading, length, width), geometry)) {
        return "at " + Mm(x) + ", " + Mm(y) + " mm the body overlaps a wall or a goal post";
    }
    return std::nullopt;
}

std::optional<std::string> BallPlacementError(const FieldSpec& spec, const FieldGeometry& geometry,
                                              double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return std::string("not a finite number");
    const double r = spec.ball_radius;
    if (std::fabs(x) - r > spec.HalfLength() || std::fabs(y) - r > spec.HalfWidth()) {
        return "off the field: at " + Mm(x) + ", " + Mm(y) +
               " mm the ball is wholly over a line (in a goal or out)";
    }
    for (const Circle& post : geometry.posts) {
        if (std::hypot(x - post.x, y - post.y) < r + post.radius) {
            return "at " + Mm(x) + ", " + Mm(y) + " mm the ball overlaps a goal post";
        }
    }
    return std::nullopt;
}

StepEvents Step(const FieldSpec& spec, WorldState& state, const std::vector<RobotInput>& inputs,
                Rng& rng) {
    return Step(spec, BuildGeometry(spec), state, inputs, rng);
}

StepEvents Step(const FieldSpec& spec, const FieldGeometry& geometry, WorldState& state,
                const std::vector<RobotInput>& inputs, Rng& rng) {
    StepEvents events;
    std::vector<Motion> motions(state.robots.size());
    MoveRobots(spec, geometry, state, inputs, motions);
    events.kicks = Kick(spec, state, inputs, motions, rng);
    RollBall(spec, geometry, state, motions);
    for (std::size_t i = 0; i < state.robots.size(); ++i) {
        Robot& robot = state.robots[i];
        if (motions[i].touched) {
            if (!robot.touching_ball) ++robot.ball_touches;
            state.last_touch_id = robot.id;
        }
        robot.touching_ball = motions[i].touched;
    }
    Referee(spec, state, events);
    ++state.tick;
    return events;
}

}  // namespace world
