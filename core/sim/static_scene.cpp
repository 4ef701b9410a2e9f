#include "core/sim/static_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/segment.h"

namespace cicerone::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Ray/segment parameter, or kInf. Inline here because it is the innermost loop of the lidar.
inline double raySegment(const Eigen::Vector2d& o, const Eigen::Vector2d& d,
                         const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double denom = d.x() * e.y() - d.y() * e.x();
  if (std::abs(denom) < 1e-15) return kInf;
  const Eigen::Vector2d w = a - o;
  const double t = (w.x() * e.y() - w.y() * e.x()) / denom;
  const double u = (w.x() * d.y() - w.y() * d.x()) / denom;
  if (t < 0.0 || u < 0.0 || u > 1.0) return kInf;
  return t;
}

inline double rayCircle(const Eigen::Vector2d& o, const Eigen::Vector2d& d,
                        const Eigen::Vector2d& c, double r) {
  const Eigen::Vector2d m = o - c;
  const double b = m.dot(d);
  const double cc = m.squaredNorm() - r * r;
  if (cc > 0.0 && b > 0.0) return kInf;  // outside and pointing away
  const double disc = b * b - cc;
  if (disc < 0.0) return kInf;
  const double t = -b - std::sqrt(disc);
  return t < 0.0 ? 0.0 : t;  // origin inside: hit at once
}

}  // namespace

StaticScene::StaticScene(const World& world, double cell_size) : cell_(cell_size) {
  for (size_t w = 0; w < world.walls.size(); ++w) {
    const Wall& wall = world.walls[w];
    for (size_t s = 0; s + 1 < wall.polyline.size(); ++s) {
      walls_.push_back({wall.polyline[s], wall.polyline[s + 1], int(w), int(s), wall.height});
    }
  }
  solids_ = solidsOf(world);
  for (size_t i = 0; i < walls_.size(); ++i)
    edges_.push_back({walls_[i].a, walls_[i].b, -1, int(i)});
  for (size_t i = 0; i < solids_.size(); ++i) {
    const Solid& s = solids_[i];
    if (s.shape == Solid::Shape::Circle) {
      circles_.push_back(int(i));
    } else {
      for (size_t k = 0; k < s.polygon.size(); ++k) {
        edges_.push_back({s.polygon[k], s.polygon[(k + 1) % s.polygon.size()], int(i), -1});
      }
    }
  }

  // Grid over everything, one cell of margin.
  Eigen::Vector2d lo(kInf, kInf), hi(-kInf, -kInf);
  for (const Edge& e : edges_) {
    lo = lo.cwiseMin(e.a).cwiseMin(e.b);
    hi = hi.cwiseMax(e.a).cwiseMax(e.b);
  }
  for (int c : circles_) {
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(solids_[c].radius);
    lo = lo.cwiseMin(solids_[c].center - r);
    hi = hi.cwiseMax(solids_[c].center + r);
  }
  if (lo.x() > hi.x()) lo = hi = Eigen::Vector2d::Zero();
  origin_ = lo - Eigen::Vector2d::Constant(cell_);
  nx_ = std::max(1, int(std::ceil((hi.x() - origin_.x()) / cell_)) + 1);
  ny_ = std::max(1, int(std::ceil((hi.y() - origin_.y()) / cell_)) + 1);

  std::vector<std::vector<int>> cells(size_t(nx_) * size_t(ny_));
  for (size_t i = 0; i < edges_.size(); ++i) {
    const Edge& e = edges_[i];
    // Walk the segment in small steps: cheap and exact enough for a 0.5 m grid at build time.
    const int n = std::max(1, int(std::ceil((e.b - e.a).norm() / (0.25 * cell_))));
    for (int k = 0; k <= n; ++k) {
      const Eigen::Vector2d p = e.a + (e.b - e.a) * (double(k) / n);
      insert(int(i), p - Eigen::Vector2d::Constant(1e-6), p + Eigen::Vector2d::Constant(1e-6),
             cells);
    }
  }
  for (size_t i = 0; i < circles_.size(); ++i) {
    const Solid& s = solids_[circles_[i]];
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(s.radius);
    insert(int(edges_.size() + i), s.center - r, s.center + r, cells);
  }
  cell_start_.assign(cells.size() + 1, 0);
  for (size_t c = 0; c < cells.size(); ++c) {
    std::sort(cells[c].begin(), cells[c].end());
    cells[c].erase(std::unique(cells[c].begin(), cells[c].end()), cells[c].end());
    cell_start_[c + 1] = cell_start_[c] + int(cells[c].size());
    cell_items_.insert(cell_items_.end(), cells[c].begin(), cells[c].end());
  }
}

void StaticScene::insert(int item, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                         std::vector<std::vector<int>>& cells) const {
  const int x0 = std::clamp(int(std::floor((lo.x() - origin_.x()) / cell_)), 0, nx_ - 1);
  const int x1 = std::clamp(int(std::floor((hi.x() - origin_.x()) / cell_)), 0, nx_ - 1);
  const int y0 = std::clamp(int(std::floor((lo.y() - origin_.y()) / cell_)), 0, ny_ - 1);
  const int y1 = std::clamp(int(std::floor((hi.y() - origin_.y()) / cell_)), 0, ny_ - 1);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) cells[size_t(y) * nx_ + x].push_back(item);
  }
}

