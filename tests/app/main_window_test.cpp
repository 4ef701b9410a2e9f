// The whole window on the museum simulator, under Xvfb: every view must receive and draw data,
// the keyboard must drive the robot, and the emergency stop must hold it.
#include <QApplication>
#include <QDir>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>
#include <QToolButton>
#include <QtTest>

#include "app/main_window.h"
#include "core/export/session_cache.h"
#include "app/session_controller.h"
#include "app/session_files.h"
#include <QFile>
#include "widgets/camera_view.h"
#include "widgets/lidar_view.h"
#include "widgets/map_canvas.h"
#include "widgets/model_view.h"
#include "widgets/node_inspector.h"
#include <QLineEdit>
#include <QPushButton>
#include <QUndoStack>
#include <QWheelEvent>
#include <cmath>
#include "widgets/topology_item.h"
#include "core/topology/hybrid_map.h"
#include "core/slam/slam_map_view.h"
#include "widgets/vtk_widget.h"
#include "widgets/vtk_window.h"
#include <QDoubleSpinBox>
#include "app/floor_plan_controller.h"
#include "widgets/floor_plan_item.h"
#include "widgets/wall_inspector.h"
#include "widgets/wall_mosaic_panel.h"
#include "widgets/wall_mosaic_view.h"
#include "app/texture_job.h"
#include "app/wall_texture_controller.h"
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>

using namespace cicerone;

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void allViewsShowTheSimulator();
  void keyboardDrivesAndEmergencyStopHolds();
  void emergencyStopWorksWhileThe3DViewHasFocus();
  void followFromTheToolbarAndTakeOverByHand();
  void guidedTourLeavesLabelledNodesOnTheMap();
  void curatorCorrectsNodesAndUndoes();
  void theSlamMapFollowsANodeSheDrags();
  void optimiseMapNowFromTheMapMenu();
  void floorPlanFromTheMenuEditedIn2DFollowedIn3D();
  void aRecordedSessionReopensWithItsMapAndUndoHistory();
  void texturedWallShowsInTheMosaicPanel();
};

namespace {

bool waitFor(const std::function<bool()>& done, int timeout_ms) {
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > timeout_ms) return false;
    QTest::qWait(50);
  }
  return true;
}

sim::SimulatorOptions testOptions() {
  sim::SimulatorOptions o;
  o.camera.rate_hz = 5.0;
  return o;
}

/// Runs the simulator at `speed` with FOLLOW on, until the robot follows the curator.
bool startFollowing(app::MainWindow& w, double speed) {
  w.setSpeed(speed);
  w.startSession();
  w.setFollowEngaged(true);
  return waitFor([&] { return w.session().followStatus().state == people::FollowState::Following; }, 8000);
}

}  // namespace

void MainWindowTest::allViewsShowTheSimulator() {
  app::MainWindow w;
  w.resize(1500, 950);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  // The odometry-only layers are off by default (SLAM is the map); this test checks them too.
  w.mapCanvas()->setLayerVisible(widgets::MapCanvas::Layer::Points, true);
  w.mapCanvas()->setLayerVisible(widgets::MapCanvas::Layer::Trajectory, true);
  QVERIFY(w.openSimulator("museum", testOptions()));
  w.startSession();
  const bool all = waitFor(
      [&] {
        return w.lidarView()->framesDrawn() > 10 && w.lidarView()->pointsDrawnLastFrame() > 100 &&
               w.cameraView()->framesDrawn() > 3 && w.mapCanvas()->updatesShown() > 10 &&
               w.mapCanvas()->pointsShown() > 200 && w.mapCanvas()->submapsShown() > 0 &&
               w.modelView()->framesRendered() > 0;
      },
      15000);
  QDir().mkpath(CICERONE_ARTIFACTS_DIR);
  w.grab().save(QStringLiteral(CICERONE_ARTIFACTS_DIR "/main_window_museum.png"));
  qInfo("lidar frames %d (points %d), camera frames %d, map updates %d (points %zu, SLAM submaps "
        "%zu), 3D frames %d",
        w.lidarView()->framesDrawn(), w.lidarView()->pointsDrawnLastFrame(),
        w.cameraView()->framesDrawn(), w.mapCanvas()->updatesShown(), w.mapCanvas()->pointsShown(),
        w.mapCanvas()->submapsShown(), w.modelView()->framesRendered());
  QVERIFY(all);
  // The camera shows the museum, not a blank frame: its pixels vary.
  const QImage img = w.cameraView()->image();
  QVERIFY(!img.isNull());
  int distinct = 0;
  QRgb prev = img.pixel(0, 0);
  for (int x = 0; x < img.width(); x += 8) {
    const QRgb c = img.pixel(x, img.height() / 2);
    if (c != prev) ++distinct;
    prev = c;
  }
  QVERIFY2(distinct > 10, "camera image looks blank");
}

