#include "core/modeling/plan_frame.h"

namespace cicerone::modeling {

double scaleBarLength(double width) {
  double best = 1.0;
  for (double decade = 1.0; decade <= 1e4; decade *= 10)
    for (double m : {1.0, 2.0, 5.0})
      if (m * decade <= width / 5.0) best = m * decade;
  return best;
}

double PlanFrame::scaleBar() const { return scaleBarLength(hi.x() - lo.x()); }

PlanFrame planFrame(const FloorPlan& plan, double pixels_per_metre, double margin,
                    const std::vector<Eigen::Vector2d>& extra) {
  std::vector<Eigen::Vector2d> points = extra;
  for (const auto& w : plan.walls) {
    points.push_back(w.a);
    points.push_back(w.b);
  }
  PlanFrame frame;
  frame.pixels_per_metre = pixels_per_metre;
  if (!points.empty()) {
    frame.lo = frame.hi = points.front();
    for (const auto& p : points) {
      frame.lo = frame.lo.cwiseMin(p);
      frame.hi = frame.hi.cwiseMax(p);
    }
  }
  const Eigen::Vector2d room(margin, margin + 0.8);
  frame.lo -= room;
  frame.hi += room;
  return frame;
}

}  // namespace cicerone::modeling
