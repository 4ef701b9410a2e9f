#include "core/sim/solid.h"

#include <algorithm>
#include <limits>

#include "core/geometry/polygon.h"
#include "core/geometry/segment.h"

namespace cicerone::sim {
namespace {

// Thin parts of furniture, in metres: what makes chairs and tables look like legs to a lidar.
constexpr double kChairLegRadius = 0.02;
constexpr double kChairSeatHeight = 0.45;
constexpr double kTableLegSide = 0.05;
constexpr double kTopThickness = 0.04;
constexpr double kEaselLegRadius = 0.015;

Solid circle(const geometry::Pose2& pose, Eigen::Vector2d local, double r, double z0, double z1) {
  Solid s;
  s.shape = Solid::Shape::Circle;
  s.center = pose * local;
  s.radius = r;
  s.z_min = z0;
  s.z_max = z1;
  return s;
}

/// A rectangle centred at `local` in the obstacle frame, half extents hx, hy.
Solid box(const geometry::Pose2& pose, Eigen::Vector2d local, double hx, double hy, double z0,
          double z1) {
  Solid s;
  s.shape = Solid::Shape::Polygon;
  for (const Eigen::Vector2d& corner : {Eigen::Vector2d(-hx, -hy), Eigen::Vector2d(hx, -hy),
                                        Eigen::Vector2d(hx, hy), Eigen::Vector2d(-hx, hy)}) {
    s.polygon.push_back(pose * Eigen::Vector2d(local + corner));
  }
  s.z_min = z0;
  s.z_max = z1;
  return s;
}

}  // namespace

double Solid::distanceTo(const Eigen::Vector2d& p) const {
  if (shape == Shape::Circle) return std::max(0.0, (p - center).norm() - radius);
  geometry::Polygon2 poly{polygon};
  if (poly.contains(p)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < polygon.size(); ++i) {
    const geometry::Segment2 e{polygon[i], polygon[(i + 1) % polygon.size()]};
    d = std::min(d, e.distanceTo(p));
  }
  return d;
}

std::vector<Solid> solidsOf(const Obstacle& o, int index) {
  std::vector<Solid> out;
  const geometry::Pose2& pose = o.pose;
  const double hx = 0.5 * o.size.x(), hy = 0.5 * o.size.y(), h = o.height;
  switch (o.kind) {
    case Obstacle::Kind::Pillar:
      out.push_back(circle(pose, {0, 0}, hx, 0.0, h));
      break;
    case Obstacle::Kind::Pedestal:
    case Obstacle::Kind::Box:
      out.push_back(box(pose, {0, 0}, hx, hy, 0.0, h));
      break;
    case Obstacle::Kind::Chair: {
      // Sitter faces +x; four thin legs, a seat, and a back rest along the -x edge.
      const double seat = std::min(kChairSeatHeight, h);
      const double lx = hx - 0.03, ly = hy - 0.03;
      for (const Eigen::Vector2d& c : {Eigen::Vector2d(lx, ly), Eigen::Vector2d(lx, -ly),
                                       Eigen::Vector2d(-lx, ly), Eigen::Vector2d(-lx, -ly)}) {
        out.push_back(circle(pose, c, kChairLegRadius, 0.0, seat));
      }
      out.push_back(box(pose, {0, 0}, hx, hy, seat - kTopThickness, seat));
      if (h > seat + 0.05) out.push_back(box(pose, {-hx + 0.02, 0}, 0.02, hy, seat, h));
      break;
    }
    case Obstacle::Kind::Table: {
      const double lx = hx - 0.06, ly = hy - 0.06, s = 0.5 * kTableLegSide;
      for (const Eigen::Vector2d& c : {Eigen::Vector2d(lx, ly), Eigen::Vector2d(lx, -ly),
                                       Eigen::Vector2d(-lx, ly), Eigen::Vector2d(-lx, -ly)}) {
        out.push_back(box(pose, c, s, s, 0.0, h - kTopThickness));
      }
      out.push_back(box(pose, {0, 0}, hx, hy, h - kTopThickness, h));
      break;
    }
    case Obstacle::Kind::Easel: {
      // Two front legs and one back leg; the board rests above the scan plane on the front legs.
      out.push_back(circle(pose, {hx * 0.3, hy * 0.8}, kEaselLegRadius, 0.0, h));
      out.push_back(circle(pose, {hx * 0.3, -hy * 0.8}, kEaselLegRadius, 0.0, h));
      out.push_back(circle(pose, {-hx, 0.0}, kEaselLegRadius, 0.0, h * 0.9));
      out.push_back(box(pose, {hx * 0.3 + 0.03, 0.0}, 0.015, hy * 0.9, h * 0.5, h * 0.9));
      break;
    }
  }
  for (Solid& s : out) {
    s.material = o.texture;
    s.obstacle = index;
  }
  return out;
}

std::vector<Solid> solidsOf(const World& world) {
  std::vector<Solid> out;
  for (size_t i = 0; i < world.obstacles.size(); ++i) {
    std::vector<Solid> part = solidsOf(world.obstacles[i], int(i));
    out.insert(out.end(), part.begin(), part.end());
  }
  return out;
}

}  // namespace cicerone::sim
