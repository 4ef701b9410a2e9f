#include "core/geometry/polygon.h"

namespace cicerone::geometry {

double Polygon2::signedArea() const {
  double a = 0.0;
  const size_t n = vertices.size();
  for (size_t i = 0; i < n; ++i) {
    const auto& p = vertices[i];
    const auto& q = vertices[(i + 1) % n];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

bool Polygon2::contains(const Eigen::Vector2d& p) const {
  bool inside = false;
  const size_t n = vertices.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const auto& a = vertices[i];
    const auto& b = vertices[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

std::vector<Segment2> Polygon2::edges() const {
  std::vector<Segment2> out;
  const size_t n = vertices.size();
  out.reserve(n);
  for (size_t i = 0; i < n; ++i) out.push_back({vertices[i], vertices[(i + 1) % n]});
  return out;
}

Eigen::Vector2d Polygon2::centroid() const {
  const double a = signedArea();
  if (std::abs(a) < 1e-12) {
    Eigen::Vector2d m = Eigen::Vector2d::Zero();
    for (const auto& v : vertices) m += v;
    return vertices.empty() ? m : Eigen::Vector2d(m / double(vertices.size()));
  }
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  const size_t n = vertices.size();
  for (size_t i = 0; i < n; ++i) {
    const auto& p = vertices[i];
    const auto& q = vertices[(i + 1) % n];
    const double cross = p.x() * q.y() - q.x() * p.y();
    c += (p + q) * cross;
  }
  return c / (6.0 * a);
}

}  // namespace cicerone::geometry
