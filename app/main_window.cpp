#include "app/main_window.h"

#include "app/completion_controller.h"

#include <QAction>
#include <algorithm>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QKeyEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSignalBlocker>
#include <QStatusBar>
#include <QToolButton>
#include <QUndoStack>

#include "app/floor_plan_controller.h"
#include "app/node_dialog.h"
#include "app/topology_edit_command.h"
#include "app/plan_edit_command.h"
#include "app/session_controller.h"
#include "app/session_files.h"
#include "app/wall_texture_controller.h"
#include "core/export/session_cache.h"
#include "core/slam/slam_map_view.h"
#include "core/geometry/angle.h"
#include "core/slam/slam_map_view.h"
#include "drivers/simulator_source.h"
#include "widgets/camera_view.h"
#include "widgets/floor_plan_item.h"
#include "widgets/lidar_view.h"
#include "widgets/node_inspector.h"
#include "widgets/topology_item.h"
#include "widgets/map_canvas.h"
#include "widgets/model_view.h"
#include "widgets/status_field.h"
#include "widgets/teleop_pad.h"
#include "widgets/topology_item.h"
#include "widgets/wall_inspector.h"
#include "widgets/wall_mosaic_panel.h"

namespace cicerone::app {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), session_(std::make_unique<SessionController>()) {
  setWindowTitle(tr("Cicerone"));
  setDockOptions(AnimatedDocks | AllowNestedDocks | AllowTabbedDocks);
  map_canvas_ = new widgets::MapCanvas(this);
  setCentralWidget(map_canvas_);
  buildDocks();
  buildActions();
  buildMenus();
  buildToolbars();
  buildStatusBar();
  restoreLayout();

  connect(session_.get(), &SessionController::snapshotReady, this, &MainWindow::onSnapshot);
  connect(session_.get(), &SessionController::scanReady, lidar_view_, &widgets::LidarView::setScan);
  connect(session_.get(), &SessionController::peopleReady, lidar_view_, &widgets::LidarView::setPeople);
  connect(session_.get(), &SessionController::sonarReady, lidar_view_, &widgets::LidarView::setSonar);
  connect(session_.get(), &SessionController::followStatusChanged, this, &MainWindow::showFollowStatus);
  connect(lidar_view_, &widgets::LidarView::personClicked, this, [this](int id) {
    session_->selectFollowTarget(id);
    statusBar()->showMessage(tr("Following person #%1.").arg(id), 5000);
  });
  connect(session_.get(), &SessionController::sourceChanged, this, &MainWindow::onSourceChanged);
  connect(session_.get(), &SessionController::runStateChanged, this, &MainWindow::updateRunState);
  connect(teleop_pad_, &widgets::TeleopPad::changed, this, [this](double f, double t) {
    if (f != 0.0 || t != 0.0) takeOverFromFollow();
    session_->setTeleop(f, t);
  });
  connect(session_.get(), &SessionController::guidanceMessage, this,
          [this](const QString& m) { statusBar()->showMessage(m, 8000); });
  connect(map_canvas_, &widgets::MapCanvas::mapClicked, this, &MainWindow::onMapClicked);
  connect(map_canvas_, &widgets::MapCanvas::nodeDragged, this, [this](int id, double x, double y) {
    const auto map = session_->topology();
    const topology::Node* n = map ? map->find(id) : nullptr;
    if (!n) return;
    editTopology(topology::MoveNodeEdit{id, geometry::Pose2(x, y, n->pose.theta())});
    map_canvas_->topologyItem()->setSelectedNode(id);
    node_inspector_->setNode(id);
  });
  connect(session_.get(), &SessionController::topologyChanged, this, &MainWindow::showTopology);
  connect(node_inspector_, &widgets::NodeInspector::relabelRequested, this,
          [this](int id, const QString& label, topology::NodeCategory category, const QString& notes) {
            editTopology(topology::RelabelEdit{id, label.toStdString(), category, notes.toStdString()});
          });
  connect(node_inspector_, &widgets::NodeInspector::deleteRequested, this,
          [this](int id) { editTopology(topology::RemoveNodeEdit{id}); });
  connect(node_inspector_, &widgets::NodeInspector::mergeRequested, this,
          [this](int kept, int other) { editTopology(topology::MergeNodesEdit{kept, other}); });
  connect(node_inspector_, &widgets::NodeInspector::connectRequested, this,
          [this](int a, int b) { editTopology(topology::AddEdgeEdit{a, b}); });
  connect(map_canvas_, &widgets::MapCanvas::cursorMoved, this, [this](double x, double y) {
    cursor_label_->setStatusText(tr("cursor %1, %2 m").arg(x, 0, 'f', 2).arg(y, 0, 'f', 2));
  });
  // Driving keys work wherever the focus is, except in text fields.
  qApp->installEventFilter(this);
  updateRunState();
}

