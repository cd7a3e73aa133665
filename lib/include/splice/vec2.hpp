// Vec2: the one 2-D value type for points and vectors.
//
// splice's central operation is a matrix applied to a window of points (affine
// combinations, and for Hermite input, vectors), so points and vectors share
// one type. Parameter names say the intent: p… for positions, d…/v… for
// vectors. All operations are constexpr and exact IEEE arithmetic, nothing
// hidden (no fused multiply-add is requested anywhere).
#pragma once

#include <cmath>

namespace splice {

struct Vec2 {
    double x = 0.0;
    double y = 0.0;

    friend constexpr bool operator==(const Vec2&, const Vec2&) = default;
};

constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
constexpr Vec2 operator-(Vec2 a) { return {-a.x, -a.y}; }
constexpr Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
constexpr Vec2 operator*(Vec2 a, double s) { return {a.x * s, a.y * s}; }
constexpr Vec2 operator/(Vec2 a, double s) { return {a.x / s, a.y / s}; }
constexpr Vec2& operator+=(Vec2& a, Vec2 b) { a = a + b; return a; }
constexpr Vec2& operator-=(Vec2& a, Vec2 b) { a = a - b; return a; }

constexpr double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
// z component of the 3-D cross product: > 0 when b turns left of a.
constexpr double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double length(Vec2 a) { return std::hypot(a.x, a.y); }
inline double distance(Vec2 a, Vec2 b) { return length(b - a); }
// (1-u)·a + u·b, written so that u = 0 gives a and u = 1 gives b exactly.
constexpr Vec2 lerp(Vec2 a, Vec2 b, double u) { return {(1 - u) * a.x + u * b.x, (1 - u) * a.y + u * b.y}; }
inline bool is_finite(Vec2 a) { return std::isfinite(a.x) && std::isfinite(a.y); }

}  // namespace splice
