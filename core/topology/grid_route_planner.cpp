#include "core/topology/grid_route_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace cicerone::topology {
namespace {

constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
constexpr double kStep[8] = {1, 1, 1, 1, M_SQRT2, M_SQRT2, M_SQRT2, M_SQRT2};

}  // namespace

GridRoutePlanner::GridRoutePlanner(const slam::ProbabilityGrid& grid, GridRouteOptions options)
    : options_(options),
      resolution_(grid.resolution()),
      origin_(grid.origin()),
      width_(grid.width()),
      height_(grid.height()) {
  const std::size_t n = std::size_t(width_) * std::size_t(height_);
  free_.assign(n, 0);
  constexpr float kFar = 1e6f;
  clearance_.assign(n, kFar);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const float p = grid.probabilityOr({x, y}, -1.0f);
      const int i = index(x, y);
      if (p >= options_.occupied)
        clearance_[std::size_t(i)] = 0.0f;
      else if (p >= 0.0f && p < options_.seen_free)
        free_[std::size_t(i)] = 1;
    }
  // Chamfer distance (1, sqrt 2) in two passes: within 8 % of the Euclidean distance, which is
  // all a comfort margin needs.
  const float r = float(resolution_), d = float(resolution_ * M_SQRT2);
  auto relax = [&](int x, int y, int nx, int ny, float step) {
    if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) return;
    float& c = clearance_[std::size_t(index(x, y))];
    c = std::min(c, clearance_[std::size_t(index(nx, ny))] + step);
  };
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      relax(x, y, x - 1, y, r);
      relax(x, y, x, y - 1, r);
      relax(x, y, x - 1, y - 1, d);
      relax(x, y, x + 1, y - 1, d);
    }
  for (int y = height_ - 1; y >= 0; --y)
    for (int x = width_ - 1; x >= 0; --x) {
      relax(x, y, x + 1, y, r);
      relax(x, y, x, y + 1, r);
      relax(x, y, x + 1, y + 1, d);
      relax(x, y, x - 1, y + 1, d);
    }
}

double GridRoutePlanner::clearance(const Eigen::Vector2d& p) const {
  const int x = int(std::floor((p.x() - origin_.x()) / resolution_));
  const int y = int(std::floor((p.y() - origin_.y()) / resolution_));
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return 0.0;
  return clearance_[std::size_t(index(x, y))];
}

int GridRoutePlanner::nearestDrivable(const Eigen::Array2i& c) const {
  const int reach = int(std::ceil(options_.escape / resolution_));
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx) {
      const int x = c.x() + dx, y = c.y() + dy;
      if (x < 0 || y < 0 || x >= width_ || y >= height_) continue;
      const double distance = std::hypot(dx, dy) * resolution_;
      if (distance > options_.escape || distance >= best_distance) continue;
      if (!drivable(index(x, y))) continue;
      best = index(x, y);
      best_distance = distance;
    }
  return best;
}

std::optional<std::vector<Eigen::Vector2d>> GridRoutePlanner::route(
    const Eigen::Vector2d& from, const Eigen::Vector2d& to) const {
  auto cellOf = [&](const Eigen::Vector2d& p) {
    return Eigen::Array2i(int(std::floor((p.x() - origin_.x()) / resolution_)),
                          int(std::floor((p.y() - origin_.y()) / resolution_)));
  };
  const int start = nearestDrivable(cellOf(from)), goal = nearestDrivable(cellOf(to));
  if (start < 0 || goal < 0) return std::nullopt;
  const int gx = goal % width_, gy = goal / width_;
  const std::size_t n = clearance_.size();
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  using Entry = std::pair<double, int>;  // (cost + heuristic, cell)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  auto heuristic = [&](int i) {
    return std::hypot(double(i % width_ - gx), double(i / width_ - gy)) * resolution_;
  };
  cost[std::size_t(start)] = 0.0;
  open.push({heuristic(start), start});
  while (!open.empty()) {
    const auto [f, i] = open.top();
    open.pop();
    if (i == goal) break;
    if (f - heuristic(i) > cost[std::size_t(i)] + 1e-9) continue;  // a stale entry
    const int x = i % width_, y = i / width_;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k], ny = y + kDy[k];
      if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
      const int j = index(nx, ny);
      if (!drivable(j)) continue;
      const double margin = std::max(0.0, options_.comfort_clearance - clearance_[std::size_t(j)]);
      const double step = kStep[k] * resolution_ *
                          (1.0 + options_.clearance_weight * margin / options_.comfort_clearance);
      const double c = cost[std::size_t(i)] + step;
      if (c >= cost[std::size_t(j)]) continue;
      cost[std::size_t(j)] = c;
      parent[std::size_t(j)] = i;
      open.push({c + heuristic(j), j});
    }
  }
  if (!std::isfinite(cost[std::size_t(goal)])) return std::nullopt;
  std::vector<Eigen::Vector2d> way;
  for (int i = goal; i >= 0; i = parent[std::size_t(i)])
    way.push_back(origin_ + resolution_ * Eigen::Vector2d(i % width_ + 0.5, i / width_ + 0.5));
  std::reverse(way.begin(), way.end());
  way.front() = from;
  way.back() = to;
  return way;
}

}  // namespace cicerone::topology
