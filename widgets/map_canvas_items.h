#pragma once

#include <Eigen/Core>
#include <QGraphicsItem>
#include <memory>
#include <vector>

namespace cicerone::widgets {

/// A block of map points, drawn as dots of a fixed size on screen whatever the zoom.
class PointChunkItem : public QGraphicsItem {
 public:
  using Chunk = std::vector<Eigen::Vector2f>;
  explicit PointChunkItem(std::shared_ptr<const Chunk> points, QColor color);

  void setPoints(std::shared_ptr<const Chunk> points);
  const void* id() const { return points_.get(); }
  std::size_t count() const { return points_ ? points_->size() : 0; }

  QRectF boundingRect() const override { return bounds_; }
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

 private:
  std::shared_ptr<const Chunk> points_;
  std::vector<QPointF> cached_;
  QRectF bounds_;
  QColor color_;
};

/// The robot: a disc with its heading, of its real size (metres).
class RobotItem : public QGraphicsItem {
 public:
  QRectF boundingRect() const override { return {-0.35, -0.35, 0.7, 0.7}; }
  void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
};

}  // namespace cicerone::widgets
