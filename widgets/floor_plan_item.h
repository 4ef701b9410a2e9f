#pragma once

#include <QGraphicsObject>
#include <optional>

#include "core/modeling/floor_plan.h"
#include "core/modeling/plan_edit.h"

Q_DECLARE_METATYPE(cicerone::modeling::PlanEdit)

namespace cicerone::widgets {

/// The floor plan over the map: walls as thick lines (paler where the extraction was less sure),
/// corners and free ends as handles, openings dashed, the selected wall highlighted. The curator
/// edits it with the mouse; every change comes out as one PlanEdit (editRequested), never
/// applied here: the owner puts it on the undo stack and shows the resulting plan with setPlan.
///
/// - Select tool: a click on a wall selects it; dragging a handle moves that end and every end at
///   the same corner (with Alt: this end alone), snapped to corners and right angles
///   (core/modeling/snapping). Right click on a wall: split here, merge with the selected wall,
///   delete.
/// - Draw tool: press, drag and release draws a missing wall, its ends snapped the same way.
/// Edits that create walls (split, draw) carry id 0 for their new walls: the owner gives ids.
/// Sizes are in screen pixels, whatever the zoom.
class FloorPlanItem : public QGraphicsObject {
  Q_OBJECT
 public:
  enum class Tool { Select, DrawWall };

  FloorPlanItem();

  void setPlan(const modeling::FloorPlan& plan);
  const modeling::FloorPlan& plan() const { return plan_; }
  void setSelectedWall(int id);
  int selectedWall() const { return selected_; }
  void setTool(Tool tool);
  Tool tool() const { return tool_; }

  /// The wall nearest to a scene point within `radius` m; 0 if none.
  int wallAt(const QPointF& p, double radius) const;
  /// Screen tolerance of handles and walls, in pixels.
  static constexpr double kPickPixels = 8.0;
  /// Zoomed in at least this far, every corner and end shows a handle (else the selected wall's).
  static constexpr double kAllHandlesPixelsPerMetre = 25.0;

  QRectF boundingRect() const override;
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 signals:
  void wallSelected(int id);
  void editRequested(const cicerone::modeling::PlanEdit& edit);

 protected:
  void mousePressEvent(QGraphicsSceneMouseEvent* event) override;
  void mouseMoveEvent(QGraphicsSceneMouseEvent* event) override;
  void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;
  void contextMenuEvent(QGraphicsSceneContextMenuEvent* event) override;

 private:
  struct Handle {
    int wall = 0;
    modeling::WallEnd end = modeling::WallEnd::A;
  };
  /// Metres per screen pixel in the first view.
  double metresPerPixel() const;
  std::optional<Handle> handleAt(const QPointF& p, double radius) const;
  /// Where a dragged end lands (snapped), and the plan as it would be: for the preview.
  Eigen::Vector2d snappedEnd(const Handle& h, const Eigen::Vector2d& p) const;
  Eigen::Vector2d snappedDrawEnd(const Eigen::Vector2d& p) const;
  void updateBounds();

  modeling::FloorPlan plan_;
  QRectF bounds_;
  QRectF draw_area_;  ///< the view's area when the draw tool was chosen
  int selected_ = 0;
  Tool tool_ = Tool::Select;
  // The gesture in progress.
  std::optional<Handle> dragging_;
  bool drag_connected_ = true;
  bool drawing_ = false;
  Eigen::Vector2d gesture_from_ = Eigen::Vector2d::Zero();  ///< original end, or drawn start
  Eigen::Vector2d gesture_to_ = Eigen::Vector2d::Zero();    ///< snapped current point
  bool gesture_moved_ = false;
};

}  // namespace cicerone::widgets