MainWindow::~MainWindow() {
  qApp->removeEventFilter(this);
  // The undo stack is a child, deleted after session_ is gone; clearing itself it would emit
  // indexChanged and SessionFiles would write an empty history through the freed session.
  disconnect(undo_stack_, nullptr, files_, nullptr);
  session_->close();
}

void MainWindow::buildDocks() {
  auto dock = [this](const QString& title, const QString& name, QWidget* w, Qt::DockWidgetArea a) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);  // for saveState/restoreState
    d->setWidget(w);
    addDockWidget(a, d);
    return d;
  };
  lidar_view_ = new widgets::LidarView;
  camera_view_ = new widgets::CameraView;
  model_view_ = new widgets::ModelView;
  teleop_pad_ = new widgets::TeleopPad;
  node_inspector_ = new widgets::NodeInspector;
  auto* lidar = dock(tr("Lidar"), "dock.lidar", lidar_view_, Qt::RightDockWidgetArea);
  auto* camera = dock(tr("Camera"), "dock.camera", camera_view_, Qt::RightDockWidgetArea);
  auto* model = dock(tr("3D model"), "dock.model", model_view_, Qt::LeftDockWidgetArea);
  auto* pad = dock(tr("Drive"), "dock.drive", teleop_pad_, Qt::LeftDockWidgetArea);
  node_dock_ = dock(tr("Node"), "dock.node", node_inspector_, Qt::RightDockWidgetArea);
  wall_inspector_ = new widgets::WallInspector;
  wall_dock_ = dock(tr("Wall"), "dock.wall", wall_inspector_, Qt::RightDockWidgetArea);
  wall_mosaic_ = new widgets::WallMosaicPanel;
  mosaic_dock_ = dock(tr("Wall mosaic"), "dock.mosaic", wall_mosaic_, Qt::RightDockWidgetArea);
  splitDockWidget(lidar, camera, Qt::Vertical);
  tabifyDockWidget(camera, node_dock_);
  tabifyDockWidget(node_dock_, wall_dock_);
  tabifyDockWidget(wall_dock_, mosaic_dock_);
  camera->raise();
  splitDockWidget(model, pad, Qt::Vertical);
  resizeDocks({model, lidar}, {420, 460}, Qt::Horizontal);
  resizeDocks({model, pad}, {560, 170}, Qt::Vertical);
  resizeDocks({lidar, camera}, {420, 360}, Qt::Vertical);
  teleop_pad_->setMaximumHeight(200);
}

