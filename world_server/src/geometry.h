// geometry.h: the plane geometry that Step needs: robots' rectangles against
// walls, posts and each other (separating axes), and the closest points that
// the ball's bounces use. Internal to the library.
#pragma once

#include <algorithm>
#include <cmath>

#include "world/field.h"

namespace world::detail {

struct Vec {
    double x = 0.0, y = 0.0;
};

inline Vec operator+(Vec a, Vec b) { return {a.x + b.x, a.y + b.y}; }
inline Vec operator-(Vec a, Vec b) { return {a.x - b.x, a.y - b.y}; }
inline Vec operator*(double k, Vec a) { return {k * a.x, k * a.y}; }
inline double Dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y; }
inline double Length(Vec a) { return std::sqrt(Dot(a, a)); }

// An oriented rectangle: centre, unit axes u (along its length) and v, half extents.
struct Rect {
    Vec centre;
    Vec u, v;
    double half_length = 0.0, half_width = 0.0;
};

inline Rect MakeRect(double x, double y, double heading, double length, double width) {
    const double c = std::cos(heading);
    const double s = std::sin(heading);
    return {{x, y}, {c, s}, {-s, c}, length / 2.0, width / 2.0};
}

// The rectangle's half extent along the unit axis n.
inline double Radius(const Rect& r, Vec n) {
    return r.half_length * std::fabs(Dot(r.u, n)) + r.half_width * std::fabs(Dot(r.v, n));
}

// Whether the two rectangles share interior points (touching is not overlapping).
inline bool Overlap(const Rect& a, const Rect& b) {
    const Vec d = b.centre - a.centre;
    for (const Vec n : {a.u, a.v, b.u, b.v}) {
        if (std::fabs(Dot(d, n)) >= Radius(a, n) + Radius(b, n)) return false;
    }
    return true;
}

inline bool Overlap(const Rect& r, const Segment& s) {
    const Vec p0{s.x0, s.y0};
    const Vec p1{s.x1, s.y1};
    const Vec along = p1 - p0;
    const double len = Length(along);
    Vec axes[3] = {r.u, r.v, {0.0, 0.0}};
    int count = 2;
    if (len > 0.0) axes[count++] = {-along.y / len, along.x / len};
    for (int i = 0; i < count; ++i) {
        const Vec n = axes[i];
        const double a = Dot(p0 - r.centre, n);
        const double b = Dot(p1 - r.centre, n);
        const double rad = Radius(r, n);
        if (std::max(a, b) <= -rad || std::min(a, b) >= rad) return false;
    }
    return true;
}

// The point of the rectangle nearest to p, in the rectangle's own frame
// (x along u, y along v), and whether p lies inside.
inline Vec ToLocal(const Rect& r, Vec p) {
    const Vec d = p - r.centre;
    return {Dot(d, r.u), Dot(d, r.v)};
}
inline Vec ToField(const Rect& r, Vec local) { return r.centre + local.x * r.u + local.y * r.v; }

inline bool Overlap(const Rect& r, const Circle& c) {
    const Vec l = ToLocal(r, {c.x, c.y});
    const Vec q{std::clamp(l.x, -r.half_length, r.half_length),
                std::clamp(l.y, -r.half_width, r.half_width)};
    const Vec d = l - q;
    return Dot(d, d) < c.radius * c.radius;
}

inline Vec ClosestOnSegment(const Segment& s, Vec p) {
    const Vec p0{s.x0, s.y0};
    const Vec along = Vec{s.x1, s.y1} - p0;
    const double len2 = Dot(along, along);
    const double t = len2 > 0.0 ? std::clamp(Dot(p - p0, along) / len2, 0.0, 1.0) : 0.0;
    return p0 + t * along;
}

}  // namespace world::detail
