#include "widgets/topology_item.h"

#include <QPainter>
#include <cmath>

#include "core/topology/hybrid_map.h"

namespace cicerone::widgets {

namespace {
constexpr double kLabelMargin = 3.0;  // m around the nodes for labels drawn in pixels
const QColor kUserColour(200, 30, 120);
const QColor kRobotColour(60, 90, 200);
}  // namespace

void TopologyItem::setMap(std::shared_ptr<const topology::HybridMap> map) {
  if (map == map_) return;
  prepareGeometryChange();
  map_ = std::move(map);
  bounds_ = {};
  if (map_)
    for (const auto& n : map_->nodes()) bounds_ |= QRectF(n.pose.x(), n.pose.y(), 0.001, 0.001);
  if (!bounds_.isNull()) bounds_.adjust(-kLabelMargin, -kLabelMargin, kLabelMargin, kLabelMargin);
  update();
}

void TopologyItem::setRobotNodesVisible(bool visible) {
  robot_nodes_visible_ = visible;
  update();
}

void TopologyItem::setSelectedNode(int id) {
  selected_ = id;
  update();
}

void TopologyItem::setDragPreview(int id, const QPointF& scene_point) {
  prepareGeometryChange();
  dragged_ = id;
  dragged_to_ = scene_point;
  if (id) bounds_ |= QRectF(scene_point, QSizeF(0.001, 0.001)).adjusted(-kLabelMargin, -kLabelMargin, kLabelMargin, kLabelMargin);
  update();
}

int TopologyItem::nodeAt(const QPointF& p, double radius) const {
  if (!map_) return 0;
  int best = 0;
  double best_d = radius;
  bool best_is_user = false;
  for (const auto& n : map_->nodes()) {
    const bool user = n.type == topology::NodeType::User;
    if (!user && !robot_nodes_visible_) continue;
    const double d = std::hypot(n.pose.x() - p.x(), n.pose.y() - p.y());
    if (d > radius || (best_is_user && !user)) continue;  // a U-node wins over any R-node
    if ((user && !best_is_user) || d < best_d) {
      best = n.id;
      best_d = d;
      best_is_user = user;
    }
  }
  return best;
}

QRectF TopologyItem::boundingRect() const { return bounds_; }

void TopologyItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
  if (!map_) return;
  // Draw in device pixels: pins and labels keep their size at every zoom.
  const QTransform to_device = painter->worldTransform();
  painter->save();
  painter->resetTransform();
  painter->setRenderHint(QPainter::Antialiasing, true);
  auto at = [&](const topology::Node& n) {
    return to_device.map(n.id == dragged_ ? dragged_to_ : QPointF(n.pose.x(), n.pose.y()));
  };

  for (const auto& e : map_->edges()) {
    const auto* a = map_->find(e.from);
    const auto* b = map_->find(e.to);
    if (!a || !b) continue;
    const bool shown = robot_nodes_visible_ || (a->type == topology::NodeType::User &&
                                                b->type == topology::NodeType::User);
    // Without the R-nodes, the chain between U-nodes is still drawn through them, faintly.
    painter->setPen(QPen(e.added_by_curator ? QColor(200, 30, 120, 200) : QColor(90, 90, 110, shown ? 200 : 110),
                         e.added_by_curator ? 2.0 : 1.5, e.added_by_curator ? Qt::DashLine : Qt::SolidLine));
    painter->drawLine(at(*a), at(*b));
  }
  for (const auto& n : map_->nodes()) {
    const QPointF p = at(n);
    const bool selected = n.id == selected_;
    if (n.type == topology::NodeType::Robot) {
      if (!robot_nodes_visible_) continue;
      painter->setPen(selected ? QPen(Qt::yellow, 2) : Qt::NoPen);
      painter->setBrush(kRobotColour);
      painter->drawEllipse(p, 3.5, 3.5);
      continue;
    }
    // A pin: a head above the point it marks, and a stem down to it.
    const QPointF head = p + QPointF(0, -14);
    painter->setPen(QPen(selected ? Qt::yellow : Qt::white, selected ? 3 : 1.5));
    painter->drawLine(p, head);
    painter->setBrush(kUserColour);
    painter->drawEllipse(head, 6.5, 6.5);
    QFont font = painter->font();
    font.setPointSizeF(8.5);
    font.setBold(true);
    painter->setFont(font);
    const QString text = QString::fromStdString(n.label.empty() ? "#" + std::to_string(n.id) : n.label);
    const QRectF box = painter->fontMetrics().boundingRect(text).adjusted(-3, -1, 3, 1);
    const QRectF placed = box.translated(head + QPointF(10, 4) - box.bottomLeft());
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 210));
    painter->drawRoundedRect(placed, 3, 3);
    painter->setPen(kUserColour.darker(130));
    painter->drawText(placed, Qt::AlignCenter, text);
  }
  painter->restore();
}

}  // namespace cicerone::widgets
