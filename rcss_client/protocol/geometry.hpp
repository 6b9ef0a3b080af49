// 2-D vectors and the one angle helper set, in rcssserver's field frame (x right, y down the field's width).
#pragma once

#include <cmath>
#include <numbers>

namespace rcss::protocol {

/// A point or vector in metres (or m/cycle for velocities).
struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator*(double k) const { return {x * k, y * k}; }
  constexpr Vec2 operator/(double k) const { return {x / k, y / k}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2& operator+=(Vec2 o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  constexpr Vec2& operator-=(Vec2 o) {
    x -= o.x;
    y -= o.y;
    return *this;
  }
  constexpr Vec2& operator*=(double k) {
    x *= k;
    y *= k;
    return *this;
  }
  constexpr bool operator==(const Vec2&) const = default;

  /// Length in the vector's unit.
  /// sqrt(x^2 + y^2) as rcssserver computes it (PVector::r), not std::hypot: the same bits as the server, and
  /// several times faster.
  double norm() const { return std::sqrt(x * x + y * y); }
  constexpr double norm2() const { return x * x + y * y; }
  /// Direction in degrees, (-180, 180].
  double dir_deg() const;
  double dist(Vec2 o) const { return (*this - o).norm(); }
  /// The vector rotated by `deg` degrees (counter-clockwise in the math frame).
  Vec2 rotated_deg(double deg) const;
  /// A vector of length `len` in direction `deg`.
  static Vec2 polar_deg(double len, double deg);
};

inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;

/// Wraps an angle in degrees into (-180, 180].
inline double normalize_deg(double deg) {
  deg = std::fmod(deg, 360.0);
  if (deg > 180.0)
    deg -= 360.0;
  else if (deg <= -180.0)
    deg += 360.0;
  return deg;
}

/// Absolute difference of two directions in degrees, in [0, 180].
inline double angle_diff_deg(double a_deg, double b_deg) { return std::fabs(normalize_deg(a_deg - b_deg)); }

inline double Vec2::dir_deg() const { return (x == 0.0 && y == 0.0) ? 0.0 : std::atan2(y, x) * kDegPerRad; }

inline Vec2 Vec2::rotated_deg(double deg) const {
  const double c = std::cos(deg * kRadPerDeg), s = std::sin(deg * kRadPerDeg);
  return {x * c - y * s, x * s + y * c};
}

inline Vec2 Vec2::polar_deg(double len, double deg) {
  return {len * std::cos(deg * kRadPerDeg), len * std::sin(deg * kRadPerDeg)};
}

inline constexpr Vec2 operator*(double k, Vec2 v) { return v * k; }

}  // namespace rcss::protocol
