#include "widgets/map_canvas_items.h"

#include <QPainter>
#include <QStyleOptionGraphicsItem>
#include <limits>

namespace cicerone::widgets {

PointChunkItem::PointChunkItem(std::shared_ptr<const Chunk> points, QColor color) : color_(color) {
  setPoints(std::move(points));
}

void PointChunkItem::setPoints(std::shared_ptr<const Chunk> points) {
  prepareGeometryChange();
  points_ = std::move(points);
  cached_.clear();
  if (!points_ || points_->empty()) {
    bounds_ = {};
    return;
  }
  cached_.reserve(points_->size());
  float min_x = std::numeric_limits<float>::max(), min_y = min_x;
  float max_x = std::numeric_limits<float>::lowest(), max_y = max_x;
  for (const auto& p : *points_) {
    cached_.emplace_back(p.x(), p.y());
    min_x = std::min(min_x, p.x());
    min_y = std::min(min_y, p.y());
    max_x = std::max(max_x, p.x());
    max_y = std::max(max_y, p.y());
  }
  bounds_ = QRectF(min_x, min_y, max_x - min_x, max_y - min_y).adjusted(-0.05, -0.05, 0.05, 0.05);
  update();
}

void PointChunkItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
  QPen pen(color_);
  pen.setCosmetic(true);  // same size on screen at any zoom
  pen.setWidthF(2.0);
  painter->setPen(pen);
  // Antialiased wide points cost several times more and look no better at this size.
  painter->setRenderHint(QPainter::Antialiasing, false);
  painter->drawPoints(cached_.data(), int(cached_.size()));
}

void RobotItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
  painter->setRenderHint(QPainter::Antialiasing, true);
  QPen pen(QColor(30, 80, 200));
  pen.setCosmetic(true);
  pen.setWidthF(2.0);
  painter->setPen(pen);
  painter->setBrush(QColor(90, 150, 255, 160));
  painter->drawEllipse(QPointF(0, 0), 0.25, 0.25);
  painter->drawLine(QPointF(0, 0), QPointF(0.35, 0));
}

}  // namespace cicerone::widgets