void MainWindow::buildActions() {
  undo_stack_ = new QUndoStack(this);
  start_action_ = new QAction(tr("&Start"), this);
  start_action_->setShortcut(Qt::CTRL | Qt::Key_R);
  start_action_->setToolTip(tr("Start or resume the session (Ctrl+R)"));
  connect(start_action_, &QAction::triggered, this, [this] { session_->start(); });

  pause_action_ = new QAction(tr("&Pause"), this);
  pause_action_->setCheckable(true);
  pause_action_->setShortcut(Qt::CTRL | Qt::Key_P);
  connect(pause_action_, &QAction::toggled, this, [this](bool p) {
    if (p != session_->isPaused()) session_->setPaused(p);
  });

  step_action_ = new QAction(tr("S&tep"), this);
  step_action_->setShortcut(Qt::CTRL | Qt::Key_T);
  step_action_->setToolTip(tr("Paused: advance to the next laser scan (Ctrl+T)"));
  connect(step_action_, &QAction::triggered, this, [this] { session_->stepOnce(); });

  stop_action_ = new QAction(tr("St&op"), this);
  stop_action_->setToolTip(tr("End the session and close the source"));
  connect(stop_action_, &QAction::triggered, this, [this] {
    session_->close();
    onSourceChanged();
  });

  estop_action_ = new QAction(tr("EMERGENCY STOP"), this);
  estop_action_->setCheckable(true);
  estop_action_->setShortcuts({QKeySequence(Qt::Key_Space), QKeySequence(Qt::Key_Escape)});
  estop_action_->setShortcutContext(Qt::ApplicationShortcut);
  estop_action_->setToolTip(tr("Stops the robot at once and keeps it stopped until released "
                               "(Space or Esc engages; click to release)"));
  connect(estop_action_, &QAction::triggered, this, &MainWindow::toggleEmergencyStop);

  follow_action_ = new QAction(tr("FOLLOW"), this);
  follow_action_->setCheckable(true);
  follow_action_->setShortcut(Qt::Key_F);
  follow_action_->setToolTip(tr("Follow the curator: the nearest moving person within 1 m in "
                                "front of the robot, or the person you click in the lidar view "
                                "(F). Driving by hand ends it."));
  connect(follow_action_, &QAction::triggered, this, &MainWindow::setFollow);

  node_here_action_ = new QAction(tr("Node HERE"), this);
  node_here_action_->setShortcut(Qt::Key_N);
  node_here_action_->setToolTip(tr("CREATE-A-NODE-HERE: register a place where the curator "
                                   "stands (needs FOLLOW) (N)"));
  connect(node_here_action_, &QAction::triggered, this,
          [this] { askAndCreateNode(pipeline::GuidanceWorker::Where::Here); });
  node_there_action_ = new QAction(tr("Node THERE"), this);
  node_there_action_->setShortcut(Qt::SHIFT | Qt::Key_N);
  node_there_action_->setToolTip(tr("CREATE-A-NODE-THERE: register a place where the robot is "
                                    "(Shift+N). Shift+click on the map: a node there."));
  connect(node_there_action_, &QAction::triggered, this,
          [this] { askAndCreateNode(pipeline::GuidanceWorker::Where::There); });
  quit_guidance_action_ = new QAction(tr("QUIT guidance"), this);
  quit_guidance_action_->setToolTip(tr("End the guidance: no more nodes; the map stays for review"));
  connect(quit_guidance_action_, &QAction::triggered, this, [this] {
    setFollowEngaged(false);
    session_->quitGuidance();
    statusBar()->showMessage(tr("Guidance ended. The map and its nodes stay for review."), 8000);
  });

  completion_ = new CompletionController(session_.get(), this);
  connect(completion_, &CompletionController::starting, this, [this] {
    setFollowEngaged(false);
    statusBar()->showMessage(tr("Map completion: the robot revisits the R-nodes."), 8000);
  });
  connect(completion_, &CompletionController::progress, this, &MainWindow::setStateLabel);
  connect(completion_, &CompletionController::ended, this, [this](const QString& message) {
    statusBar()->showMessage(message, 15000);
    showFollowStatus(session_->followStatus());
  });

  optimise_map_action_ = new QAction(tr("&Optimise map now"), this);
  optimise_map_action_->setObjectName("optimiseMapAction");
  optimise_map_action_->setShortcut(Qt::CTRL | Qt::SHIFT | Qt::Key_O);
  optimise_map_action_->setToolTip(tr("Close every loop found so far and settle the map on its first scan, "
                                      "as at QUIT: for a replay that has ended, or before reviewing (Ctrl+Shift+O)"));
  connect(optimise_map_action_, &QAction::triggered, this, [this] {
    statusBar()->showMessage(session_->optimiseMapNow()
                                 ? tr("Optimising the map: it settles in a moment.")
                                 : tr("No session: nothing to optimise."),
                             8000);
  });

  fit_action_ = new QAction(tr("&Fit map"), this);
  fit_action_->setShortcut(Qt::CTRL | Qt::Key_0);
  connect(fit_action_, &QAction::triggered, map_canvas_, &widgets::MapCanvas::fitAll);
}

void MainWindow::toggleEmergencyStop(bool engaged) {
  // Shortcuts only ever engage: releasing takes a deliberate click on the button.
  if (!engaged && !estop_button_->underMouse()) {
    estop_action_->setChecked(true);
    return;
  }
  session_->setEmergencyStop(engaged);
  teleop_pad_->setKeyState(false, false, false, false);
  statusBar()->showMessage(engaged ? tr("Emergency stop engaged: the robot will not move until "
                                        "you release it.")
                                   : tr("Emergency stop released."),
                           5000);
  updateRunState();
}

void MainWindow::setFollow(bool engaged) {
  session_->setFollow(engaged);
  if (engaged) teleop_pad_->setKeyState(false, false, false, false);
  statusBar()->showMessage(engaged ? tr("FOLLOW on: walk in front of the robot, within 1 m.")
                                   : tr("FOLLOW off."),
                           5000);
}

void MainWindow::setFollowEngaged(bool engaged) {
  follow_action_->setChecked(engaged);
  setFollow(engaged);
}

void MainWindow::createNode(bool here, const QString& label, topology::NodeCategory category,
                            const QString& notes) {
  pipeline::GuidanceWorker::Command c;
  c.where = here ? pipeline::GuidanceWorker::Where::Here : pipeline::GuidanceWorker::Where::There;
  c.label = label.toStdString();
  c.category = category;
  c.notes = notes.toStdString();
  session_->requestNode(c);
}

