#pragma once

#include <QGraphicsItem>
#include <memory>

namespace cicerone::topology {
class HybridMap;
}

namespace cicerone::widgets {

/// The guided session's nodes over the map: U-nodes as labelled pins, R-nodes as small dots
/// (shown only when asked for), edges as lines. Sizes are in screen pixels, whatever the zoom.
class TopologyItem : public QGraphicsItem {
 public:
  void setMap(std::shared_ptr<const topology::HybridMap> map);
  const topology::HybridMap* map() const { return map_.get(); }
  void setRobotNodesVisible(bool visible);
  bool robotNodesVisible() const { return robot_nodes_visible_; }
  /// The node nearest to a scene point within `radius` m (U-nodes first); 0 if none.
  int nodeAt(const QPointF& scene_point, double radius) const;
  void setSelectedNode(int id);
  int selectedNode() const { return selected_; }
  /// While the curator drags a node: drawn at `scene_point` (its edges follow); id 0 ends it.
  void setDragPreview(int id, const QPointF& scene_point = {});

  QRectF boundingRect() const override;
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 private:
  std::shared_ptr<const topology::HybridMap> map_;
  QRectF bounds_;
  bool robot_nodes_visible_ = false;
  int selected_ = 0;
  int dragged_ = 0;
  QPointF dragged_to_;
};

}  // namespace cicerone::widgets
