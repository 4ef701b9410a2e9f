#pragma once

#include <QMainWindow>
#include <memory>
#include <optional>

#include "core/pipeline/guidance_worker.h"
#include "core/topology/topology_edit.h"
#include "core/export/curator_edits.h"
#include "core/export/session_results.h"
#include "core/pipeline/snapshot.h"
#include "core/sim/simulator.h"

class QAction;
class QComboBox;
class QDockWidget;
class QUndoStack;
class QLabel;
class QToolBar;
class QToolButton;

namespace cicerone::widgets {
class CameraView;
class LidarView;
class MapCanvas;
class ModelView;
class NodeInspector;
class StatusField;
class TeleopPad;
class WallInspector;
class WallMosaicPanel;
}  // namespace cicerone::widgets

namespace cicerone::app {

class FloorPlanController;
class WallTextureController;
class SessionController;
class SessionFiles;

/// The main window: the map in the middle, lidar, camera, 3D model and drive pad as docks,
/// the session toolbar with the always-visible emergency stop, and the status bar.
class CompletionController;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  SessionController& session() { return *session_; }
  /// Opens a source; on failure shows the error in the status bar and returns false.
  /// With `record_path`, the session is recorded into that new file (*.cicerone).
  bool openSimulator(const QString& world, const sim::SimulatorOptions& options,
                     const QString& record_path = {});
  bool openLog(const QString& path);
  void startSession();
  /// Playback or simulation speed (0 = as fast as possible), as chosen in the toolbar.
  void setSpeed(double factor);
  /// FOLLOW on or off, as the toolbar button does.
  void setFollowEngaged(bool engaged);
  /// Map completion starts by itself when the guidance ends (scripts, demonstrations).
  void setCompleteAfterQuit(bool on);
  /// CREATE-A-NODE-HERE (at the followed curator) or -THERE (at the robot), without a dialog.
  void createNode(bool here, const QString& label, topology::NodeCategory category,
                  const QString& notes = {});

  widgets::LidarView* lidarView() const { return lidar_view_; }
  widgets::CameraView* cameraView() const { return camera_view_; }
  widgets::MapCanvas* mapCanvas() const { return map_canvas_; }
  widgets::ModelView* modelView() const { return model_view_; }
  widgets::NodeInspector* nodeInspector() const { return node_inspector_; }
  QUndoStack* undoStack() const { return undo_stack_; }
  FloorPlanController* floorPlan() const { return floor_plan_; }
  WallTextureController* wallTexture() const { return wall_texture_; }
  SessionFiles* sessionFiles() const { return files_; }
  widgets::WallInspector* wallInspector() const { return wall_inspector_; }
  widgets::WallMosaicPanel* wallMosaic() const { return wall_mosaic_; }

 protected:
  void closeEvent(QCloseEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void buildDocks();
  void buildActions();
  void buildMenus();
  void buildToolbars();
  /// A layout saved by an older build (settings, a session) may put the safety toolbar after
  /// the session's: it goes back in front, where no overflow can hide the stop.
  void keepSafetyToolbarFirst();
  void buildStatusBar();
  void restoreLayout();
  void onSourceChanged();
  void onSnapshot(const pipeline::SnapshotPtr& snapshot);
  /// A reviewed session's results (no live source): the map, trajectory, nodes and plan.
  void showResults(const exporting::SessionResults& results);
  /// The undo stack as the session keeps it, and put back from it.
  exporting::CuratorHistory undoHistory() const;
  void restoreHistory(const exporting::CuratorHistory& history);
  void updateRunState();
  void toggleEmergencyStop(bool engaged);
  void setFollow(bool engaged);
  void showFollowStatus(const people::FollowStatus& status);
  /// The state label in the toolbar: FOLLOW's state, or map completion's while it runs.
  void setStateLabel(const QString& text, const QString& colour);
  /// The curator takes over with the pad or the keys: FOLLOW lets go.
  void takeOverFromFollow();
  /// Asks for label, category and notes, then requests the node.
  void askAndCreateNode(pipeline::GuidanceWorker::Where where, Eigen::Vector2d map_point = {});
  void onMapClicked(double x, double y, int node_id);
  /// A correction of the hybrid map, made undoable.
  void editTopology(topology::TopologyEdit edit);
  void showTopology(const std::shared_ptr<const topology::HybridMap>& map);
  void openLogDialog();
  void showAbout();
  void setLanguage(const QString& code);

  std::unique_ptr<SessionController> session_;
  widgets::LidarView* lidar_view_ = nullptr;
  widgets::CameraView* camera_view_ = nullptr;
  widgets::MapCanvas* map_canvas_ = nullptr;
  widgets::ModelView* model_view_ = nullptr;
  widgets::TeleopPad* teleop_pad_ = nullptr;
  widgets::NodeInspector* node_inspector_ = nullptr;
  QDockWidget* node_dock_ = nullptr;
  widgets::WallInspector* wall_inspector_ = nullptr;
  QDockWidget* wall_dock_ = nullptr;
  widgets::WallMosaicPanel* wall_mosaic_ = nullptr;
  QDockWidget* mosaic_dock_ = nullptr;
  FloorPlanController* floor_plan_ = nullptr;  ///< the floor plan job, its edits and views
  WallTextureController* wall_texture_ = nullptr;  ///< the camera textures on the walls
  bool texture_after_plan_ = false;  ///< QUIT: extract the plan, then texture its walls
  SessionFiles* files_ = nullptr;              ///< New/Open/Save As, exports, layout in the session
  QString last_world_ = QStringLiteral("museum");  ///< for File > New session
  sim::SimulatorOptions last_options_;
  QUndoStack* undo_stack_ = nullptr;
  std::vector<topology::TopologyEdit> topology_edits_;  ///< in force: the undo stack's

  QAction* start_action_ = nullptr;
  QAction* pause_action_ = nullptr;
  QAction* step_action_ = nullptr;
  QAction* stop_action_ = nullptr;
  QAction* estop_action_ = nullptr;
  QAction* fit_action_ = nullptr;
  QAction* optimise_map_action_ = nullptr;
  QAction* follow_action_ = nullptr;
  QAction* node_here_action_ = nullptr;
  QAction* node_there_action_ = nullptr;
  QAction* quit_guidance_action_ = nullptr;
  CompletionController* completion_ = nullptr;
  QLabel* follow_state_label_ = nullptr;
  QComboBox* speed_box_ = nullptr;
  QToolButton* estop_button_ = nullptr;
  QToolBar* safety_toolbar_ = nullptr;
  QToolBar* session_toolbar_ = nullptr;
  QMenu* view_menu_ = nullptr;

  QLabel* source_label_ = nullptr;
  widgets::StatusField* rates_label_ = nullptr;
  widgets::StatusField* pose_label_ = nullptr;
  widgets::StatusField* queue_label_ = nullptr;
  widgets::StatusField* cursor_label_ = nullptr;

  std::optional<double> time_origin_;  ///< first source time of the session, for display
  bool keys_[4] = {false, false, false, false};  ///< up, down, left, right
  int nodes_asked_ = 0;  ///< for default labels
};

}  // namespace cicerone::app