void MainWindow::askAndCreateNode(pipeline::GuidanceWorker::Where where, Eigen::Vector2d map_point) {
  const QString title = where == pipeline::GuidanceWorker::Where::Here ? tr("Node where the curator is")
                        : where == pipeline::GuidanceWorker::Where::There ? tr("Node where the robot is")
                                                                          : tr("Node on the map");
  NodeDialog dialog(title, tr("Place %1").arg(++nodes_asked_), this);
  if (dialog.exec() != QDialog::Accepted) return;
  pipeline::GuidanceWorker::Command c;
  c.where = where;
  c.map_point = map_point;
  c.label = dialog.label().toStdString();
  c.category = dialog.category();
  c.notes = dialog.notes().toStdString();
  session_->requestNode(c);
}

void MainWindow::onMapClicked(double x, double y, int node_id) {
  if (QApplication::keyboardModifiers() & Qt::ShiftModifier) {
    askAndCreateNode(pipeline::GuidanceWorker::Where::AtMapPoint, Eigen::Vector2d(x, y));
    return;
  }
  map_canvas_->topologyItem()->setSelectedNode(node_id);
  node_inspector_->setMap(session_->topology());
  node_inspector_->setNode(node_id);
  if (node_id) {
    node_dock_->show();
    node_dock_->raise();
  }
}

void MainWindow::editTopology(topology::TopologyEdit edit) {
  const auto map = session_->topology();
  if (!map) return;
  const QString text = QString::fromStdString(topology::describeEdit(edit, *map));
  undo_stack_->push(new TopologyEditCommand(&topology_edits_, std::move(edit),
                                            [this] { session_->setTopologyEdits(topology_edits_); }, text));
}

void MainWindow::showTopology(const std::shared_ptr<const topology::HybridMap>& map) {
  map_canvas_->topologyItem()->setMap(map);
  node_inspector_->setMap(map);
}

void MainWindow::takeOverFromFollow() {
  if (!follow_action_->isChecked()) return;
  follow_action_->setChecked(false);
  session_->setFollow(false);
  statusBar()->showMessage(tr("Driving by hand: FOLLOW is off."), 5000);
}

void MainWindow::setCompleteAfterQuit(bool on) { completion_->setStartAfterQuit(on); }

void MainWindow::setStateLabel(const QString& text, const QString& colour) {
  follow_state_label_->setText(text);
  follow_state_label_->setStyleSheet(
      QStringLiteral("QLabel { background: %1; color: black; padding: 2px 8px; border-radius: 3px; }")
          .arg(colour));
}

void MainWindow::showFollowStatus(const people::FollowStatus& st) {
  lidar_view_->setFollowStatus(st);
  if (completion_ && completion_->showing()) return;  // the label tells the completion's progress meanwhile
  QString text;
  QString colour;
  switch (st.state) {
    case people::FollowState::Off:
      text = tr("follow: off");
      colour = "#d8d8d8";
      break;
    case people::FollowState::Searching:
      text = tr("follow: searching");
      colour = "#9cc8ff";
      break;
    case people::FollowState::Following:
      text = tr("following #%1 · %2 m").arg(st.target_id).arg(st.distance, 0, 'f', 2);
      if (st.backing_off) text += tr(" · backing off");
      colour = "#8fe09a";
      break;
    case people::FollowState::Waiting:
      text = tr("target #%1 lost · waiting").arg(st.target_id);
      colour = "#ffd36b";
      break;
    case people::FollowState::ObstacleStop:
      text = tr("obstacle at %1 m · stopped").arg(st.clearance, 0, 'f', 2);
      colour = "#ffa060";
      break;
    case people::FollowState::EmergencyStop:
      text = tr("emergency stop");
      colour = "#ff8080";
      break;
  }
  setStateLabel(text, colour);
  // The button shows whether FOLLOW is engaged, whoever engaged it (a click on a person does).
  const bool engaged = st.state != people::FollowState::Off;
  if (follow_action_->isChecked() != engaged) {
    QSignalBlocker block(follow_action_);
    follow_action_->setChecked(engaged);
  }
}

