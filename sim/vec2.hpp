// A 2D vector of doubles and the rcss angle helpers (spec §0).
#pragma once
#include <cmath>

namespace sim {

inline constexpr double kEps = 1.0e-10;  ///< rcss EPS (src/utility.h)
inline constexpr double kPi = 3.14159265358979323846;

/// Plain 2D vector, double precision.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2() = default;
  constexpr Vec2(double x_, double y_) : x(x_), y(y_) {}

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
  constexpr Vec2& operator+=(Vec2 o) { x += o.x; y += o.y; return *this; }
  constexpr Vec2& operator-=(Vec2 o) { x -= o.x; y -= o.y; return *this; }
  constexpr Vec2& operator*=(double s) { x *= s; y *= s; return *this; }
  constexpr bool operator==(const Vec2&) const = default;

  double r() const { return std::sqrt(x * x + y * y); }
  constexpr double r2() const { return x * x + y * y; }
  /// th(v) = atan2(y, x), 0 for the zero vector.
  double th() const { return (x == 0.0 && y == 0.0) ? 0.0 : std::atan2(y, x); }
  constexpr double dot(Vec2 o) const { return x * o.x + y * o.y; }
  constexpr bool is_zero() const { return x == 0.0 && y == 0.0; }

  /// rcss normalize(v, l) = v * l / max(|v|, EPS).
  Vec2 normalized(double l) const {
    const double len = r();
    return *this * (l / (len > kEps ? len : kEps));
  }
  /// Rotates by `a` radians (rcss PVector::rotate: computes r and th, then polar).
  Vec2 rotated(double a) const;

  /// polar(r, th) = (r cos th, r sin th).
  static Vec2 polar(double r, double th) { return {r * std::cos(th), r * std::sin(th)}; }
};

/// rcss normalize_angle: fmod when |a| > 2pi, then into [-pi, pi].
inline double normalize_angle(double a) {
  if (std::fabs(a) > 2.0 * kPi) a = std::fmod(a, 2.0 * kPi);
  if (a < -kPi) a += 2.0 * kPi;
  if (a > kPi) a -= 2.0 * kPi;
  return a;
}

inline constexpr double deg2rad(double d) { return d * (kPi / 180.0); }
inline constexpr double rad2deg(double r) { return r * (180.0 / kPi); }

/// rcss Quantize(v, q): v if q < EPS, else rint(v/q)*q.
inline double quantize(double v, double q) { return q < kEps ? v : std::rint(v / q) * q; }

}  // namespace sim
