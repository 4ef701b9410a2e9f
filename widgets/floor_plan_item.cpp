#include "widgets/floor_plan_item.h"

#include <QGraphicsScene>
#include <QGraphicsSceneContextMenuEvent>
#include <QGraphicsSceneMouseEvent>
#include <QGraphicsView>
#include <QMenu>
#include <QPainter>
#include <algorithm>
#include <cmath>

#include "core/modeling/snapping.h"

namespace cicerone::widgets {
namespace {

using modeling::FloorPlan;
using modeling::Wall;
using modeling::WallEnd;

constexpr int kPreviewWallId = -7;  // the wall being drawn, in snapping's temporary plan

Eigen::Vector2d toEigen(const QPointF& p) { return {p.x(), p.y()}; }
QPointF toQt(const Eigen::Vector2d& p) { return {p.x(), p.y()}; }

double distanceToWall(const Wall& w, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = w.b - w.a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - w.a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (w.a + t * d - p).norm();
}

/// Computed walls from dark blue (sure) to pale blue (barely supported); drawn ones violet.
QColor wallColour(const Wall& w) {
  if (w.support == 0) return {120, 60, 170};
  const double c = std::clamp(w.confidence, 0.0, 1.0);
  return {int(150 - 120 * c), int(160 - 110 * c), int(215 - 45 * c)};
}

QPen cosmeticPen(const QColor& colour, double width, Qt::PenStyle style = Qt::SolidLine) {
  QPen pen(colour, width, style, Qt::RoundCap, Qt::RoundJoin);
  pen.setCosmetic(true);
  return pen;
}

}  // namespace

FloorPlanItem::FloorPlanItem() { setAcceptedMouseButtons(Qt::LeftButton | Qt::RightButton); }

void FloorPlanItem::setPlan(const modeling::FloorPlan& plan) {
  prepareGeometryChange();
  plan_ = plan;
  if (selected_ && !plan_.findWall(selected_)) selected_ = 0;
  updateBounds();
  update();
}

void FloorPlanItem::setSelectedWall(int id) {
  if (id == selected_) return;
  selected_ = id;
  update();
}

void FloorPlanItem::setTool(Tool tool) {
  prepareGeometryChange();  // the bounds grow to the view while drawing
  tool_ = tool;
  draw_area_ = {};
  if (tool == Tool::DrawWall && scene() && !scene()->views().isEmpty()) {
    const QGraphicsView* view = scene()->views().front();
    draw_area_ = view->mapToScene(view->viewport()->rect()).boundingRect();
  }
  drawing_ = false;
  dragging_.reset();
  setCursor(tool == Tool::DrawWall ? Qt::CrossCursor : Qt::ArrowCursor);
  update();
}

void FloorPlanItem::updateBounds() {
  QRectF r;
  for (const auto& w : plan_.walls)
    r |= QRectF(toQt(w.a), toQt(w.b)).normalized().adjusted(-0.01, -0.01, 0.01, 0.01);
  // A margin for the handles (pixels) at any usable zoom, and room to draw beyond the plan.
  bounds_ = r.isNull() ? QRectF() : r.adjusted(-2.0, -2.0, 2.0, 2.0);
}

QRectF FloorPlanItem::boundingRect() const {
  // While drawing, also what the view shows: the new wall may go anywhere she sees.
  if (tool_ == Tool::DrawWall) return bounds_ | draw_area_;
  return bounds_;
}

double FloorPlanItem::metresPerPixel() const {
  if (!scene() || scene()->views().isEmpty()) return 0.03;
  const QTransform t = scene()->views().front()->transform();
  const double s = std::hypot(t.m11(), t.m12());
  return s > 0 ? 1.0 / s : 0.03;
}

int FloorPlanItem::wallAt(const QPointF& p, double radius) const {
  int best = 0;
  double best_d = radius;
  for (const auto& w : plan_.walls) {
    const double d = distanceToWall(w, toEigen(p));
    // The selected wall wins ties: it is the one she is working on.
    if (d < best_d || (d <= best_d && w.id == selected_)) {
      best_d = d;
      best = w.id;
    }
  }
  return best;
}

std::optional<FloorPlanItem::Handle> FloorPlanItem::handleAt(const QPointF& p,
                                                             double radius) const {
  std::optional<Handle> best;
  double best_d = radius;
  for (const auto& w : plan_.walls)
    for (WallEnd e : {WallEnd::A, WallEnd::B}) {
      const double d = (w.end(e) - toEigen(p)).norm();
      if (d < best_d) {
        best_d = d;
        best = Handle{w.id, e};
      }
    }
  // The selected wall's ends win within reach: she picked the wall to work on its ends.
  if (const Wall* s = plan_.findWall(selected_)) {
    const double da = (s->a - toEigen(p)).norm(), db = (s->b - toEigen(p)).norm();
    if (std::min(da, db) <= radius) return Handle{s->id, da <= db ? WallEnd::A : WallEnd::B};
  }
  return best;
}

Eigen::Vector2d FloorPlanItem::snappedEnd(const Handle& h, const Eigen::Vector2d& p) const {
  const Wall* dragged = plan_.findWall(h.wall);
  if (!dragged) return p;
  // When a corner is dragged, its other walls move along: they are no target to snap to.
  FloorPlan targets = plan_;
  if (drag_connected_) {
    const Eigen::Vector2d corner = dragged->end(h.end);
    std::erase_if(targets.walls, [&](const Wall& w) {
      return w.id != h.wall && ((w.a - corner).norm() < 1e-6 || (w.b - corner).norm() < 1e-6);
    });
  }
  modeling::SnapOptions options;
  options.corner_radius = std::max(options.corner_radius, kPickPixels * metresPerPixel());
  return modeling::snapEndpoint(targets, h.wall, h.end, p, options).position;
}

Eigen::Vector2d FloorPlanItem::snappedDrawEnd(const Eigen::Vector2d& p) const {
  FloorPlan with_new = plan_;
  Wall preview;
  preview.id = kPreviewWallId;
  preview.a = gesture_from_;
  preview.b = p;
  with_new.walls.push_back(preview);
  modeling::SnapOptions options;
  options.corner_radius = std::max(options.corner_radius, kPickPixels * metresPerPixel());
  return modeling::snapEndpoint(with_new, kPreviewWallId, WallEnd::B, p, options).position;
}

void FloorPlanItem::mousePressEvent(QGraphicsSceneMouseEvent* event) {
  if (event->button() != Qt::LeftButton) {
    event->ignore();
    return;
  }
  const double radius = kPickPixels * metresPerPixel();
  const Eigen::Vector2d p = toEigen(event->scenePos());
  gesture_moved_ = false;
  if (tool_ == Tool::DrawWall) {
    const double snap = std::max(modeling::SnapOptions{}.corner_radius, radius);
    gesture_from_ = modeling::snapToCorner(plan_, p, snap).position;
    gesture_to_ = gesture_from_;
    drawing_ = true;
    event->accept();
    return;
  }
  if (const auto h = handleAt(event->scenePos(), radius)) {
    dragging_ = h;
    drag_connected_ = !(event->modifiers() & Qt::AltModifier);
    gesture_from_ = plan_.findWall(h->wall)->end(h->end);
    gesture_to_ = gesture_from_;
    event->accept();
    return;
  }
  if (const int wall = wallAt(event->scenePos(), radius)) {
    setSelectedWall(wall);
    emit wallSelected(wall);
    event->accept();
    return;
  }
  event->ignore();  // the view pans
}

void FloorPlanItem::mouseMoveEvent(QGraphicsSceneMouseEvent* event) {
  const Eigen::Vector2d p = toEigen(event->scenePos());
  const double pixels =
      (event->screenPos() - event->buttonDownScreenPos(Qt::LeftButton)).manhattanLength();
  if (pixels > 3) gesture_moved_ = true;
  if (dragging_)
    gesture_to_ = snappedEnd(*dragging_, p);
  else if (drawing_)
    gesture_to_ = snappedDrawEnd(p);
  update();
}

void FloorPlanItem::mouseReleaseEvent(QGraphicsSceneMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  if (dragging_) {
    const Handle h = *dragging_;
    dragging_.reset();
    if (gesture_moved_ && (gesture_to_ - gesture_from_).norm() > 1e-4)
      emit editRequested(modeling::edit::MoveEndpoint{h.wall, h.end, gesture_to_, drag_connected_});
  } else if (drawing_) {
    drawing_ = false;
    if ((gesture_to_ - gesture_from_).norm() >= 0.1)
      emit editRequested(modeling::edit::AddWall{0, gesture_from_, gesture_to_, 3.0});
  }
  update();
}

void FloorPlanItem::contextMenuEvent(QGraphicsSceneContextMenuEvent* event) {
  const int wall = wallAt(event->scenePos(), kPickPixels * metresPerPixel());
  if (!wall) {
    event->ignore();
    return;
  }
  const Eigen::Vector2d at = toEigen(event->scenePos());
  QMenu menu;
  QAction* split = menu.addAction(tr("Split wall %1 here").arg(wall));
  QAction* merge = nullptr;
  if (selected_ && selected_ != wall)
    merge = menu.addAction(tr("Merge with the selected wall %1").arg(selected_));
  QAction* remove = menu.addAction(tr("Delete wall %1").arg(wall));
  QAction* chosen = menu.exec(event->screenPos());
  if (chosen == split)
    emit editRequested(modeling::edit::SplitWall{wall, at, 0, 0});
  else if (chosen && chosen == merge)
    emit editRequested(modeling::edit::MergeWalls{selected_, wall});
  else if (chosen == remove)
    emit editRequested(modeling::edit::DeleteWall{wall});
  event->accept();
}

void FloorPlanItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
  // The plan as it would be after the drag in progress, so that every joined wall follows.
  const FloorPlan* shown = &plan_;
  FloorPlan preview;
  if (dragging_ && gesture_moved_) {
    preview =
        modeling::applyEdits(plan_, {modeling::edit::MoveEndpoint{dragging_->wall, dragging_->end,
                                                                  gesture_to_, drag_connected_}});
    shown = &preview;
  }
  painter->setRenderHint(QPainter::Antialiasing, true);
  if (const Wall* s = shown->findWall(selected_)) {
    painter->setPen(cosmeticPen(QColor(255, 150, 0), 10));
    painter->drawLine(toQt(s->a), toQt(s->b));
  }
  for (const auto& w : shown->walls) {
    painter->setPen(cosmeticPen(wallColour(w), 5));
    painter->drawLine(toQt(w.a), toQt(w.b));
  }
  painter->setPen(cosmeticPen(QColor(20, 150, 60), 2, Qt::DashLine));
  for (const auto& o : shown->openings) painter->drawLine(toQt(o.a), toQt(o.b));
  if (drawing_) {
    painter->setPen(cosmeticPen(QColor(120, 60, 170), 4, Qt::DashLine));
    painter->drawLine(toQt(gesture_from_), toQt(gesture_to_));
  }