void MainWindow::buildMenus() {
  files_ = new SessionFiles(this, session_.get(), [this] {
    exporting::SessionResults results;
    const auto snap = session_->latestSnapshot();
    if (snap && snap->slam) results = exporting::resultsFromSlam(*snap->slam);
    if (auto map = session_->topology()) results.topology = *map;
    results.plan = floor_plan_->plan();
    results.title = session_->world() ? session_->world()->name : session_->sourceName().toStdString();
    return results;
  }, [this] { return undoHistory(); });
  connect(files_, &SessionFiles::historyReady, this, &MainWindow::restoreHistory);
  connect(files_, &SessionFiles::layoutRestored, this, &MainWindow::keepSafetyToolbarFirst);
  files_->setViewState([this] { return map_canvas_->viewState(); },
                       [this](const QByteArray& bytes) { map_canvas_->restoreViewState(bytes); });
  connect(undo_stack_, &QUndoStack::indexChanged, files_, &SessionFiles::saveHistory);
  connect(files_, &SessionFiles::message, this, [this](const QString& m) { statusBar()->showMessage(m, 10000); });
  connect(files_, &SessionFiles::resultsReady, this,
          [this](const std::shared_ptr<const exporting::SessionResults>& r) {
            showResults(*r);
            // A reviewed session with a plan shows its textured walls as soon as they are made.
            if (!r->plan.walls.empty() && wall_texture_ && !wall_texture_->isRunning()) wall_texture_->start();
          });
  connect(files_, &SessionFiles::newSessionRequested, this, [this](const QString& path) {
    if (openSimulator(last_world_, last_options_, path)) startSession();
  });
  auto* file = menuBar()->addMenu(tr("&File"));
  auto* worlds = file->addMenu(tr("&Simulator"));
  for (const auto& name : drivers::builtinWorldNames()) {
    const QString n = QString::fromStdString(name);
    worlds->addAction(n, this, [this, n] {
      if (openSimulator(n, sim::SimulatorOptions{})) startSession();
    });
  }
  file->addAction(tr("Open &log…"), QKeySequence::Open, this, &MainWindow::openLogDialog);
  file->addSeparator();
  files_->addActions(file);
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  auto* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undo_stack_->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  undo->setObjectName("undoAction");
  QAction* redo = undo_stack_->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  redo->setObjectName("redoAction");
  edit->addActions({undo, redo});

  floor_plan_ = new FloorPlanController(
      {map_canvas_, model_view_, wall_inspector_, undo_stack_, statusBar()}, this);
  connect(floor_plan_, &FloorPlanController::extractionFinished, files_,
          [this] { files_->saveComputedPlan(floor_plan_->computedPlan(), floor_plan_->planTrajectory()); });
  connect(wall_inspector_, &widgets::WallInspector::heightEdited, wall_dock_, &QWidget::raise);
  connect(map_canvas_->floorPlanItem(), &widgets::FloorPlanItem::wallSelected, wall_dock_, &QWidget::raise);
  connect(model_view_, &widgets::ModelView::wallPicked, wall_dock_, &QWidget::raise);
  connect(floor_plan_, &FloorPlanController::wallSelected, wall_mosaic_, &widgets::WallMosaicPanel::setWall);

  auto* session = menuBar()->addMenu(tr("&Session"));
  session->addActions({start_action_, pause_action_, step_action_, stop_action_});
  session->addSeparator();
  session->addAction(follow_action_);
  session->addActions({node_here_action_, node_there_action_, quit_guidance_action_, completion_->action()});
  session->addAction(estop_action_);

  auto* map_menu = menuBar()->addMenu(tr("&Map"));
  map_menu->addAction(optimise_map_action_);
  map_menu->addSeparator();
  floor_plan_->addActions(map_menu);
  map_menu->addSeparator();
  wall_texture_ = new WallTextureController({map_canvas_, model_view_, statusBar(), wall_mosaic_},
                                            {[this] { return files_->sessionPathForTexturing(); },
                                             [this] { return floor_plan_->plan(); },
                                             [this] {
                                               // The trajectory the plan came from when it was
                                               // re-optimised, else the reviewed session's, else
                                               // live SLAM's.
                                               if (!floor_plan_->planTrajectory().empty())
                                                 return floor_plan_->planTrajectory();
                                               if (const auto* r = files_->reviewed()) return r->trajectory;
                                               const auto snap = session_->latestSnapshot();
                                               return snap && snap->slam ? exporting::trajectoryFromSlam(*snap->slam)
                                                                         : std::vector<exporting::TrajectoryPose>{};
                                             }},
                                            this);
  wall_texture_->addActions(map_menu);
  // The guidance over: the plan is extracted (again) and its walls are textured, so that the
  // tour ends with the textured model in the 3D view.
  connect(session_.get(), &SessionController::guidanceEnded, this, [this] {
    completion_->guidanceEnded();
    texture_after_plan_ = true;
    // The plan from the offline re-optimisation of the journal: the textures need poses that
    // fit it best (docs/texture.md, session 13).
    if (!floor_plan_->extract(files_->sessionPathForTexturing()) && !floor_plan_->isExtracting()) {
      texture_after_plan_ = false;
      wall_texture_->start();
    }
  });
  connect(floor_plan_, &FloorPlanController::extractionFinished, this, [this] {
    if (std::exchange(texture_after_plan_, false)) wall_texture_->start();
  });

  view_menu_ = menuBar()->addMenu(tr("&View"));
  for (auto* d : findChildren<QDockWidget*>()) view_menu_->addAction(d->toggleViewAction());
  view_menu_->addSeparator();
  auto layer = [this](const QString& text, widgets::MapCanvas::Layer l, bool shown) {
    auto* a = view_menu_->addAction(text);
    a->setCheckable(true);
    a->setChecked(shown);
    map_canvas_->setLayerVisible(l, shown);
    connect(a, &QAction::toggled, this, [this, l](bool v) {
      map_canvas_->setLayerVisible(l, v);
      if (l == widgets::MapCanvas::Layer::GroundTruth) model_view_->setGroundTruthVisible(v);
      if (l == widgets::MapCanvas::Layer::Occupancy)
        map_canvas_->setLayerVisible(widgets::MapCanvas::Layer::OccupancyWalls, v);
    });
  };
  layer(tr("SLAM map"), widgets::MapCanvas::Layer::Occupancy, true);
  layer(tr("Submap outlines"), widgets::MapCanvas::Layer::SubmapOutlines, false);
  layer(tr("SLAM trajectory"), widgets::MapCanvas::Layer::SlamTrajectory, true);
  layer(tr("Loop closures"), widgets::MapCanvas::Layer::LoopClosures, false);
  layer(tr("Nodes"), widgets::MapCanvas::Layer::Nodes, true);
  auto* r_nodes = view_menu_->addAction(tr("Robot's nodes (R-nodes)"));
  r_nodes->setCheckable(true);
  connect(r_nodes, &QAction::toggled, map_canvas_, &widgets::MapCanvas::setRobotNodesVisible);
  layer(tr("Ground truth (simulator)"), widgets::MapCanvas::Layer::GroundTruth, true);
  layer(tr("Missing wall texture"), widgets::MapCanvas::Layer::MissingTexture, true);
  // Odometry alone drifts: its points and path are for comparison, off unless asked for.
  layer(tr("Scan points by odometry"), widgets::MapCanvas::Layer::Points, false);
  layer(tr("Odometry trajectory"), widgets::MapCanvas::Layer::Trajectory, false);
  view_menu_->addAction(fit_action_);
  view_menu_->addSeparator();
  auto* lang = view_menu_->addMenu(tr("&Language"));
  lang->addAction(QStringLiteral("English"), this, [this] { setLanguage("en"); });
  lang->addAction(QStringLiteral("Italiano"), this, [this] { setLanguage("it"); });

  auto* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Cicerone"), this, &MainWindow::showAbout);
  help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::buildStatusBar() {
  source_label_ = new QLabel(this);
  rates_label_ = new widgets::StatusField(this);
  queue_label_ = new widgets::StatusField(this);
  pose_label_ = new widgets::StatusField(this);
  cursor_label_ = new widgets::StatusField(this);
  statusBar()->addWidget(source_label_);
  statusBar()->addPermanentWidget(rates_label_);
  statusBar()->addPermanentWidget(queue_label_);
  statusBar()->addPermanentWidget(pose_label_);
  statusBar()->addPermanentWidget(cursor_label_);
}

void MainWindow::restoreLayout() {
  QSettings settings;
  if (!restoreGeometry(settings.value("window/geometry").toByteArray())) resize(1280, 800);
  restoreState(settings.value("window/state").toByteArray());
  keepSafetyToolbarFirst();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  files_->saveLayout();
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState());
  session_->close();
  event->accept();
}