void MainWindowTest::keyboardDrivesAndEmergencyStopHolds() {
  app::MainWindow w;
  w.show();
  w.activateWindow();  // shortcuts need an active window; Xvfb has no window manager to do it
  QVERIFY(QTest::qWaitForWindowActive(&w));
  QVERIFY(w.openSimulator("museum", testOptions()));
  w.startSession();
  QVERIFY(waitFor([&] { return w.session().latestSnapshot() && w.session().latestSnapshot()->odometry; }, 5000));
  const double x0 = w.session().latestSnapshot()->odometry_pose.x();
  const double y0 = w.session().latestSnapshot()->odometry_pose.y();
  QTest::keyPress(&w, Qt::Key_Up);
  QTest::qWait(2000);
  QTest::keyRelease(&w, Qt::Key_Up);
  QVERIFY(waitFor([&] { return w.session().latestSnapshot()->command.linear == 0.0; }, 3000));
  const auto moved = w.session().latestSnapshot()->odometry_pose;
  const double dist = std::hypot(moved.x() - x0, moved.y() - y0);
  qInfo("driven %.3f m with the Up key held for 2 s", dist);
  QVERIFY(dist > 0.3);
  // Turn left in place, then on down the corridor: the map grows behind the robot.
  QTest::keyPress(&w, Qt::Key_Left);
  QTest::qWait(1200);
  QTest::keyRelease(&w, Qt::Key_Left);
  QTest::qWait(400);
  const double theta_left = w.session().latestSnapshot()->odometry_pose.theta();
  QTest::keyPress(&w, Qt::Key_Right);
  QTest::qWait(1000);
  QTest::keyRelease(&w, Qt::Key_Right);
  QTest::qWait(400);
  const double theta_right = w.session().latestSnapshot()->odometry_pose.theta();
  qInfo("heading after Left %.3f rad, after Right %.3f rad", theta_left, theta_right);
  QVERIFY(theta_left > 0.3);                  // counter-clockwise is positive
  QVERIFY(theta_right < theta_left - 0.3);
  QTest::keyPress(&w, Qt::Key_W);
  QTest::qWait(2500);
  QTest::keyRelease(&w, Qt::Key_W);
  QTest::qWait(300);
  w.grab().save(QStringLiteral(CICERONE_ARTIFACTS_DIR "/main_window_driven.png"));

  // Emergency stop from the keyboard latches: driving keys do nothing until it is released.
  QTest::keyClick(&w, Qt::Key_Space);
  QVERIFY(w.session().emergencyStopEngaged());
  QTest::qWait(1000);  // the base brakes within its deceleration limit
  const auto before = w.session().latestSnapshot()->odometry_pose;
  QTest::keyPress(&w, Qt::Key_Up);
  QTest::qWait(1500);
  QTest::keyRelease(&w, Qt::Key_Up);
  const auto after = w.session().latestSnapshot()->odometry_pose;
  QVERIFY(std::hypot(after.x() - before.x(), after.y() - before.y()) < 0.02);
  QCOMPARE(w.session().latestSnapshot()->command.linear, 0.0);
  QVERIFY(w.session().emergencyStopEngaged());  // a second Space does not release it either
  QTest::keyClick(&w, Qt::Key_Space);
  QVERIFY(w.session().emergencyStopEngaged());
}

void MainWindowTest::emergencyStopWorksWhileThe3DViewHasFocus() {
  // The 3D view is a native window of its own: keys pressed there must still stop the robot.
  app::MainWindow w;
  w.show();
  w.activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(&w));
  QVERIFY(w.openSimulator("museum", testOptions()));
  w.startSession();
  QWindow* view3d = w.modelView()->vtkWidget()->vtkWindow();
  QTRY_VERIFY(view3d->isExposed());
  QTest::mouseClick(view3d, Qt::LeftButton, Qt::NoModifier, QPoint(40, 40));
  view3d->requestActivate();
  QTRY_COMPARE(QGuiApplication::focusWindow(), view3d);
  QVERIFY(!w.session().emergencyStopEngaged());
  QTest::keyClick(view3d, Qt::Key_Escape);
  QVERIFY(w.session().emergencyStopEngaged());
  // Driving keys reach the robot from there too (and are refused while stopped).
  QTest::keyPress(view3d, Qt::Key_Up);
  QTest::qWait(600);
  QTest::keyRelease(view3d, Qt::Key_Up);
  QCOMPARE(w.session().latestSnapshot()->command.linear, 0.0);
}

void MainWindowTest::followFromTheToolbarAndTakeOverByHand() {
  app::MainWindow w;
  w.resize(1280, 800);
  w.show();
  w.activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(&w));
  QVERIFY(w.openSimulator("museum", testOptions()));
  w.startSession();
  auto* button = w.findChild<QToolButton*>("followButton");
  auto* state = w.findChild<QLabel*>("followState");
  QVERIFY(button && state);
  QVERIFY(button->isVisible() && state->isVisible());
  QVERIFY(state->text().contains("off"));
  QVERIFY(waitFor([&] { return w.session().latestSnapshot() && w.session().latestSnapshot()->odometry; }, 5000));
  const auto start = w.session().latestSnapshot()->odometry_pose;

  // F engages FOLLOW; the curator starts 0.9 m in front of the robot and walks her tour.
  QTest::keyClick(&w, Qt::Key_F);
  QVERIFY(button->isChecked());
  QVERIFY(waitFor([&] { return w.session().followStatus().state == people::FollowState::Following; }, 8000));
  QVERIFY(waitFor([&] { return state->text().contains("following"); }, 1000));
  QVERIFY(waitFor([&] { return w.lidarView()->peopleOverlay().peopleDrawn() >= 1; }, 2000));
  QTest::qWait(3000);
  const auto followed = w.session().latestSnapshot()->odometry_pose;
  const double moved = std::hypot(followed.x() - start.x(), followed.y() - start.y());
  qInfo("FOLLOW: robot moved %.2f m in 3 s behind person #%d, state '%s'", moved,
        w.session().followStatus().target_id, qPrintable(state->text()));
  QVERIFY(moved > 0.3);
  w.grab().save(QStringLiteral(CICERONE_ARTIFACTS_DIR "/main_window_following.png"));

  // A driving key is a take-over: FOLLOW lets go at once and the keys drive.
  QTest::keyPress(&w, Qt::Key_Left);
  QVERIFY(!button->isChecked());
  QVERIFY(waitFor([&] { return w.session().followStatus().state == people::FollowState::Off; }, 1000));
  QTest::keyRelease(&w, Qt::Key_Left);
  QVERIFY(waitFor([&] { return state->text().contains("off"); }, 1000));
}

