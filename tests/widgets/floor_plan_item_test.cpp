// FloorPlanItem on the real map canvas: a drag of a corner with snapping comes out as one
// MoveEndpoint, undo (the window's kind of command) gives the computed plan back; drawing and
// selecting by mouse.
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>
#include <cmath>
#include <numbers>

#include "app/plan_edit_command.h"
#include "core/modeling/plan_edit.h"
#include "tests/widgets/widget_test_registry.h"
#include "widgets/floor_plan_item.h"
#include "widgets/map_canvas.h"

using namespace cicerone;
using modeling::FloorPlan;
using modeling::PlanEdit;
using modeling::Wall;
using modeling::WallEnd;

namespace {

Wall wall(int id, double x1, double y1, double x2, double y2) {
  Wall w;
  w.id = id;
  w.a = {x1, y1};
  w.b = {x2, y2};
  w.support = 100;
  w.confidence = 0.8;
  return w;
}

/// A 6 x 4 m room, closed on three sides; the fourth wall (id 4) stops 1 m short of the
/// corner at (0, 4), leaving a free end at (0, 3).
FloorPlan room() {
  FloorPlan p;
  p.walls = {wall(1, 0, 0, 6, 0), wall(2, 6, 0, 6, 4), wall(3, 6, 4, 0.0, 4), wall(4, 0, 0, 0, 3)};
  modeling::deriveTopology(p);
  return p;
}

}  // namespace

class FloorPlanItemTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<widgets::MapCanvas> canvas_;
  widgets::FloorPlanItem* item_ = nullptr;

  QPoint screen(double x, double y) const { return canvas_->mapFromScene(QPointF(x, y)); }

  void drag(const QPoint& from, const QPoint& to) {
    QWidget* vp = canvas_->viewport();
    QTest::mousePress(vp, Qt::LeftButton, {}, from);
    // A few steps, as a hand would.
    for (int k = 1; k <= 4; ++k) QTest::mouseMove(vp, from + (to - from) * k / 4);
    QTest::mouseRelease(vp, Qt::LeftButton, {}, to);
  }

 private slots:
  void init() {
    canvas_ = std::make_unique<widgets::MapCanvas>();
    canvas_->resize(800, 600);
    item_ = canvas_->floorPlanItem();
    item_->setPlan(room());
    canvas_->show();
    QVERIFY(QTest::qWaitForWindowExposed(canvas_.get()));
    canvas_->fitAll();
  }
  void cleanup() { canvas_.reset(); }

  void draggingAFreeEndNearACornerSnapsOntoIt() {
    QSignalSpy edits(item_, &widgets::FloorPlanItem::editRequested);
    // The free end (0, 3) let go 6 cm beside the corner (0, 4): it joins the corner exactly.
    drag(screen(0.0, 3.0), screen(0.06, 3.95));
    QCOMPARE(edits.count(), 1);
    const auto e = qvariant_cast<PlanEdit>(edits.at(0).at(0));
    const auto* move = std::get_if<modeling::edit::MoveEndpoint>(&e);
    QVERIFY(move);
    QCOMPARE(move->wall, 4);
    QCOMPARE(move->end, WallEnd::B);
    QVERIFY((move->position - Eigen::Vector2d(0.0, 4.0)).norm() < 1e-9);
  }

  void draggingACornerSnapsToARightAngleAndUndoRestores() {
    // The window's way: each edit on an undo stack, the plan shown again from the list.
    const FloorPlan computed = room();
    std::vector<PlanEdit> list;
    QUndoStack stack;
    auto show = [&] { item_->setPlan(modeling::applyEdits(computed, list)); };
    connect(item_, &widgets::FloorPlanItem::editRequested, this, [&](const PlanEdit& e) {
      stack.push(new app::PlanEditCommand(&list, e, show, QStringLiteral("edit")));
    });
    // The corner (6, 4) dragged to (6.02, 4.5): wall 2 (fixed end (6, 0), square with wall 1
    // there) would be 0.25 degrees off square, so it snaps square, at its dragged length.
    drag(screen(6.0, 4.0), screen(6.02, 4.5));
    QCOMPARE(stack.count(), 1);
    const Wall* w2 = item_->plan().findWall(2);
    QVERIFY(w2);
    QVERIFY(std::abs(w2->b.x() - 6.0) < 1e-9);
    QVERIFY(std::abs(w2->b.y() - 4.5) < 0.05);
    // The corner moved as one: wall 3 starts there too.
    const Wall* w3 = item_->plan().findWall(3);
    QVERIFY((w3->a - w2->b).norm() < 1e-9);
    stack.undo();
    QVERIFY((item_->plan().findWall(3)->a - Eigen::Vector2d(6.0, 4.0)).norm() < 1e-12);
    QVERIFY((item_->plan().findWall(2)->b - Eigen::Vector2d(6.0, 4.0)).norm() < 1e-12);
    stack.redo();
    QVERIFY(std::abs(item_->plan().findWall(3)->a.y() - 4.5) < 0.05);
  }

  void altDragMovesOneEndOnly() {
    QSignalSpy edits(item_, &widgets::FloorPlanItem::editRequested);
    QWidget* vp = canvas_->viewport();
    const QPoint from = screen(6.0, 0.0), to = screen(6.0, -1.0);
    QTest::mousePress(vp, Qt::LeftButton, Qt::AltModifier, from);
    QTest::mouseMove(vp, (from + to) / 2);
    QTest::mouseMove(vp, to);
    QTest::mouseRelease(vp, Qt::LeftButton, Qt::AltModifier, to);
    QCOMPARE(edits.count(), 1);
    const auto e = qvariant_cast<PlanEdit>(edits.at(0).at(0));
    QVERIFY(!std::get<modeling::edit::MoveEndpoint>(e).with_connected);
  }

  void clickSelectsAWall() {
    QSignalSpy selected(item_, &widgets::FloorPlanItem::wallSelected);
    QTest::mouseClick(canvas_->viewport(), Qt::LeftButton, {}, screen(3.0, 0.02));
    QCOMPARE(selected.count(), 1);
    QCOMPARE(selected.at(0).at(0).toInt(), 1);
    QCOMPARE(item_->selectedWall(), 1);
  }

  void drawToolDrawsAWallFromCornerToCorner() {
    item_->setTool(widgets::FloorPlanItem::Tool::DrawWall);
    QSignalSpy edits(item_, &widgets::FloorPlanItem::editRequested);
    // From near the corner (0, 0) to near (6, 4): both ends snap onto the corners.
    drag(screen(0.05, 0.04), screen(5.95, 3.93));
    QCOMPARE(edits.count(), 1);
    const auto e = qvariant_cast<PlanEdit>(edits.at(0).at(0));
    const auto* add = std::get_if<modeling::edit::AddWall>(&e);
    QVERIFY(add);
    QCOMPARE(add->id, 0);  // the owner gives the id
    QVERIFY(add->a.norm() < 1e-9);
    QVERIFY((add->b - Eigen::Vector2d(6.0, 4.0)).norm() < 1e-9);
    // A click without a drag draws nothing.
    QTest::mouseClick(canvas_->viewport(), Qt::LeftButton, {}, screen(3.0, 2.0));
    QCOMPARE(edits.count(), 1);
  }

  void pressOffThePlanLeavesItToTheView() {
    QSignalSpy edits(item_, &widgets::FloorPlanItem::editRequested);
    QSignalSpy selected(item_, &widgets::FloorPlanItem::wallSelected);
    drag(screen(3.0, 2.0), screen(3.5, 2.5));  // the middle of the room: a pan
    QCOMPARE(edits.count(), 0);
    QCOMPARE(selected.count(), 0);
  }
};

CICERONE_REGISTER_TEST(FloorPlanItemTest);

#include "floor_plan_item_test.moc"
