#include "core/modeling/line_fit.h"

#include <cmath>

namespace cicerone::modeling {

void LineFit::add(const Eigen::Vector2d& p) {
  ++n_;
  const Eigen::Vector2d delta = p - mean_;
  mean_ += delta / double(n_);
  scatter_ += delta * (p - mean_).transpose();
}

void LineFit::merge(const LineFit& other) {
  if (other.n_ == 0) return;
  if (n_ == 0) {
    *this = other;
    return;
  }
  const double n1 = double(n_), n2 = double(other.n_), n = n1 + n2;
  const Eigen::Vector2d delta = other.mean_ - mean_;
  mean_ += delta * (n2 / n);
  scatter_ += other.scatter_ + delta * delta.transpose() * (n1 * n2 / n);
  n_ += other.n_;
}

Eigen::Vector2d LineFit::direction() const {
  if (n_ < 2) return Eigen::Vector2d::UnitX();
  // Principal axis of the symmetric 2x2 scatter matrix, in closed form.
  const double a = scatter_(0, 0), b = scatter_(0, 1), c = scatter_(1, 1);
  const double angle = 0.5 * std::atan2(2.0 * b, a - c);
  return {std::cos(angle), std::sin(angle)};
}

double LineFit::rms() const {
  if (n_ < 2) return 0.0;
  const double a = scatter_(0, 0), b = scatter_(0, 1), c = scatter_(1, 1);
  const double smallest = 0.5 * (a + c) - std::sqrt(0.25 * (a - c) * (a - c) + b * b);
  return std::sqrt(std::max(0.0, smallest) / double(n_));
}

}  // namespace cicerone::modeling