void MainWindowTest::guidedTourLeavesLabelledNodesOnTheMap() {
  app::MainWindow w;
  w.resize(1280, 800);
  w.show();
  w.activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(&w));
  sim::SimulatorOptions options = testOptions();
  QVERIFY(w.openSimulator("museum", options));
  QVERIFY(startFollowing(w, 2.0));
  QTest::qWait(1500);
  const auto at_here = w.session().latestSnapshot();
  w.createNode(true, "Entrance hall", topology::NodeCategory::Room, "where the tour starts");
  QTest::qWait(5000);
  w.createNode(false, "Corridor", topology::NodeCategory::Corner);
  auto topology_of = [&] { return w.session().latestSnapshot()->topology; };
  QVERIFY(waitFor([&] { return topology_of() && topology_of()->nodes().size() >= 2; }, 4000));
  const auto map = topology_of();
  const topology::Node* here = nullptr;
  int users = 0;
  for (const auto& n : map->nodes()) {
    if (n.type == topology::NodeType::User) ++users;
    if (n.label == "Entrance hall") here = &n;
  }
  QCOMPARE(users, 2);
  QVERIFY(here);
  QCOMPARE(here->notes, std::string("where the tour starts"));
  // HERE is the curator's place: about the follow distance in front of the robot then.
  const auto& robot = at_here->slam->current_pose;
  const double d = std::hypot(here->pose.x() - robot.x(), here->pose.y() - robot.y());
  qInfo("node HERE %.2f m from the robot; %zu nodes, %zu edges", d, map->nodes().size(), map->edges().size());
  QVERIFY(d > 0.6 && d < 3.0);
  QVERIFY(waitFor([&] { return w.mapCanvas()->topologyItem()->map() == topology_of().get(); }, 2000));
  w.grab().save(QStringLiteral(CICERONE_ARTIFACTS_DIR "/main_window_nodes.png"));
}

void MainWindowTest::curatorCorrectsNodesAndUndoes() {
  app::MainWindow w;
  w.resize(1280, 800);
  w.show();
  w.activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(&w));
  QVERIFY(w.openSimulator("museum", testOptions()));
  QVERIFY(startFollowing(w, 2.0));
  QTest::qWait(1500);
  auto shown = [&] { return w.session().topology(); };
  auto views_of = [&](const std::string& label) -> std::shared_ptr<const topology::NodeViews> {
    if (shown())
      for (const auto& n : shown()->nodes())
        if (n.label == label) return n.views;
    return nullptr;
  };
  // The robot looks around at each node (8 views, shown in the inspector), then follows on.
  w.createNode(false, "Entrance", topology::NodeCategory::Room);
  QVERIFY(waitFor([&] { return views_of("Entrance") != nullptr; }, 30000));
  QTest::qWait(2500);
  w.createNode(false, "Corridor", topology::NodeCategory::Corner);
  QVERIFY(waitFor([&] { return shown() && shown()->nodes().size() >= 2; }, 4000));
  auto corridor_views = [&] { return views_of("Corridor"); };
  QVERIFY(waitFor([&] { return corridor_views() != nullptr; }, 30000));
  QVERIFY(corridor_views()->complete);
  QCOMPARE(corridor_views()->images(), 8);
  w.session().setPaused(true);
  QTest::qWait(300);
  int id = 0;
  for (const auto& n : shown()->nodes())
    if (n.label == "Corridor") id = n.id;
  QVERIFY(id);
  auto node = [&]() -> const topology::Node* { return shown()->find(id); };
  const geometry::Pose2 computed = node()->pose;

  // A click on the pin's point selects it and shows it in the inspector.
  widgets::MapCanvas* canvas = w.mapCanvas();
  canvas->centerOn(computed.x(), computed.y());
  QTest::qWait(100);
  const QPoint at = canvas->mapFromScene(QPointF(computed.x(), computed.y()));
  QTest::mouseClick(canvas->viewport(), Qt::LeftButton, {}, at);
  QCOMPARE(w.nodeInspector()->node(), id);
  QCOMPARE(canvas->topologyItem()->selectedNode(), id);
  auto* first_view = w.nodeInspector()->findChild<QLabel*>("nodeView0");
  QVERIFY(first_view && !first_view->pixmap().isNull());
  w.grab().save(QStringLiteral(CICERONE_ARTIFACTS_DIR "/main_window_node_views.png"));

  // Relabel from the inspector, then undo it.
  auto* label = w.nodeInspector()->findChild<QLineEdit*>("nodeLabel");
  QVERIFY(label);
  QCOMPARE(label->text(), QStringLiteral("Corridor"));
  label->setText("Corridor, east end");
  QTest::mouseClick(w.nodeInspector()->findChild<QPushButton*>("nodeApply"), Qt::LeftButton);
  QCOMPARE(node()->label, std::string("Corridor, east end"));
  QCOMPARE(w.undoStack()->count(), 1);
  w.undoStack()->undo();
  QCOMPARE(node()->label, std::string("Corridor"));
  QTRY_COMPARE(label->text(), QStringLiteral("Corridor"));

  // Drag the pin 40 px to the right: the node goes where it was let go, and stays there.
  const QPoint to = at + QPoint(40, 0);
  const QPointF to_map = canvas->mapToScene(to);
  QTest::mousePress(canvas->viewport(), Qt::LeftButton, {}, at);
  QTest::mouseMove(canvas->viewport(), at + QPoint(20, 0));
  QTest::mouseMove(canvas->viewport(), to);
  QTest::mouseRelease(canvas->viewport(), Qt::LeftButton, {}, to);
  QVERIFY(node()->corrected_pose);
  QVERIFY(std::abs(node()->pose.x() - to_map.x()) < 1e-6);
  QVERIFY(std::abs(node()->pose.y() - to_map.y()) < 1e-6);
  QVERIFY(node()->pose.distanceTo(computed) > 0.2);
  QCOMPARE(w.undoStack()->undoText(), QStringLiteral("Move Corridor"));
  // The robot maps on: the moved node stays where she put it.
  w.session().setPaused(false);
  QTest::qWait(1500);
  w.session().setPaused(true);
  QVERIFY(std::abs(node()->pose.x() - to_map.x()) < 1e-6);
  w.grab().save(QStringLiteral(CICERONE_ARTIFACTS_DIR "/main_window_node_moved.png"));

  // Delete, undo, redo.
  QTest::mouseClick(w.nodeInspector()->findChild<QPushButton*>("nodeDelete"), Qt::LeftButton);
  QVERIFY(!node());
  QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
  QVERIFY(node());
  QVERIFY(std::abs(node()->pose.x() - to_map.x()) < 1e-6);  // still moved: only the delete undone
  w.undoStack()->redo();
  QVERIFY(!node());
  // Back to the robot's own map.
  while (w.undoStack()->canUndo()) w.undoStack()->undo();
  QVERIFY(node());
  QVERIFY(!node()->corrected_pose);
  QCOMPARE(node()->label, std::string("Corridor"));
}