  // Handles in screen pixels: corners as squares, free ends as rings. Zoomed out they would
  // cover the plan: then only the selected wall's ends.
  const QTransform to_device = painter->worldTransform();
  const double pixels_per_metre = std::hypot(to_device.m11(), to_device.m12());
  const bool all_handles = pixels_per_metre >= kAllHandlesPixelsPerMetre;
  painter->save();
  painter->resetTransform();
  painter->setPen(cosmeticPen(QColor(20, 30, 60), 1.5));
  painter->setBrush(QColor(255, 255, 255));
  for (const auto& c : shown->corners) {
    if (!all_handles) break;
    const QPointF d = to_device.map(toQt(c.position));
    painter->drawRect(QRectF(d.x() - 4, d.y() - 4, 8, 8));
  }
  for (const auto& w : shown->walls) {
    if (!all_handles && w.id != selected_) continue;
    for (const Eigen::Vector2d& e : {w.a, w.b}) {
      const bool at_corner =
          std::any_of(shown->corners.begin(), shown->corners.end(),
                      [&](const auto& c) { return (c.position - e).norm() < 0.03; });
      if (at_corner && all_handles) continue;
      painter->drawEllipse(to_device.map(toQt(e)), 4.0, 4.0);
    }
  }
  if (dragging_ && gesture_moved_) {
    painter->setBrush(QColor(255, 150, 0));
    const QPointF d = to_device.map(toQt(gesture_to_));
    painter->drawRect(QRectF(d.x() - 5, d.y() - 5, 10, 10));
  }
  painter->restore();
}

}  // namespace cicerone::widgets
