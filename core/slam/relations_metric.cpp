#include "core/slam/relations_metric.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace cicerone::slam {

Result<std::vector<Relation>> readRelations(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Error{"cannot open " + path};
  std::vector<Relation> relations;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::vector<double> v;
    double x;
    while (s >> x) v.push_back(x);
    if (v.size() != 8 && v.size() != 5) {
      return Error{path + ":" + std::to_string(number) + ": expected 5 or 8 numbers"};
    }
    relations.push_back({v[0], v[1], geometry::Pose2(v[2], v[3], v.size() == 8 ? v[7] : v[4])});
  }
  return relations;
}

RelationsError evaluateRelations(const std::vector<TrajectoryPose>& trajectory,
                                 const std::vector<Relation>& relations, double tolerance) {
  std::vector<std::pair<double, std::size_t>> times;
  times.reserve(trajectory.size());
  for (std::size_t i = 0; i < trajectory.size(); ++i) times.emplace_back(trajectory[i].time, i);
  std::sort(times.begin(), times.end());
  auto find = [&](double t) -> const geometry::Pose2* {
    auto it = std::lower_bound(times.begin(), times.end(), std::make_pair(t, std::size_t(0)));
    const geometry::Pose2* best = nullptr;
    double best_dt = tolerance;
    for (auto j : {it, it == times.begin() ? it : std::prev(it)}) {
      if (j == times.end()) continue;
      const double dt = std::abs(j->first - t);
      if (dt <= best_dt) {
        best_dt = dt;
        best = &trajectory[j->second].pose;
      }
    }
    return best;
  };
  RelationsError e;
  double t_sum = 0, t_sq = 0, r_sum = 0, r_sq = 0;
  for (const Relation& r : relations) {
    const geometry::Pose2* p1 = find(r.t1);
    const geometry::Pose2* p2 = find(r.t2);
    if (!p1 || !p2) {
      ++e.skipped;
      continue;
    }
    const geometry::Pose2 error = r.delta.between(p1->between(*p2));
    const double t = std::hypot(error.x(), error.y());
    const double a = std::abs(geometry::radToDeg(error.theta()));
    ++e.used;
    t_sum += t;
    t_sq += t * t;
    r_sum += a;
    r_sq += a * a;
    e.translation_max = std::max(e.translation_max, t);
    e.rotation_max = std::max(e.rotation_max, a);
  }
  if (e.used > 0) {
    const double n = double(e.used);
    e.translation_mean = t_sum / n;
    e.rotation_mean = r_sum / n;
    e.translation_std = std::sqrt(std::max(0.0, t_sq / n - e.translation_mean * e.translation_mean));
    e.rotation_std = std::sqrt(std::max(0.0, r_sq / n - e.rotation_mean * e.rotation_mean));
  }
  return e;
}

}  // namespace cicerone::slam