void MainWindowTest::theSlamMapFollowsANodeSheDrags() {
  app::MainWindow w;
  w.resize(1280, 800);
  w.show();
  w.activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(&w));
  QVERIFY(w.openSimulator("museum", testOptions()));
  QVERIFY(startFollowing(w, 4.0));
  // Far enough along the tour that the robot hangs on a scan beyond the first submap (the
  // map's frame, which never moves).
  auto slam = [&] { return w.session().latestSnapshot() ? w.session().latestSnapshot()->slam : nullptr; };
  QVERIFY(waitFor([&] { return slam() && slam()->trajectory.size() > 260; }, 90000));
  w.createNode(false, "Far", topology::NodeCategory::Room);
  auto computed_far = [&]() -> std::optional<topology::Node> {
    if (auto map = w.session().computedTopology())
      for (const auto& n : map->nodes())
        if (n.label == "Far") return n;
    return std::nullopt;
  };
  QVERIFY(waitFor([&] { return computed_far() && computed_far()->views && computed_far()->views->complete; }, 60000));
  QTest::qWait(3000);  // the robot follows on, off the pin
  w.session().setPaused(true);
  // Closures found before the pause are optimised within optimization.live_interval (5 s):
  // the map is quiet after that, and "before" is what the scans say.
  QTest::qWait(6000);
  const topology::Node before = *computed_far();
  QVERIFY2(before.anchor.key >= 130, "the node must hang beyond the first submap");
  const auto slam_before = slam();
  widgets::MapCanvas* canvas = w.mapCanvas();
  // Close enough to see a wall move by the 0.4 m she drags.
  auto pixels_per_metre = [&] { return (canvas->mapFromScene(QPointF(1, 0)) - canvas->mapFromScene(QPointF(0, 0))).manhattanLength(); };
  canvas->centerOn(before.pose.x(), before.pose.y());
  QTest::qWait(100);
  {  // the mouse wheel, as she zooms in (which also ends the canvas's fitting to the map)
    const QPointF centre(canvas->viewport()->width() / 2.0, canvas->viewport()->height() / 2.0);
    const double notches = std::log(100.0 / pixels_per_metre()) / std::log(1.0015);
    QWheelEvent wheel(centre, canvas->viewport()->mapToGlobal(centre), QPoint(), QPoint(0, int(notches)),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(canvas->viewport(), &wheel);
  }
  canvas->centerOn(before.pose.x(), before.pose.y());
  QTest::qWait(300);
  w.grab().save(QStringLiteral(CICERONE_ARTIFACTS_DIR "/main_window_before_drag.png"));

  // She drags the pin 0.4 m; the robot's own map (not just the pin) goes along.
  const QPoint at = canvas->mapFromScene(QPointF(before.pose.x(), before.pose.y()));
  const QPoint to = at + QPoint(0, int(0.4 * pixels_per_metre()));
  const QPointF to_map = canvas->mapToScene(to);
  QTest::mousePress(canvas->viewport(), Qt::LeftButton, {}, at);
  QTest::mouseMove(canvas->viewport(), at + QPoint(0, 30));
  QTest::mouseMove(canvas->viewport(), to);
  QTest::mouseRelease(canvas->viewport(), Qt::LeftButton, {}, to);
  const Eigen::Vector2d put(to_map.x(), to_map.y());
  const double dragged = (put - before.pose.translation()).norm();
  QVERIFY(dragged > 0.3);
  const bool followed = waitFor([&] { return (computed_far()->pose.translation() - put).norm() < 0.05; }, 10000);
  const topology::Node* shown_far = w.session().topology()->find(before.id);
  qInfo("dragged %.2f m; the computed node is %.3f m from where she put it; shown at %.3f m from it (%s)",
        dragged, (computed_far()->pose.translation() - put).norm(),
        shown_far ? (shown_far->pose.translation() - put).norm() : -1.0,
        shown_far && shown_far->corrected_pose ? "corrected" : "not corrected");
  QVERIFY(followed);
  // The submaps around it moved along, and the view shows them there.
  QVERIFY(waitFor([&] { return slam() != slam_before && slam()->version > slam_before->version; }, 5000));
  QTest::qWait(2500);  // a composite of the moved submaps
  w.grab().save(QStringLiteral(CICERONE_ARTIFACTS_DIR "/main_window_after_drag.png"));
  // Undo: the map goes back to what the scans say.
  w.undoStack()->undo();
  QVERIFY(waitFor([&] { return (computed_far()->pose.translation() - before.pose.translation()).norm() < 0.05; }, 10000));
}

