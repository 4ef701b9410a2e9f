#include "widgets/slam_map_layer.h"

#include <QImage>
#include <QPainterPath>
#include <QPen>
#include <QPixmap>
#include <cmath>

#include "core/slam/map_compositor.h"
#include "core/slam/slam_map_view.h"

namespace cicerone::widgets {
namespace {

QPen cosmeticPen(QColor color, double width) {
  QPen pen(color);
  pen.setCosmetic(true);
  pen.setWidthF(width);
  return pen;
}

/// Item coordinates are pixels (x right, y = grid rows upward); this maps them to the map.
QTransform gridToMap(const slam::SubmapImage& image) {
  const auto& T = image.T_map_grid;
  const double c = std::cos(T.theta()) * image.resolution;
  const double s = std::sin(T.theta()) * image.resolution;
  return QTransform(c, s, -s, c, T.x(), T.y());
}

/// Two see-through images of one submap: its free space (white) and its walls (dark), so that
/// the walls of every submap can be drawn above the free space of all of them.
std::pair<QPixmap, QPixmap> toPixmaps(const std::vector<std::uint8_t>& pixels, int width,
                                      int height) {
  QImage indexed(pixels.data(), width, height, width, QImage::Format_Indexed8);
  QList<QRgb> free_table(256, qRgba(0, 0, 0, 0)), wall_table(256, qRgba(0, 0, 0, 0));
  for (int v = 0; v < 255; ++v) {
    // v: 0 = surely occupied ... 254 = surely free (the map_server convention).
    if (v >= 128) free_table[v] = qRgba(255, 255, 255, 2 * (v - 127));
    else wall_table[v] = qRgba(20, 20, 30, 255 - 2 * v);
  }
  indexed.setColorTable(free_table);
  QPixmap free_space = QPixmap::fromImage(indexed.convertToFormat(QImage::Format_ARGB32_Premultiplied));
  indexed.setColorTable(wall_table);
  QPixmap walls = QPixmap::fromImage(indexed.convertToFormat(QImage::Format_ARGB32_Premultiplied));
  return {free_space, walls};
}

QGraphicsPixmapItem* newImageItem(QGraphicsItemGroup* group) {
  auto* item = new QGraphicsPixmapItem;
  item->setTransformationMode(Qt::FastTransformation);  // cells stay crisp
  // Drawn once into a device pixmap; again only when zoomed or moved by the pose graph.
  item->setCacheMode(QGraphicsItem::DeviceCoordinateCache);
  group->addToGroup(item);
  return item;
}

}  // namespace

SlamMapLayer::SlamMapLayer(Groups groups) : groups_(groups) {
  composite_free_ = newImageItem(groups_.free_space);
  composite_walls_ = newImageItem(groups_.walls);
  trajectory_ = new QGraphicsPathItem;
  trajectory_->setPen(cosmeticPen(QColor(20, 90, 220), 2.0));
  groups_.trajectory->addToGroup(trajectory_);
  closures_ = new QGraphicsPathItem;
  closures_->setPen(cosmeticPen(QColor(240, 150, 0, 70), 1.0));
  groups_.loop_closures->addToGroup(closures_);
}

SlamMapLayer::~SlamMapLayer() = default;  // the scene owns the items

void SlamMapLayer::clear() {
  for (auto& [id, items] : items_) {
    delete items.free_space;
    delete items.walls;
    delete items.outline;
  }
  items_.clear();
  composite_free_->setPixmap({});
  composite_walls_->setPixmap({});
  composite_id_ = nullptr;
  trajectory_->setPath({});
  closures_->setPath({});
  loop_closures_shown_ = 0;
}

void SlamMapLayer::show(const slam::SlamMapView& view) {
  if (view.composite && view.composite.get() != composite_id_ && view.composite->width > 0) {
    const auto& c = *view.composite;
    auto [free_space, walls] = toPixmaps(*c.pixels, c.width, c.height);
    composite_free_->setPixmap(free_space);
    composite_walls_->setPixmap(walls);
    const QTransform t(c.resolution, 0, 0, c.resolution, c.origin.x(), c.origin.y());
    composite_free_->setTransform(t);
    composite_walls_->setTransform(t);
    composite_id_ = view.composite.get();
  }
  for (const auto& image : view.submaps) {
    if (image.width <= 0 || image.height <= 0) continue;
    SubmapItems& items = items_[image.id];
    if (!items.walls) {
      items.free_space = newImageItem(groups_.free_space);
      items.walls = newImageItem(groups_.walls);
      items.outline = new QGraphicsPathItem;
      groups_.outlines->addToGroup(items.outline);
    }
    // In the composite now: only its outline stays.
    items.free_space->setVisible(image.pixels != nullptr);
    items.walls->setVisible(image.pixels != nullptr);
    if (image.pixels && items.pixels != image.pixels.get()) {
      auto [free_space, walls] = toPixmaps(*image.pixels, image.width, image.height);
      items.free_space->setPixmap(free_space);
      items.walls->setPixmap(walls);
      items.pixels = image.pixels.get();
      QPainterPath box;
      box.addRect(0, 0, image.width, image.height);
      items.outline->setPath(box);
      items.outline->setPen(cosmeticPen(image.finished ? QColor(120, 120, 200, 50)
                                                       : QColor(40, 160, 60, 220), 1.0));
    }
    const QTransform t = gridToMap(image);
    if (items.walls->transform() != t) {  // unchanged unless the pose graph moved the submap
      items.free_space->setTransform(t);
      items.walls->setTransform(t);
      items.outline->setTransform(t);
    }
  }
  QPainterPath path;
  for (std::size_t i = 0; i < view.trajectory.size(); ++i) {
    const auto& p = view.trajectory[i];
    if (i == 0) path.moveTo(p.x(), p.y());
    else path.lineTo(p.x(), p.y());
  }
  if (view.has_pose && !view.trajectory.empty())
    path.lineTo(view.current_pose.x(), view.current_pose.y());
  trajectory_->setPath(path);
  if (view.loop_closures.size() != loop_closures_shown_) {
    QPainterPath lines;
    for (const auto& [a, b] : view.loop_closures) {
      lines.moveTo(a.x(), a.y());
      lines.lineTo(b.x(), b.y());
    }
    closures_->setPath(lines);
    loop_closures_shown_ = view.loop_closures.size();
  }
}

}  // namespace cicerone::widgets
