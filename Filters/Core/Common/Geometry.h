// Plain 2D geometry for the Core: points and the exact predicates that decide topology.
#pragma once

#include <cmath>

namespace arm
{

struct Vec2
{
  double x = 0.0;
  double y = 0.0;
};

inline Vec2 operator+(Vec2 a, Vec2 b) { return { a.x + b.x, a.y + b.y }; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return { a.x - b.x, a.y - b.y }; }
inline Vec2 operator*(double s, Vec2 a) { return { s * a.x, s * a.y }; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double norm(Vec2 a) { return std::sqrt(dot(a, a)); }
inline double dist(Vec2 a, Vec2 b) { return norm(a - b); }
inline double dist2(Vec2 a, Vec2 b) { return dot(a - b, a - b); }

/// Sign of the orientation determinant of (a, b, c): +1 when c lies left of the
/// directed line a->b, -1 right of it, 0 exactly on it. The sign is exact for
/// every finite double input: a floating-point filter decides almost every case
/// and an exact expansion sum decides the rest.
int orient(Vec2 a, Vec2 b, Vec2 c);

/// Whether the closed segments [p,q] and [u,v] share at least one point (exact).
bool segmentsIntersect(Vec2 p, Vec2 q, Vec2 u, Vec2 v);

/// Whether point c lies on the closed segment [a,b] (exact).
bool onSegment(Vec2 a, Vec2 b, Vec2 c);

/// Distance from point p to segment [a,b] (floating point; for heuristics only).
double distToSegment(Vec2 p, Vec2 a, Vec2 b);

/// Triangle quality: normalized radius ratio 2 r / R, 1 for equilateral, 0 when degenerate.
double radiusRatio(Vec2 a, Vec2 b, Vec2 c);

/// Smallest interior angle of a triangle in degrees.
double minAngleDeg(Vec2 a, Vec2 b, Vec2 c);

} // namespace arm