// Map → Optimise map now: the paused map gets the single optimisation to convergence that QUIT
// would give it (a replay that ended needs it: nothing else asks), and the window says so.
void MainWindowTest::optimiseMapNowFromTheMapMenu() {
  app::MainWindow w;
  w.resize(1280, 800);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  QVERIFY(w.openSimulator("museum", testOptions()));
  QVERIFY(startFollowing(w, 4.0));
  auto slam = [&] { return w.session().latestSnapshot() ? w.session().latestSnapshot()->slam : nullptr; };
  QVERIFY(waitFor([&] { return slam() && slam()->trajectory.size() > 150; }, 60000));
  w.session().setPaused(true);
  // The live cadence applies what was found before the pause within 5 s; then the map is quiet.
  QTest::qWait(6000);
  const std::size_t quiet = slam()->graph.optimizations;
  QTest::qWait(1500);
  QCOMPARE(slam()->graph.optimizations, quiet);

  QAction* optimise = w.findChild<QAction*>("optimiseMapAction");
  QVERIFY(optimise);
  bool in_map_menu = false;
  for (QAction* a : w.menuBar()->actions())
    in_map_menu |= a->menu() && a->menu()->actions().contains(optimise) && a->text().contains("Map");
  QVERIFY(in_map_menu);
  optimise->trigger();
  QVERIFY(w.statusBar()->currentMessage().contains("Optimising"));
  QVERIFY(waitFor([&] { return slam()->graph.optimizations == quiet + 1; }, 15000));
  QTest::qWait(1500);
  QCOMPARE(slam()->graph.optimizations, quiet + 1);  // once: no scan came since
  w.grab().save(QStringLiteral(CICERONE_ARTIFACTS_DIR "/main_window_optimised_map.png"));
}