RayHit StaticScene::castRay(const Eigen::Vector2d& o, const Eigen::Vector2d& d, double max_t,
                            double z, bool with_solids) const {
  RayHit hit;
  // Clip the ray to the grid rectangle (slab method).
  double t0 = 0.0, t1 = max_t;
  const Eigen::Vector2d hi = origin_ + Eigen::Vector2d(nx_ * cell_, ny_ * cell_);
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (o[k] < origin_[k] || o[k] > hi[k]) return hit;
      continue;
    }
    double ta = (origin_[k] - o[k]) / d[k], tb = (hi[k] - o[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return hit;

  const Eigen::Vector2d p = o + d * t0;
  int ix = std::clamp(int(std::floor((p.x() - origin_.x()) / cell_)), 0, nx_ - 1);
  int iy = std::clamp(int(std::floor((p.y() - origin_.y()) / cell_)), 0, ny_ - 1);
  const int step_x = d.x() > 0 ? 1 : -1, step_y = d.y() > 0 ? 1 : -1;
  double t_max_x = std::abs(d.x()) < 1e-12
                       ? kInf
                       : (origin_.x() + (ix + (d.x() > 0 ? 1 : 0)) * cell_ - o.x()) / d.x();
  double t_max_y = std::abs(d.y()) < 1e-12
                       ? kInf
                       : (origin_.y() + (iy + (d.y() > 0 ? 1 : 0)) * cell_ - o.y()) / d.y();
  const double dt_x = std::abs(d.x()) < 1e-12 ? kInf : cell_ / std::abs(d.x());
  const double dt_y = std::abs(d.y()) < 1e-12 ? kInf : cell_ / std::abs(d.y());

  double best = max_t;
  int best_item = -1;
  const int n_edges = int(edges_.size());
  while (true) {
    const size_t c = size_t(iy) * nx_ + ix;
    for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
      const int item = cell_items_[k];
      double t;
      if (item < n_edges) {
        const Edge& e = edges_[item];
        if (e.solid >= 0) {
          if (!with_solids || !solids_[e.solid].cutsHeight(z)) continue;
        } else if (z > walls_[e.wall_segment].height) {
          continue;
        }
        t = raySegment(o, d, e.a, e.b);
      } else {
        if (!with_solids) continue;
        const Solid& s = solids_[circles_[item - n_edges]];
        if (!s.cutsHeight(z)) continue;
        t = rayCircle(o, d, s.center, s.radius);
      }
      if (t < best) {
        best = t;
        best_item = item;
      }
    }
    const double t_exit = std::min(t_max_x, t_max_y);
    if (best <= t_exit || t_exit > t1) break;
    if (t_max_x < t_max_y) {
      ix += step_x;
      t_max_x += dt_x;
      if (ix < 0 || ix >= nx_) break;
    } else {
      iy += step_y;
      t_max_y += dt_y;
      if (iy < 0 || iy >= ny_) break;
    }
  }
  if (best_item < 0) return hit;

  hit.t = best;
  const Eigen::Vector2d q = o + d * best;
  if (best_item < n_edges) {
    const Edge& e = edges_[best_item];
    const Eigen::Vector2d along = (e.b - e.a).normalized();
    hit.normal = Eigen::Vector2d(-along.y(), along.x());
    if (hit.normal.dot(d) > 0) hit.normal = -hit.normal;
    if (e.solid >= 0) {
      hit.kind = RayHit::Kind::Solid;
      hit.index = e.solid;
    } else {
      hit.kind = RayHit::Kind::Wall;
      hit.index = e.wall_segment;
      hit.u = (q - e.a).norm();
    }
  } else {
    const int s = circles_[best_item - n_edges];
    hit.kind = RayHit::Kind::Solid;
    hit.index = s;
    const Eigen::Vector2d n = q - solids_[s].center;
    hit.normal = n.norm() > 1e-12 ? Eigen::Vector2d(n.normalized()) : Eigen::Vector2d(-d);
  }
  return hit;
}

double StaticScene::itemDistance(int item, const Eigen::Vector2d& p, double z_top) const {
  const int n_edges = int(edges_.size());
  if (item < n_edges) {
    const Edge& e = edges_[item];
    if (e.solid >= 0 && solids_[e.solid].z_min >= z_top) return kInf;
    if (e.solid >= 0) return solids_[e.solid].distanceTo(p);  // 0 inside the polygon
    return geometry::Segment2{e.a, e.b}.distanceTo(p);
  }
  const Solid& s = solids_[circles_[item - n_edges]];
  if (s.z_min >= z_top) return kInf;
  return s.distanceTo(p);
}

double StaticScene::clearance(const Eigen::Vector2d& p, double search_radius, double z_top) const {
  const int x0 =
      std::clamp(int(std::floor((p.x() - search_radius - origin_.x()) / cell_)), 0, nx_ - 1);
  const int x1 =
      std::clamp(int(std::floor((p.x() + search_radius - origin_.x()) / cell_)), 0, nx_ - 1);
  const int y0 =
      std::clamp(int(std::floor((p.y() - search_radius - origin_.y()) / cell_)), 0, ny_ - 1);
  const int y1 =
      std::clamp(int(std::floor((p.y() + search_radius - origin_.y()) / cell_)), 0, ny_ - 1);
  double best = search_radius;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const size_t c = size_t(y) * nx_ + x;
      for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        best = std::min(best, itemDistance(cell_items_[k], p, z_top));
      }
    }
  }
  return best;
}

}  // namespace cicerone::sim
