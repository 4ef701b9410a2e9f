#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <vector>

#include "core/export/session_results.h"
#include "core/modeling/floor_plan.h"
#include "core/modeling/plan_edit.h"
#include "core/pipeline/snapshot.h"

class QAction;
class QMenu;
class QProgressBar;
class QStatusBar;
class QToolButton;
class QUndoStack;

namespace cicerone::sim {
struct World;
}
namespace cicerone::modeling {
struct ExtractionReport;
}
namespace cicerone::widgets {
class MapCanvas;
class ModelView;
class WallInspector;
}  // namespace cicerone::widgets

namespace cicerone::app {

class FloorPlanJob;

/// The floor plan of the session in the window: runs the extraction job on the newest snapshot,
/// keeps the computed plan and the curator's edits (the undo stack's), and shows the plan they
/// give on the map canvas, in the 3D view and in the wall inspector, with one wall selected in
/// all three. A re-run keeps her edits: the new plan takes the old one's wall ids
/// (reconcileIds) and the edit list is applied to it again.
class FloorPlanController : public QObject {
  Q_OBJECT
 public:
  struct Views {
    widgets::MapCanvas* canvas = nullptr;
    widgets::ModelView* model = nullptr;
    widgets::WallInspector* inspector = nullptr;
    QUndoStack* undo = nullptr;
    QStatusBar* status = nullptr;
  };
  FloorPlanController(Views views, QObject* parent);
  ~FloorPlanController() override;

  /// Map menu: extract, cancel, draw tool, delete, show.
  void addActions(QMenu* menu);
  /// The newest snapshot: what the next extraction reads; the 3D path follows it (about 1 Hz).
  void setSnapshot(const pipeline::SnapshotPtr& snapshot);
  /// A new session: no plan, no edits; the 3D view places the map frame in `world`'s frame.
  void reset(const sim::World* world);

  /// Starts the extraction on the newest snapshot; false if it runs already or there is no map.
  /// With `journal` (a session file, after the guidance): from the offline re-optimisation of
  /// its journal instead, moved into the live map's frame (docs/texture.md, session 13).
  bool extract(const QString& journal = {});
  void cancel();
  /// A newly computed plan (what the job delivers): it takes the ids of the walls it replaces,
  /// then the edits apply to it. Returns how many walls kept an id.
  /// `trajectory`: the re-optimised trajectory it came from (empty: the live map's).
  int setComputedPlan(modeling::FloorPlan plan, std::vector<exporting::TrajectoryPose> trajectory = {});
  /// Puts an edit on the undo stack (ids of new walls are given here if they are 0).
  void edit(modeling::PlanEdit edit);
  void selectWall(int id);

  bool hasPlan() const { return has_plan_; }
  bool isExtracting() const;
  const modeling::FloorPlan& plan() const { return plan_; }
  const modeling::FloorPlan& computedPlan() const { return computed_; }
  /// The trajectory the computed plan was extracted from when it was not the live map's: images
  /// posed by it lie on the plan best.
  const std::vector<exporting::TrajectoryPose>& planTrajectory() const { return plan_trajectory_; }
  const std::vector<modeling::PlanEdit>& edits() const { return edits_; }
  int selectedWall() const { return selected_; }
  /// Milliseconds the last refresh of every view took (the edit applied, 2D, 3D rebuilt).
  double lastRefreshMilliseconds() const { return last_refresh_ms_; }
  QAction* extractAction() const { return extract_action_; }
  QAction* drawWallAction() const { return draw_action_; }

 signals:
  void planChanged();
  /// The selected wall changed (0: none).
  void wallSelected(int id);
  void extractionFinished(int walls);

 private:
  void onFinished(const modeling::FloorPlan& plan, const modeling::ExtractionReport& report,
                  const std::vector<exporting::TrajectoryPose>& trajectory);
  void showProgress(int percent, const QString& stage);
  void refresh();
  QString describeEdit(const modeling::PlanEdit& edit) const;

  Views v_;
  FloorPlanJob* job_;
  pipeline::SnapshotPtr latest_;
  modeling::FloorPlan computed_;
  std::vector<exporting::TrajectoryPose> plan_trajectory_;
  modeling::FloorPlan plan_;  ///< computed_ with edits_ applied: what every view shows
  std::vector<modeling::PlanEdit> edits_;
  bool has_plan_ = false;
  int selected_ = 0;
  double last_refresh_ms_ = 0.0;
  QElapsedTimer path_timer_;
  QAction* extract_action_ = nullptr;
  QAction* cancel_action_ = nullptr;
  QAction* draw_action_ = nullptr;
  QAction* delete_action_ = nullptr;
  QAction* show_action_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QToolButton* cancel_button_ = nullptr;
};

}  // namespace cicerone::app