void MainWindowTest::floorPlanFromTheMenuEditedIn2DFollowedIn3D() {
  app::MainWindow w;
  w.resize(1600, 1000);
  w.show();
  w.activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(&w));
  QVERIFY(w.openSimulator("museum", testOptions()));
  QVERIFY(startFollowing(w, 4.0));
  // The robot follows the curator out of the entrance hall for a while.
  QTest::qWait(9000);
  w.session().setPaused(true);
  QTest::qWait(300);

  // Map → Extract floor plan: in the background, the window stays responsive.
  app::FloorPlanController* plan = w.floorPlan();
  QAction* extract = w.findChild<QAction*>("extractFloorPlanAction");
  QVERIFY(extract);
  QMenu* map_menu = nullptr;
  for (QAction* a : w.menuBar()->actions())
    if (a->menu() && a->menu()->actions().contains(extract)) map_menu = a->menu();
  QVERIFY(map_menu);
  QSignalSpy done(plan, &app::FloorPlanController::extractionFinished);
  QElapsedTimer t;
  t.start();
  extract->trigger();
  QVERIFY(plan->isExtracting());
  QVERIFY(!extract->isEnabled());
  QVERIFY(done.wait(30000));
  qInfo("floor plan from the live map: %zu walls, %zu corners, %zu openings, %lld ms",
        plan->plan().walls.size(), plan->plan().corners.size(), plan->plan().openings.size(),
        t.elapsed());
  QVERIFY(plan->plan().walls.size() >= 4);
  QVERIFY(extract->isEnabled());
  widgets::ModelView* model = w.modelView();
  QCOMPARE(model->planQuads(), plan->plan().walls.size());

  // The longest wall, clicked on the canvas: selected there, in 3D and in the inspector.
  const modeling::Wall* longest = &plan->plan().walls.front();
  for (const auto& wall : plan->plan().walls)
    if (wall.length() > longest->length()) longest = &wall;
  const int id = longest->id;
  const Eigen::Vector2d a = longest->a, b = longest->b;
  widgets::MapCanvas* canvas = w.mapCanvas();
  // A point of it with no node within the canvas's 12 px pick radius: a click there is on the
  // wall (the robot's R-nodes lie along its path, which may run beside this wall).
  Eigen::Vector2d mid = 0.5 * (a + b);
  canvas->centerOn(mid.x(), mid.y());
  QTest::qWait(100);
  for (double f : {0.5, 0.4, 0.6, 0.3, 0.7, 0.2, 0.8}) {
    const Eigen::Vector2d q = a + f * (b - a);
    if (!canvas->topologyItem()->nodeAt(QPointF(q.x(), q.y()), 14.0 * canvas->metresPerPixel())) {
      mid = q;
      break;
    }
  }
  QTest::mouseClick(canvas->viewport(), Qt::LeftButton, {}, canvas->mapFromScene(QPointF(mid.x(), mid.y())));
  QCOMPARE(plan->selectedWall(), id);
  QCOMPARE(canvas->floorPlanItem()->selectedWall(), id);
  QCOMPARE(w.wallInspector()->wall(), id);

  // Drag its end A 25 px along the wall, away from it: one edit on the undo stack, the 3D
  // view rebuilt and rendered again.
  canvas->centerOn(a.x(), a.y());
  QTest::qWait(100);
  const QPoint from = canvas->mapFromScene(QPointF(a.x(), a.y()));
  const Eigen::Vector2d out = (a - b).normalized();
  const QPoint to = from + QPoint(int(std::lround(25 * out.x())), int(std::lround(-25 * out.y())));
  const int undo_before = w.undoStack()->count();
  const int frames_before = model->framesRendered();
  QTest::mousePress(canvas->viewport(), Qt::LeftButton, {}, from);
  QTest::mouseMove(canvas->viewport(), (from + to) / 2);
  QTest::mouseMove(canvas->viewport(), to);
  QTest::mouseRelease(canvas->viewport(), Qt::LeftButton, {}, to);
  QCOMPARE(w.undoStack()->count(), undo_before + 1);
  QVERIFY(w.undoStack()->undoText().contains(QString::number(id)));
  const modeling::Wall* moved = plan->plan().findWall(id);
  QVERIFY(moved);
  qInfo("wall %d: %.2f m long, dragged to %.2f m; the refresh took %.1f ms", id, (b - a).norm(),
        moved->length(), plan->lastRefreshMilliseconds());
  QVERIFY(moved->length() > (b - a).norm() + 0.2);
  QVERIFY(waitFor([&] { return model->framesRendered() > frames_before; }, 2000));
  QCOMPARE(model->planQuads(), plan->plan().walls.size());

  // Her height, typed in the inspector.
  auto* height = w.wallInspector()->findChild<QDoubleSpinBox*>("wallHeight");
  QVERIFY(height);
  height->setValue(4.2);
  QCOMPARE(plan->plan().findWall(id)->height, 4.2);
  QCOMPARE(w.undoStack()->count(), undo_before + 2);

  // A wall clicked in 3D is selected on the canvas and in the inspector.
  model->resetCamera();
  model->vtkWidget()->grabFramebuffer();
  int picked = 0;
  QPoint at;
  for (const auto& wall : plan->plan().walls) {
    const auto p = model->wallOnScreen(wall.id);
    if (wall.id != id && p && model->rect().contains(*p) && model->wallAt(*p) == wall.id) {
      picked = wall.id;
      at = *p;
      break;
    }
  }
  QVERIFY(picked);
  // Straight to the VTK window (QTest's window clicks do not reach a native child under Xvfb).
  QWindow* vtk = model->vtkWidget()->vtkWindow();
  const QPointF in_vtk = model->vtkWidget()->mapFrom(model, at);
  for (auto [type, buttons] : {std::pair{QEvent::MouseButtonPress, Qt::LeftButton},
                               std::pair{QEvent::MouseButtonRelease, Qt::NoButton}}) {
    QMouseEvent e(type, in_vtk, vtk->mapToGlobal(in_vtk), Qt::LeftButton, buttons, Qt::NoModifier);
    QCoreApplication::sendEvent(vtk, &e);
  }
  QTRY_COMPARE(plan->selectedWall(), picked);
  QCOMPARE(canvas->floorPlanItem()->selectedWall(), picked);
  QCOMPARE(w.wallInspector()->wall(), picked);
  QDir().mkpath(CICERONE_ARTIFACTS_DIR);
  w.grab().save(QStringLiteral(CICERONE_ARTIFACTS_DIR "/main_window_floor_plan.png"));

  // Undo both: the computed plan again, in 2D and 3D.
  w.undoStack()->undo();
  w.undoStack()->undo();
  QVERIFY(plan->edits().empty());
  const modeling::Wall* back = plan->plan().findWall(id);
  QVERIFY(back);
  QVERIFY((back->a - a).norm() < 1e-9);
  QCOMPARE(back->height, plan->computedPlan().findWall(id)->height);
  QCOMPARE(canvas->floorPlanItem()->plan().findWall(id)->a, a);

  // Redo, then a re-run of the extraction keeps the moved end.
  w.undoStack()->redo();
  const Eigen::Vector2d moved_a = plan->plan().findWall(id)->a;
  QSignalSpy again(plan, &app::FloorPlanController::extractionFinished);
  extract->trigger();
  QVERIFY(again.wait(30000));
  QVERIFY(plan->plan().findWall(id));
  QVERIFY((plan->plan().findWall(id)->a - moved_a).norm() < 1e-9);

  // A plan asked of a journal that cannot be read comes from the live map, and says why.
  QSignalSpy fallback(plan, &app::FloorPlanController::extractionFinished);
  QVERIFY(plan->extract(QStringLiteral("/nonexistent/journal.cicerone")));
  QVERIFY(fallback.wait(30000));
  QVERIFY(plan->plan().walls.size() >= 4);
  const QString said = w.statusBar()->currentMessage();
  QVERIFY2(said.contains("From the live map: the journal is unreadable (") && said.contains("journal.cicerone"),
           qPrintable(said));
}

