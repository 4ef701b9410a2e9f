#include "core/modeling/plan_edit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <type_traits>

namespace cicerone::modeling {
namespace {

/// Ends closer than this count as the same corner when a corner is dragged.
constexpr double kSameCorner = 1e-3;

std::string fmt(const char* format, auto... args) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, format, args...);
  return buffer;
}

/// Applies one edit; returns an empty string on success, else why it was skipped.
class EditApplier {
 public:
  explicit EditApplier(FloorPlan& plan) : plan_(plan) {}

  std::string operator()(const edit::MoveEndpoint& e) {
    Wall* w = plan_.findWall(e.wall);
    if (!w) return missing(e.wall);
    if (!e.position.allFinite()) return "position is not finite";
    const Eigen::Vector2d old = w->end(e.end);
    if (e.with_connected)
      for (auto& other : plan_.walls)
        for (WallEnd end : {WallEnd::A, WallEnd::B})
          if (&other != w && (other.end(end) - old).norm() < kSameCorner)
            other.end(end) = e.position;
    w->end(e.end) = e.position;
    return {};
  }

  std::string operator()(const edit::SplitWall& e) {
    Wall* w = plan_.findWall(e.wall);
    if (!w) return missing(e.wall);
    if (e.first_id == e.second_id) return "the two parts need different ids";
    for (int id : {e.first_id, e.second_id})
      if (id != e.wall && plan_.findWall(id)) return fmt("id %d is taken", id);
    const double length = w->length();
    const double t = length > 0 ? w->direction().dot(e.at - w->a) : 0.0;
    if (!(t > 1e-3 && t < length - 1e-3)) return "the cut is not inside the wall";
    Wall first = *w, second = *w;
    const Eigen::Vector2d cut = w->a + t * w->direction();
    first.id = e.first_id;
    first.b = cut;
    first.support = int(std::lround(w->support * t / length));
    second.id = e.second_id;
    second.a = cut;
    second.support = w->support - first.support;
    *w = first;
    plan_.walls.push_back(second);
    return {};
  }

  std::string operator()(const edit::MergeWalls& e) {
    Wall* first = plan_.findWall(e.first);
    const Wall* second = plan_.findWall(e.second);
    if (!first) return missing(e.first);
    if (!second) return missing(e.second);
    if (first == second) return "a wall cannot be merged with itself";
    const Eigen::Vector2d ends[4] = {first->a, first->b, second->a, second->b};
    double best = -1.0;
    Eigen::Vector2d a = first->a, b = first->b;
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if ((ends[j] - ends[i]).norm() > best) {
          best = (ends[j] - ends[i]).norm();
          a = ends[i];
          b = ends[j];
        }
    // Keep the first wall's orientation, so that its ends keep their names where possible.
    if ((b - a).dot(first->b - first->a) < 0) std::swap(a, b);
    first->a = a;
    first->b = b;
    first->height = std::max(first->height, second->height);
    first->support += second->support;
    first->confidence = std::max(first->confidence, second->confidence);
    erase(e.second);
    return {};
  }

  std::string operator()(const edit::DeleteWall& e) {
    if (!plan_.findWall(e.wall)) return missing(e.wall);
    erase(e.wall);
    return {};
  }

  std::string operator()(const edit::AddWall& e) {
    if (plan_.findWall(e.id)) return fmt("id %d is taken", e.id);
    if (!e.a.allFinite() || !e.b.allFinite() || (e.b - e.a).norm() < 1e-3) return "degenerate wall";
    if (!(e.height > 0)) return "height must be positive";
    Wall w;
    w.id = e.id;
    w.a = e.a;
    w.b = e.b;
    w.height = e.height;
    w.confidence = 1.0;  // the curator saw it
    plan_.walls.push_back(w);
    return {};
  }

  std::string operator()(const edit::SetHeight& e) {
    Wall* w = plan_.findWall(e.wall);
    if (!w) return missing(e.wall);
    if (!(e.height > 0) || !std::isfinite(e.height)) return "height must be positive";
    w->height = e.height;
    return {};
  }

 private:
  static std::string missing(int id) { return fmt("no wall %d in the plan", id); }
  void erase(int id) {
    std::erase_if(plan_.walls, [id](const Wall& w) { return w.id == id; });
  }
  FloorPlan& plan_;
};

}  // namespace

FloorPlan applyEdits(const FloorPlan& computed, const std::vector<PlanEdit>& edits,
                     std::vector<SkippedEdit>* skipped, const TopologyOptions& topology) {
  FloorPlan plan = computed;
  EditApplier applier(plan);
  for (std::size_t i = 0; i < edits.size(); ++i) {
    std::string why = std::visit(applier, edits[i]);
    if (!why.empty() && skipped) skipped->push_back({i, std::move(why)});
  }
  deriveTopology(plan, topology);
  return plan;
}

int nextEditId(const std::vector<PlanEdit>& edits) {
  int next = kFirstEditId;
  for (const auto& e : edits) {
    if (const auto* s = std::get_if<edit::SplitWall>(&e))
      next = std::max({next, s->first_id + 1, s->second_id + 1});
    if (const auto* a = std::get_if<edit::AddWall>(&e)) next = std::max(next, a->id + 1);
  }
  return next;
}

std::string describe(const PlanEdit& edit) {
  return std::visit(
      [](const auto& e) -> std::string {
        using T = std::decay_t<decltype(e)>;
        if constexpr (std::is_same_v<T, edit::MoveEndpoint>)
          return fmt("move end %c of wall %d to (%.2f, %.2f)", e.end == WallEnd::A ? 'a' : 'b',
                     e.wall, e.position.x(), e.position.y());
        else if constexpr (std::is_same_v<T, edit::SplitWall>)
          return fmt("split wall %d at (%.2f, %.2f) into %d and %d", e.wall, e.at.x(), e.at.y(),
                     e.first_id, e.second_id);
        else if constexpr (std::is_same_v<T, edit::MergeWalls>)
          return fmt("merge wall %d into wall %d", e.second, e.first);
        else if constexpr (std::is_same_v<T, edit::DeleteWall>)
          return fmt("delete wall %d", e.wall);
        else if constexpr (std::is_same_v<T, edit::AddWall>)
          return fmt("add wall %d from (%.2f, %.2f) to (%.2f, %.2f)", e.id, e.a.x(), e.a.y(),
                     e.b.x(), e.b.y());
        else
          return fmt("set height of wall %d to %.2f m", e.wall, e.height);
      },
      edit);
}

}  // namespace cicerone::modeling