bool MainWindow::openSimulator(const QString& world, const sim::SimulatorOptions& options,
                               const QString& record_path) {
  last_world_ = world;
  last_options_ = options;
  const QString error = session_->openSimulator(world, options, record_path);
  if (!error.isEmpty()) {
    statusBar()->showMessage(tr("Cannot open the simulator: %1").arg(error));
    return false;
  }
  return true;
}

bool MainWindow::openLog(const QString& path) {
  const QString error = session_->openLog(path);
  if (!error.isEmpty()) {
    statusBar()->showMessage(tr("Cannot open the log: %1").arg(error));
    return false;
  }
  if (auto n = session_->sourceErrors())
    statusBar()->showMessage(tr("%1 malformed lines skipped (see the log output)").arg(n), 8000);
  return true;
}

void MainWindow::startSession() {
  session_->setSpeed(speed_box_->currentData().toDouble());
  session_->start();
}

void MainWindow::setSpeed(double factor) {
  int index = speed_box_->findData(factor);
  if (index < 0) {
    speed_box_->addItem(QStringLiteral("%1×").arg(factor), factor);
    index = speed_box_->count() - 1;
  }
  speed_box_->setCurrentIndex(index);  // tells the session through currentIndexChanged
}

void MainWindow::openLogDialog() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open a CARMEN log"), QString(), tr("CARMEN logs (*.clf *.log *.gz *.bz2);;All files (*)"));
  if (!path.isEmpty() && openLog(path)) startSession();
}

