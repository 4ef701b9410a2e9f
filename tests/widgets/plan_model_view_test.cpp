// The floor plan in the 3D view: N walls give N quads, a click on a wall picks it, the styles
// and the standard views render.
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>
#include <QToolBar>
#include <cmath>

#include "core/geometry/pose2.h"
#include "core/modeling/floor_plan.h"
#include "core/topology/hybrid_map.h"
#include "tests/widgets/widget_test_registry.h"
#include "widgets/model_view.h"
#include "widgets/vtk_widget.h"
#include "widgets/vtk_window.h"

using namespace cicerone;

namespace {

// Straight to the VTK window, as VtkWidgetTest does (QTest's window clicks do not reach a
// native child window under Xvfb).
void sendMouse(QWindow* w, QEvent::Type type, QPoint pos, Qt::MouseButton button,
               Qt::MouseButtons buttons) {
  QMouseEvent event(type, QPointF(pos), w->mapToGlobal(QPointF(pos)), button, buttons,
                    Qt::NoModifier);
  QCoreApplication::sendEvent(w, &event);
}

/// `n` walls around a rectangle of n/4 rooms in a row, each 4 m wide: varied heights.
modeling::FloorPlan rooms(int n) {
  modeling::FloorPlan plan;
  for (int i = 0; i < n; ++i) {
    modeling::Wall w;
    w.id = 10 + i;
    const int room = i / 4, side = i % 4;
    const double x0 = 4.0 * room, x1 = x0 + 3.8;
    const Eigen::Vector2d c[4] = {{x0, 0}, {x1, 0}, {x1, 3}, {x0, 3}};
    w.a = c[side];
    w.b = c[(side + 1) % 4];
    w.height = 2.5 + 0.1 * (i % 5);
    w.support = 50;
    w.confidence = 0.9;
    plan.walls.push_back(w);
  }
  modeling::deriveTopology(plan);
  return plan;
}

}  // namespace

class PlanModelViewTest : public QObject {
  Q_OBJECT

 private slots:
  void buildsOneQuadPerWallAndFollowsEdits() {
    widgets::ModelView view;
    view.resize(700, 500);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    QCOMPARE(view.planQuads(), std::size_t(0));
    view.setFloorPlan(rooms(12));
    QCOMPARE(view.planQuads(), std::size_t(12));
    auto plan = rooms(12);
    plan.walls.pop_back();
    view.setFloorPlan(plan);
    QCOMPARE(view.planQuads(), std::size_t(11));
    view.setFloorPlan(rooms(200));
    QCOMPARE(view.planQuads(), std::size_t(200));
  }

  void clickOnAWallPicksIt() {
    widgets::ModelView view;
    view.resize(800, 600);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setFloorPlan(rooms(8));
    view.setPath({geometry::Pose2(1, 1, 0), geometry::Pose2(5, 1.5, 0)}, nullptr);
    view.resetCamera();
    QVERIFY(!view.vtkWidget()->grabFramebuffer().isNull());
    // The near (south) wall of the second room, id 14, in solid and in wireframe style.
    for (bool wireframe : {false, true}) {
      view.setPlanWireframe(wireframe);
      QVERIFY(!view.vtkWidget()->grabFramebuffer().isNull());
      const auto at = view.wallOnScreen(14);
      QVERIFY(at);
      QVERIFY(view.rect().contains(*at));
      QCOMPARE(view.wallAt(*at), 14);
    }
    QCOMPARE(view.wallAt(QPoint(3, view.height() - 3)), 0);  // background

    // A real click in the VTK window picks it and says so; a drag (orbit) does not.
    view.setPlanWireframe(false);
    view.vtkWidget()->grabFramebuffer();
    QSignalSpy picked(&view, &widgets::ModelView::wallPicked);
    widgets::VtkWindow* window = view.vtkWidget()->vtkWindow();
    const QPoint in_window = view.vtkWidget()->mapFrom(&view, *view.wallOnScreen(14));
    sendMouse(window, QEvent::MouseButtonPress, in_window, Qt::LeftButton, Qt::LeftButton);
    sendMouse(window, QEvent::MouseButtonRelease, in_window, Qt::LeftButton, Qt::NoButton);
    QTRY_COMPARE(picked.count(), 1);
    QCOMPARE(picked.at(0).at(0).toInt(), 14);
    const QPoint away = in_window + QPoint(40, 10);
    sendMouse(window, QEvent::MouseButtonPress, in_window, Qt::LeftButton, Qt::LeftButton);
    sendMouse(window, QEvent::MouseMove, away, Qt::NoButton, Qt::LeftButton);
    sendMouse(window, QEvent::MouseButtonRelease, away, Qt::LeftButton, Qt::NoButton);
    QTest::qWait(50);
    QCOMPARE(picked.count(), 1);
  }

  void standardViewsAndFloorRender() {
    widgets::ModelView view;
    view.resize(600, 400);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.setFloorPlan(rooms(16));
    view.setSelectedWall(13);
    view.setFloorAndCeilingVisible(true);
    auto nodes = std::make_shared<topology::HybridMap>();
    topology::Node u;
    u.type = topology::NodeType::User;
    u.corrected_pose = geometry::Pose2(2, 1.5, 0);
    nodes->addNode(u);
    nodes->updatePoses([](int) { return std::nullopt; });
    view.setPath({geometry::Pose2(1, 1, 0), geometry::Pose2(9, 1.5, 0)}, nodes);
    view.viewFromTop();
    const int before = view.framesRendered();
    const QImage top = view.vtkWidget()->grabFramebuffer();
    QVERIFY(view.framesRendered() > before);
    // From the top every wall is seen: the id-14 wall is on screen.
    const auto at = view.wallOnScreen(14);
    QVERIFY(at && view.rect().contains(*at));
    view.viewInPerspective();
    const QImage perspective = view.vtkWidget()->grabFramebuffer();
    QVERIFY(top != perspective);
    QVERIFY(view.findChild<QToolBar*>("modelToolBar"));
  }
};

CICERONE_REGISTER_TEST(PlanModelViewTest);

#include "plan_model_view_test.moc"
