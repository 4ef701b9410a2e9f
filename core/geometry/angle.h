#pragma once

#include <cmath>
#include <numbers>

namespace cicerone::geometry {

/// Wraps an angle to the half-open interval [-pi, pi).
inline double wrapAngle(double a) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (a >= -std::numbers::pi && a < std::numbers::pi) return a;  // fast path, the usual case
  a = std::fmod(a + std::numbers::pi, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a - std::numbers::pi;
}

/// Smallest signed difference a - b, wrapped to [-pi, pi).
inline double angleDiff(double a, double b) { return wrapAngle(a - b); }

constexpr double degToRad(double d) { return d * std::numbers::pi / 180.0; }
constexpr double radToDeg(double r) { return r * 180.0 / std::numbers::pi; }

}  // namespace cicerone::geometry