void MainWindow::onSourceChanged() {
  map_canvas_->clearMap();
  // A new session: the corrections were of the old one's map.
  undo_stack_->clear();
  topology_edits_.clear();
  node_inspector_->setMap(nullptr);
  floor_plan_->reset(session_->world());
  if (wall_texture_) wall_texture_->reset();
  lidar_view_->resetTimeOrigin();
  camera_view_->resetTimeOrigin();
  time_origin_.reset();
  std::vector<geometry::Segment2> walls;
  if (const sim::World* w = session_->world()) {
    // The map is drawn in the odometry frame, which starts at the robot's start pose.
    const geometry::Pose2 T_odom_map = w->robot_start.inverse();
    for (const auto& wall : w->walls)
      for (size_t i = 0; i + 1 < wall.polyline.size(); ++i)
        walls.push_back({T_odom_map * wall.polyline[i], T_odom_map * wall.polyline[i + 1]});
    model_view_->setGroundTruthWorld(*w);
  }
  map_canvas_->setGroundTruthWalls(walls);
  if (!walls.empty()) map_canvas_->fitAll();
  source_label_->setText(session_->sourceName());
  updateRunState();
}

void MainWindow::onSnapshot(const pipeline::SnapshotPtr& snap) {
  if (!snap) return;
  map_canvas_->showSnapshot(*snap);
  completion_->show(snap->completion);
  floor_plan_->setSnapshot(snap);
  node_inspector_->setMap(snap->topology);
  camera_view_->setFrame(snap->camera);
  if (snap->ground_truth) model_view_->setRobotPose(snap->ground_truth->robot);
  const auto& st = snap->stats;
  lidar_view_->setSensorScanRate(st.topics[0].rate_hz);
  rates_label_->setStatusText(tr("laser %1 Hz · odometry %2 Hz · camera %3 Hz")
                            .arg(st.topics[0].rate_hz, 0, 'f', 1)
                            .arg(st.topics[1].rate_hz, 0, 'f', 0)
                            .arg(st.topics[2].rate_hz, 0, 'f', 1));
  const auto& q = st.queues[0];
  QString mapping = tr("mapping queue %1/%2, dropped %3").arg(q.depth).arg(q.capacity).arg(q.dropped);
  if (snap->slam)
    mapping += tr(" · SLAM %1 submaps, %2 loop closures, %3 ms/scan")
                   .arg(snap->slam->submaps.size())
                   .arg(snap->slam->graph.loop_closures)
                   .arg(snap->slam->mean_match_ms, 0, 'f', 1);
  queue_label_->setStatusText(mapping);
  const auto& p = snap->odometry_pose;
  if (!time_origin_ && snap->source_time != 0.0) time_origin_ = snap->source_time;
  pose_label_->setStatusText(tr("pose %1, %2 m, %3°  ·  cmd %4 m/s %5°/s  ·  t %6 s")
                           .arg(p.x(), 0, 'f', 2)
                           .arg(p.y(), 0, 'f', 2)
                           .arg(geometry::radToDeg(p.theta()), 0, 'f', 1)
                           .arg(snap->command.linear, 0, 'f', 2)
                           .arg(geometry::radToDeg(snap->command.angular), 0, 'f', 0)
                           .arg(snap->source_time - time_origin_.value_or(0.0), 0, 'f', 1));
}

