#include "widgets/map_canvas.h"

#include <QDataStream>

#include <QGraphicsItemGroup>
#include <QGraphicsPathItem>
#include <QGraphicsScene>
#include <QMouseEvent>
#include <QPainterPath>
#include <QWheelEvent>
#include <cmath>
#include <utility>

#include "core/geometry/angle.h"
#include "widgets/floor_plan_item.h"
#include "widgets/map_canvas_items.h"
#include "widgets/topology_item.h"
#include "widgets/slam_map_layer.h"
#include "core/slam/slam_map_view.h"

namespace cicerone::widgets {

namespace {
constexpr double kDefaultPixelsPerMetre = 30.0;
}

MapCanvas::MapCanvas(QWidget* parent) : QGraphicsView(parent), scene_(new QGraphicsScene(this)) {
  setScene(scene_);
  // Few items, some moving or growing at 10 Hz: a BSP index would be rebuilt all the time.
  scene_->setItemIndexMethod(QGraphicsScene::NoIndex);
  // Unknown space is grey, as in map_server maps; free space is drawn white over it.
  setBackgroundBrush(QColor(205, 205, 200));
  // No antialiasing: stroking long antialiased paths (trajectories, constraints) costs the GUI
  // thread tens of milliseconds per frame on a software renderer.
  setRenderHint(QPainter::Antialiasing, false);
  setDragMode(QGraphicsView::ScrollHandDrag);
  setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
  setResizeAnchor(QGraphicsView::AnchorViewCenter);
  setViewportUpdateMode(QGraphicsView::SmartViewportUpdate);
  setMouseTracking(true);
  // The scene is in metres with y up, like the map frame: flip the view's y axis.
  setTransform(QTransform::fromScale(kDefaultPixelsPerMetre, -kDefaultPixelsPerMetre));
  scene_->setSceneRect(-500, -500, 1000, 1000);
  setToolTip(tr("Wheel: zoom about the cursor, drag: pan"));

  for (int layer = 0; layer < int(Layer::kCount); ++layer) {
    auto* group = new QGraphicsItemGroup;
    group->setZValue(10.0 * layer);
    group->setHandlesChildEvents(false);
    scene_->addItem(group);
    layers_.push_back(group);
  }
  QPen traj_pen(QColor(20, 120, 40));
  traj_pen.setCosmetic(true);
  traj_pen.setWidthF(2.0);
  trajectory_item_ = new QGraphicsPathItem;
  trajectory_item_->setPen(traj_pen);
  layerGroup(Layer::Trajectory)->addToGroup(trajectory_item_);

  // Thin and see-through: the mapped walls must show under the true ones.
  QPen gt_pen(QColor(40, 170, 90, 150));
  gt_pen.setCosmetic(true);
  gt_pen.setWidthF(1.5);
  ground_truth_item_ = new QGraphicsPathItem;
  ground_truth_item_->setPen(gt_pen);
  layerGroup(Layer::GroundTruth)->addToGroup(ground_truth_item_);
  // Wide and translucent, under the plan's walls: it marks the wall, it does not hide it.
  QPen missing_pen(QColor(255, 140, 0, 150), 9.0, Qt::SolidLine, Qt::FlatCap);
  missing_pen.setCosmetic(true);
  missing_texture_item_ = new QGraphicsPathItem;
  missing_texture_item_->setPen(missing_pen);
  missing_texture_item_->setToolTip(tr("No camera texture here yet: drive along this wall again"));
  layerGroup(Layer::MissingTexture)->addToGroup(missing_texture_item_);

  slam_layer_ = std::make_unique<SlamMapLayer>(SlamMapLayer::Groups{
      layerGroup(Layer::Occupancy), layerGroup(Layer::OccupancyWalls), layerGroup(Layer::SubmapOutlines),
      layerGroup(Layer::SlamTrajectory), layerGroup(Layer::LoopClosures)});

  floor_plan_item_ = new FloorPlanItem;
  layerGroup(Layer::FloorPlan)->addToGroup(floor_plan_item_);

  topology_item_ = new TopologyItem;
  layerGroup(Layer::Nodes)->addToGroup(topology_item_);

  robot_item_ = new RobotItem;
  robot_item_->setVisible(false);
  layerGroup(Layer::Robot)->addToGroup(robot_item_);
}

void MapCanvas::setRobotNodesVisible(bool visible) { topology_item_->setRobotNodesVisible(visible); }

MapCanvas::~MapCanvas() = default;

QGraphicsItemGroup* MapCanvas::layerGroup(Layer layer) const { return layers_[size_t(layer)]; }

void MapCanvas::setLayerVisible(Layer layer, bool visible) { layerGroup(layer)->setVisible(visible); }

bool MapCanvas::isLayerVisible(Layer layer) const { return layerGroup(layer)->isVisible(); }

std::size_t MapCanvas::submapsShown() const { return slam_layer_->submapsShown(); }

std::size_t MapCanvas::pointsShown() const {
  std::size_t n = tail_chunk_ ? tail_chunk_->count() : 0;
  for (const auto* c : full_chunks_) n += c->count();
  return n;
}

void MapCanvas::clearMap() {
  for (auto* c : full_chunks_) delete c;
  full_chunks_.clear();
  full_chunk_ids_.clear();
  delete tail_chunk_;
  tail_chunk_ = nullptr;
  trajectory_item_->setPath({});
  trajectory_poses_ = 0;
  slam_layer_->clear();
  topology_item_->setMap(nullptr);
  robot_item_->setVisible(false);
  fitted_once_ = false;
}

void MapCanvas::showSnapshot(const pipeline::Snapshot& snap) {
  const QColor point_color(200, 40, 30);
  // Points: full chunks never change, so each becomes an item once; the tail is replaced.
  const auto& chunks = snap.map_points.chunks;
  std::size_t i = 0;
  while (i < chunks.size() && i < full_chunk_ids_.size() && full_chunk_ids_[i] == chunks[i].get())
    ++i;
  if (i < full_chunk_ids_.size()) clearMap();  // a different map (new session): start over
  const std::size_t full_in_snapshot =
      snap.map_points.last_is_partial ? chunks.size() - 1 : chunks.size();
  // Hidden layers are not kept up to date on the GUI thread; they catch up when shown.
  const bool points_shown = isLayerVisible(Layer::Points);
  for (std::size_t k = full_chunk_ids_.size(); points_shown && k < chunks.size(); ++k) {
    const bool is_tail = (k + 1 == chunks.size()) && (k >= full_in_snapshot);
    if (is_tail) {
      if (!tail_chunk_) {
        tail_chunk_ = new PointChunkItem(chunks[k], point_color);
        layerGroup(Layer::Points)->addToGroup(tail_chunk_);
      } else {
        tail_chunk_->setPoints(chunks[k]);
      }
    } else {
      auto* item = new PointChunkItem(chunks[k], point_color);
      // A full chunk never changes: draw it once into a pixmap, again only when zoomed.
      item->setCacheMode(QGraphicsItem::DeviceCoordinateCache);
      layerGroup(Layer::Points)->addToGroup(item);
      full_chunks_.push_back(item);
      full_chunk_ids_.push_back(chunks[k].get());
    }
  }
  if (tail_chunk_ && full_chunk_ids_.size() == chunks.size()) tail_chunk_->setPoints(nullptr);

  // Trajectory: rebuilt only when it grew, and only while it is shown.
  const std::size_t n = snap.trajectory.size();
  if (n != trajectory_poses_ && isLayerVisible(Layer::Trajectory)) {
    QPainterPath path;
    bool first = true;
    snap.trajectory.forEach([&](const geometry::Pose2& p) {
      if (first) {
        path.moveTo(p.x(), p.y());
        first = false;
      } else {
        path.lineTo(p.x(), p.y());
      }
    });
    trajectory_item_->setPath(path);
    trajectory_poses_ = n;
  }

  if (snap.slam) slam_layer_->show(*snap.slam);
  topology_item_->setMap(snap.topology);
  // With SLAM the robot is where SLAM puts it in the map; without, where odometry does.
  const auto& pose = snap.slam && snap.slam->has_pose ? snap.slam->current_pose : snap.odometry_pose;
  robot_item_->setVisible(snap.odometry.has_value() || n > 0);
  robot_item_->setPos(pose.x(), pose.y());
  robot_item_->setRotation(geometry::radToDeg(pose.theta()));
  if (follow_robot_) centerOn(robot_item_);
  // Refit only when the map outgrows the view: every zoom change redraws all cached items.
  if (auto_fit_ && (!fitted_once_ || updates_shown_ % 10 == 0) && !visibleLayersFitInView()) {
    fitAll();
    fitted_once_ = true;
  }
  ++updates_shown_;
}

void MapCanvas::setGroundTruthWalls(const std::vector<geometry::Segment2>& walls) {
  QPainterPath path;
  for (const auto& w : walls) {
    path.moveTo(w.a.x(), w.a.y());
    path.lineTo(w.b.x(), w.b.y());
  }
  ground_truth_item_->setPath(path);
}

void MapCanvas::setMissingTexture(const std::vector<geometry::Segment2>& stretches) {
  QPainterPath path;
  for (const auto& w : stretches) {
    path.moveTo(w.a.x(), w.a.y());
    path.lineTo(w.b.x(), w.b.y());
  }
  missing_texture_item_->setPath(path);
  missing_texture_count_ = stretches.size();
}

QRectF MapCanvas::visibleLayersBounds() const {
  // Layer groups report their children's bounds; hidden layers do not count.
  QRectF r;
  for (auto* layer : layers_)
    if (layer->isVisible()) r |= layer->childrenBoundingRect();
  return r;
}

bool MapCanvas::visibleLayersFitInView() const {
  const QRectF r = visibleLayersBounds();
  if (r.isEmpty()) return true;
  const QRectF shown = mapToScene(viewport()->rect()).boundingRect();
  // Also refit when the map fills less than a third of the view (a new, smaller map).
  return shown.contains(r) && r.width() * r.height() > shown.width() * shown.height() / 9.0;
}

void MapCanvas::fitAll() {
  const QRectF r = visibleLayersBounds();
  if (r.isEmpty()) return;
  // A margin of 15 % on each side, so that a growing map is not refitted at every update.
  const double margin = 0.15 * std::max(r.width(), r.height()) + 1.0;
  fitInView(r.adjusted(-margin, -margin, margin, margin), Qt::KeepAspectRatio);
}

double MapCanvas::metresPerPixel() const {
  const double s = std::hypot(transform().m11(), transform().m12());
  return s > 0 ? 1.0 / s : 0.0;
}

void MapCanvas::resizeEvent(QResizeEvent* event) {
  QGraphicsView::resizeEvent(event);
  if (auto_fit_) fitAll();
}

void MapCanvas::mousePressEvent(QMouseEvent* event) {
  auto_fit_ = false;
  press_pos_ = event->pos();
  // A press on a node (without Shift, which drops a new one) holds it: a drag moves the node,
  // not the view.
  if (event->button() == Qt::LeftButton && !(event->modifiers() & Qt::ShiftModifier)) {
    // 12 px around the click, in metres at this zoom.
    dragging_node_ = topology_item_->nodeAt(mapToScene(event->pos()), 12.0 * metresPerPixel());
    if (dragging_node_) {
      event->accept();
      return;
    }
  }
  QGraphicsView::mousePressEvent(event);
}

void MapCanvas::mouseReleaseEvent(QMouseEvent* event) {
  const QPointF p = mapToScene(event->pos());
  const bool moved = (event->pos() - press_pos_).manhattanLength() > 4;
  if (dragging_node_ && event->button() == Qt::LeftButton) {
    const int node = std::exchange(dragging_node_, 0);
    topology_item_->setDragPreview(0);
    if (moved) emit nodeDragged(node, p.x(), p.y());
    else emit mapClicked(p.x(), p.y(), node);
    return;
  }
  QGraphicsView::mouseReleaseEvent(event);
  if (event->button() != Qt::LeftButton || moved) return;
  const int node = topology_item_->nodeAt(p, 12.0 * metresPerPixel());
  emit mapClicked(p.x(), p.y(), node);
}

void MapCanvas::wheelEvent(QWheelEvent* event) {
  auto_fit_ = false;
  const double factor = std::pow(1.0015, event->angleDelta().y());
  const double ppm = 1.0 / metresPerPixel();
  if ((ppm * factor > 2000.0 && factor > 1.0) || (ppm * factor < 0.5 && factor < 1.0)) return;
  scale(factor, factor);  // about the cursor: AnchorUnderMouse
  event->accept();
}

void MapCanvas::mouseMoveEvent(QMouseEvent* event) {
  const QPointF p = mapToScene(event->pos());
  emit cursorMoved(p.x(), p.y());
  if (dragging_node_) {
    if ((event->pos() - press_pos_).manhattanLength() > 4) topology_item_->setDragPreview(dragging_node_, p);
    return;
  }
  QGraphicsView::mouseMoveEvent(event);
}

void MapCanvas::drawForeground(QPainter* painter, const QRectF&) {
  // Scale bar in viewport pixels, bottom left: 1, 2 or 5 times a power of ten metres.
  painter->save();
  painter->resetTransform();
  const double mpp = metresPerPixel();
  const double target_m = 120.0 * mpp;
  const double pow10 = std::pow(10.0, std::floor(std::log10(target_m)));
  double bar_m = pow10;
  for (double m : {1.0, 2.0, 5.0})
    if (pow10 * m <= target_m) bar_m = pow10 * m;
  const double bar_px = bar_m / mpp;
  const QPointF a(16, viewport()->height() - 18);
  const QPointF b(a.x() + bar_px, a.y());
  painter->setRenderHint(QPainter::Antialiasing, false);
  painter->fillRect(QRectF(a.x() - 6, a.y() - 22, bar_px + 12, 30), QColor(255, 255, 255, 200));
  painter->setPen(QPen(Qt::black, 2));
  painter->drawLine(a, b);
  painter->drawLine(a, a - QPointF(0, 6));
  painter->drawLine(b, b - QPointF(0, 6));
  const QString label = bar_m >= 1.0 ? QStringLiteral("%1 m").arg(bar_m)
                                     : QStringLiteral("%1 cm").arg(bar_m * 100.0);
  painter->drawText(QRectF(a.x(), a.y() - 22, bar_px, 16), Qt::AlignCenter, label);
  painter->restore();
}

}  // namespace cicerone::widgets

namespace cicerone::widgets {

QByteArray MapCanvas::viewState() const {
  QByteArray bytes;
  QDataStream out(&bytes, QIODevice::WriteOnly);
  out << quint8(1) << transform() << mapToScene(viewport()->rect().center());
  return bytes;
}

bool MapCanvas::restoreViewState(const QByteArray& state) {
  QDataStream in(state);
  quint8 version = 0;
  QTransform t;
  QPointF centre;
  in >> version >> t >> centre;
  if (in.status() != QDataStream::Ok || version != 1 || !t.isInvertible()) return false;
  setTransform(t);
  centerOn(centre);
  return true;
}

}  // namespace cicerone::widgets