void MainWindowTest::aRecordedSessionReopensWithItsMapAndUndoHistory() {
  const QString path = QStringLiteral(CICERONE_ARTIFACTS_DIR "/main_window_session.cicerone");
  for (const char* suffix : {"", "-wal", "-shm"}) QFile::remove(path + suffix);
  int id = 0;
  std::size_t nodes = 0;
  double zoom = 0.0;
  {
    app::MainWindow w;
    w.resize(1280, 800);
    w.show();
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    QVERIFY(w.openSimulator("museum", testOptions(), path));
    QVERIFY(startFollowing(w, 2.0));
    QTest::qWait(1000);
    w.createNode(false, "Entrance", topology::NodeCategory::Room);
    auto shown = [&] { return w.session().topology(); };
    QVERIFY(waitFor([&] { return shown() && !shown()->nodes().empty(); }, 4000));
    for (const auto& n : shown()->nodes())
      if (n.label == "Entrance") id = n.id;
    QVERIFY(id);
    // Her correction, on the undo stack and (so) in the session.
    auto* label = w.nodeInspector()->findChild<QLineEdit*>("nodeLabel");
    QVERIFY(label);
    QVERIFY(waitFor([&] {
      w.nodeInspector()->setNode(id);
      return label->text() == QStringLiteral("Entrance");
    }, 4000));
    label->setText("Entrance hall");
    QTest::mouseClick(w.nodeInspector()->findChild<QPushButton*>("nodeApply"), Qt::LeftButton);
    QCOMPARE(w.undoStack()->count(), 1);
    QTest::qWait(6000);  // the map goes on; the cache is written every 5 s
    nodes = shown()->nodes().size();
    w.mapCanvas()->setFollowRobot(false);
    w.mapCanvas()->fitAll();
    w.mapCanvas()->scale(2.0, 2.0);
    w.mapCanvas()->centerOn(1.0, -0.5);
    zoom = w.mapCanvas()->metresPerPixel();
    w.close();  // the last cache, the layout and the view go into the file
  }
  QVERIFY(QFile::exists(path));
  app::MainWindow w;
  w.resize(1280, 800);
  w.show();
  w.activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(&w));
  QVERIFY(w.sessionFiles()->openSession(path));
  // At once, from the cache: the map, and her node as she left it.
  auto shown = [&] { return w.session().topology(); };
  QVERIFY(shown());
  QVERIFY(w.sessionFiles()->reviewed());
  QVERIFY(w.sessionFiles()->reviewed()->occupancy);
  QVERIFY(!w.sessionFiles()->reviewed()->trajectory.empty());
  QVERIFY(shown()->find(id));
  QCOMPARE(shown()->find(id)->label, std::string("Entrance hall"));
  QVERIFY(shown()->nodes().size() >= 1 && shown()->nodes().size() <= nodes);
  // Where she was looking.
  QVERIFY(std::abs(w.mapCanvas()->metresPerPixel() - zoom) < 1e-6 * zoom);
  const QPointF centre = w.mapCanvas()->mapToScene(w.mapCanvas()->viewport()->rect().center());
  QVERIFY(std::hypot(centre.x() - 1.0, centre.y() + 0.5) < 0.2);
  // The undo history came back with it: undo gives the robot's label again.
  QCOMPARE(w.undoStack()->count(), 1);
  QCOMPARE(w.undoStack()->index(), 1);
  w.undoStack()->undo();
  QCOMPARE(shown()->find(id)->label, std::string("Entrance"));
  w.undoStack()->redo();
  QCOMPARE(shown()->find(id)->label, std::string("Entrance hall"));
  // The window showed the cached map; a screenshot for the docs.
  QTest::qWait(500);
  w.grab().save(QStringLiteral(CICERONE_ARTIFACTS_DIR "/main_window_reopened_session.png"));
  // A damaged file opens nothing and says why.
  const QString bad = QStringLiteral(CICERONE_ARTIFACTS_DIR "/not_a_session.cicerone");
  {
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("just text\n");
  }
  QVERIFY(!w.sessionFiles()->openSession(bad));
  QVERIFY(w.sessionFiles()->reviewed());  // the open session stays
}