void MainWindow::showResults(const exporting::SessionResults& results) {
  auto view = std::make_shared<slam::SlamMapView>();
  view->composite = results.occupancy;
  for (const auto& p : results.trajectory) {
    view->trajectory.push_back(p.pose);
    view->trajectory_stamps.push_back(p.timestamp);
  }
  if (!view->trajectory.empty()) view->current_pose = view->trajectory.back();
  auto snap = std::make_shared<pipeline::Snapshot>();
  snap->slam = view;
  // The status bar reads the topics and the mapping queue: a reviewed session has none moving.
  snap->stats.topics.resize(3);
  snap->stats.queues.resize(1);
  if (!view->trajectory.empty()) snap->odometry_pose = view->trajectory.back();
  map_canvas_->clearMap();
  session_->setReviewTopology(results.topology);
  snap->topology = session_->topology();  // with her edits, also after a rebuild
  onSnapshot(snap);
  if (!results.plan.walls.empty()) floor_plan_->setComputedPlan(results.plan, results.refined_trajectory);
  map_canvas_->fitAll();
  setWindowTitle(tr("Cicerone — %1").arg(QString::fromStdString(results.title)));
}

exporting::CuratorHistory MainWindow::undoHistory() const {
  exporting::CuratorHistory history;
  history.applied = std::size_t(undo_stack_->index());
  for (int i = 0; i < undo_stack_->count(); ++i) {
    const QUndoCommand* c = undo_stack_->command(i);
    if (const auto* t = dynamic_cast<const TopologyEditCommand*>(c)) history.edits.emplace_back(t->edit());
    else if (const auto* p = dynamic_cast<const PlanEditCommand*>(c)) history.edits.emplace_back(p->edit());
  }
  return history;
}

void MainWindow::restoreHistory(const exporting::CuratorHistory& history) {
  undo_stack_->clear();
  topology_edits_.clear();
  for (const auto& e : history.edits) {
    if (const auto* t = std::get_if<topology::TopologyEdit>(&e)) {
      editTopology(*t);
    } else {
      floor_plan_->edit(std::get<modeling::PlanEdit>(e));
    }
  }
  undo_stack_->setIndex(int(std::min<std::size_t>(history.applied, std::size_t(undo_stack_->count()))));
}

void MainWindow::updateRunState() {
  const bool has = session_->hasSource();
  start_action_->setEnabled(has);
  pause_action_->setEnabled(has);
  step_action_->setEnabled(has);
  stop_action_->setEnabled(has);
  {
    const QSignalBlocker block(pause_action_);
    pause_action_->setChecked(session_->isPaused());
  }
  const bool engaged = session_->emergencyStopEngaged();
  estop_action_->setChecked(engaged);
  estop_action_->setText(engaged ? tr("RELEASE STOP") : tr("EMERGENCY STOP"));
  estop_button_->setStyleSheet(
      engaged ? "QToolButton { background: #ffd000; color: black; font-weight: bold; padding: 4px 14px; }"
              : "QToolButton { background: #d01010; color: white; font-weight: bold; padding: 4px 14px; }");
  source_label_->setText(session_->sourceName());
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() != QEvent::KeyPress && event->type() != QEvent::KeyRelease)
    return QMainWindow::eventFilter(watched, event);
  auto* key = static_cast<QKeyEvent*>(event);
  if (key->isAutoRepeat() || key->modifiers() & (Qt::ControlModifier | Qt::AltModifier))
    return QMainWindow::eventFilter(watched, event);
  if (watched->inherits("QLineEdit") || watched->inherits("QTextEdit") ||
      watched->inherits("QAbstractSpinBox"))
    return QMainWindow::eventFilter(watched, event);
  int index = -1;
  switch (key->key()) {
    case Qt::Key_Up: case Qt::Key_W: index = 0; break;
    case Qt::Key_Down: case Qt::Key_S: index = 1; break;
    case Qt::Key_Left: case Qt::Key_A: index = 2; break;
    case Qt::Key_Right: case Qt::Key_D: index = 3; break;
    default: return QMainWindow::eventFilter(watched, event);
  }
  const bool down = event->type() == QEvent::KeyPress;
  if (down) takeOverFromFollow();
  if (keys_[index] != down) {
    keys_[index] = down;
    teleop_pad_->setKeyState(keys_[0], keys_[1], keys_[2], keys_[3]);
  }
  return true;
}

void MainWindow::showAbout() {
  QMessageBox::about(
      this, tr("About Cicerone"),
      tr("<h3>Cicerone %1</h3><p>Supervised robot mapping of cultural-heritage sites: the robot "
         "follows the curator, maps the site with its laser, and turns the walls into textured "
         "3D models for exhibitions.</p><p>Built with Qt %2, VTK, Eigen.</p>")
          .arg(QApplication::applicationVersion(), QString::fromLatin1(qVersion())));
}

void MainWindow::setLanguage(const QString& code) {
  QSettings().setValue("ui/language", code);
  QMessageBox::information(this, tr("Language"),
                           tr("The language will change the next time Cicerone starts."));
}

}  // namespace cicerone::app
