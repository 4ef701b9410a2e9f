#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <variant>
#include <vector>

#include "core/modeling/floor_plan.h"

namespace cicerone::modeling {

/// The curator's corrections, kept as a list over the computed plan (never written into it):
/// undo drops the last edit, and a re-run of the extraction re-applies the list to the new plan.
/// Edits name walls by id; computed ids survive re-runs (reconcileIds), and the ids that edits
/// create are >= kFirstEditId (nextEditId), so they never collide with computed ones.
namespace edit {

/// Moves one end of a wall; with `with_connected`, every other wall end at the same corner moves
/// along (dragging a corner).
struct MoveEndpoint {
  int wall = 0;
  WallEnd end = WallEnd::A;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  bool with_connected = true;
};
/// Cuts a wall in two at the point of it nearest to `at`: a .. cut becomes `first_id`,
/// cut .. b becomes `second_id`. Height is kept; support is shared by length.
struct SplitWall {
  int wall = 0;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  int first_id = 0;
  int second_id = 0;
};
/// Joins two walls into one that spans the two ends farthest apart; it keeps `first`'s id and
/// the larger height, support is summed.
struct MergeWalls {
  int first = 0;
  int second = 0;
};
struct DeleteWall {
  int wall = 0;
};
/// A wall the extraction missed, drawn by the curator.
struct AddWall {
  int id = 0;
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  double height = 3.0;
};
struct SetHeight {
  int wall = 0;
  double height = 3.0;
};

}  // namespace edit

using PlanEdit = std::variant<edit::MoveEndpoint, edit::SplitWall, edit::MergeWalls,
                              edit::DeleteWall, edit::AddWall, edit::SetHeight>;

/// An edit that could not be applied, e.g. because its wall is no longer in the computed plan.
struct SkippedEdit {
  std::size_t index = 0;  ///< position in the edit list
  std::string reason;
};

/// The plan the curator sees: `computed` with `edits` applied in order, corners and openings
/// derived again. Edits that do not apply (unknown wall, id taken, bad height) are skipped and
/// listed in `skipped`, if given; the others still apply.
FloorPlan applyEdits(const FloorPlan& computed, const std::vector<PlanEdit>& edits,
                     std::vector<SkippedEdit>* skipped = nullptr,
                     const TopologyOptions& topology = {});

/// The first id for a wall created by a new edit: >= kFirstEditId and above every id that
/// `edits` create.
int nextEditId(const std::vector<PlanEdit>& edits);

/// A short description of an edit, for undo menus and logs ("split wall 12 at (3.10, 4.00)").
std::string describe(const PlanEdit& edit);

}  // namespace cicerone::modeling