// A short recorded tour, its plan (from the offline re-optimisation of the journal, as after
// QUIT) and textures: selecting the best textured wall shows that face in the mosaic panel,
// textured where the texturing says and marked where it is not.
void MainWindowTest::texturedWallShowsInTheMosaicPanel() {
  const QString path = QStringLiteral(CICERONE_ARTIFACTS_DIR "/main_window_mosaic.cicerone");
  for (const char* suffix : {"", "-wal", "-shm"}) QFile::remove(path + suffix);
  app::MainWindow w;
  w.resize(1600, 1000);
  w.show();
  w.activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(&w));
  QVERIFY(w.openSimulator("museum", testOptions(), path));
  QVERIFY(startFollowing(w, 4.0));
  QTest::qWait(9000);
  w.session().setPaused(true);
  QSignalSpy planned(w.floorPlan(), &app::FloorPlanController::extractionFinished);
  QVERIFY(w.floorPlan()->extract(path));
  QVERIFY(planned.wait(30000));
  // The re-optimised trajectory came with the plan, moved into the live map's frame: it lies
  // within centimetres of the live one at the same times (the two frames alone differ by more
  // when not fitted: docs/texture.md, session 13).
  const auto& refined = w.floorPlan()->planTrajectory();
  QVERIFY(refined.size() > 50);
  const auto snapshot = w.session().latestSnapshot();
  QVERIFY(snapshot && snapshot->slam);
  const auto live = exporting::trajectoryFromSlam(*snapshot->slam);
  int compared = 0;
  double worst = 0.0;
  for (const auto& l : live)
    for (const auto& r : refined)
      if (std::abs(l.timestamp - r.timestamp) < 1e-6) {
        worst = std::max(worst, (l.pose.translation() - r.pose.translation()).norm());
        ++compared;
      }
  QVERIFY(compared > 20);
  QVERIFY2(worst < 0.10, qPrintable(QStringLiteral("refined trajectory up to %1 m from the live one").arg(worst)));
  QSignalSpy textured(w.wallTexture(), &app::WallTextureController::texturingFinished);
  QVERIFY(w.wallTexture()->start());
  QVERIFY(textured.wait(120000));
  const app::TexturedWalls* walls = w.wallTexture()->last();
  QVERIFY(walls && !walls->faces.empty());
  const texturing::FaceTexture* best = &walls->faces.front();
  for (const auto& f : walls->faces)
    if (f.textured_area > best->textured_area) best = &f;

  w.floorPlan()->selectWall(best->wall_id);
  widgets::WallMosaicPanel* panel = w.wallMosaic();
  QCOMPARE(panel->wall(), best->wall_id);
  auto* side = panel->findChild<QComboBox*>("mosaicSide");
  side->setCurrentIndex(side->findData(int(best->side)));
  QCOMPARE(panel->face(), best);
  QVERIFY2(panel->summary().startsWith(QStringLiteral("Wall %1").arg(best->wall_id)), qPrintable(panel->summary()));
  qInfo("%s", qPrintable(panel->summary()));
  qobject_cast<QDockWidget*>(panel->parentWidget())->raise();
  QTest::qWait(200);
  w.grab().save(QStringLiteral(CICERONE_ARTIFACTS_DIR "/main_window_mosaic.png"));

  // Without the overlays, every drawn pixel of the face shows what the face has there: the
  // mean colour of the texels under it where they are textured, orange where the camera saw the
  // wall but gave no texture, grey where it never saw it.
  panel->findChild<QCheckBox*>("mosaicOutlines")->setChecked(false);
  panel->findChild<QCheckBox*>("mosaicCorners")->setChecked(false);
  widgets::WallMosaicView* view = panel->view();
  const QImage image = view->grab().toImage();
  const double su = best->metres_per_pixel_u, sv = best->metres_per_pixel_v;
  const double length = best->width() * su, height = best->height() * sv;
  const QRectF face = QRectF(view->toWidget(0.0, 0.0), view->toWidget(length, height)).normalized().adjusted(2, 2, -2, -2);
  QVERIFY(face.width() > 100);
  int all = 0, agree = 0, textured_px = 0;
  for (int y = int(face.top()); y < int(face.bottom()); y += 3)
    for (int x = int(face.left()); x < int(face.right()); x += 3) {
      const auto p0 = view->toFace(QPointF(x, y)), p1 = view->toFace(QPointF(x + 1, y + 1));
      const int j0 = std::clamp(int(std::min(p0.u, p1.u) / su), 0, best->width() - 1);
      const int j1 = std::clamp(int(std::max(p0.u, p1.u) / su), j0 + 1, best->width());
      const int i0 = std::clamp(int(p0.v / sv), 0, best->height() - 1), i1 = std::clamp(int(p1.v / sv), i0 + 1, best->height());
      double r = 0, g = 0, b = 0, n = 0;
      int textured_texels = 0;
      for (int i = i0; i < i1; ++i)
        for (int j = j0; j < j1; ++j) {
          const std::uint8_t* c = best->image.row(i) + 3 * j;
          QColor mark = best->seen[size_t(i) * size_t(best->width()) + size_t(j)]
                            ? widgets::WallMosaicView::kUntexturedColour : widgets::WallMosaicView::kUnseenColour;
          const bool has = best->texturedAt(j, i);
          textured_texels += has;
          r += has ? c[0] : mark.red(), g += has ? c[1] : mark.green(), b += has ? c[2] : mark.blue(), n += 1;
        }
      const QColor drawn = image.pixelColor(x, y);
      ++all;
      textured_px += 2 * textured_texels > int(n);
      agree += std::abs(drawn.red() - r / n) + std::abs(drawn.green() - g / n) + std::abs(drawn.blue() - b / n) < 60;
    }
  qInfo("face %d %s: %.1f of %.1f m2 textured; %d of %d drawn pixels agree with the texels under them (%d textured)",
        best->wall_id, texturing::faceSideName(best->side), best->textured_area, length * height, agree, all,
        textured_px);
  QVERIFY(textured_px > all / 2);
  QVERIFY(agree >= 0.95 * all);
}

int main(int argc, char** argv) {
  widgets::VtkWidget::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("CiceroneTest");
  MainWindowTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "main_window_test.moc"
