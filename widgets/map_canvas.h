#pragma once

#include <QByteArray>
#include <QGraphicsView>
#include <memory>
#include <vector>

#include "core/geometry/pose2.h"
#include "core/geometry/segment.h"
#include "core/pipeline/snapshot.h"

class QGraphicsPathItem;
class QGraphicsItemGroup;

namespace cicerone::widgets {

class PointChunkItem;
class RobotItem;
class SlamMapLayer;
class FloorPlanItem;
class TopologyItem;

/// The map: a scene in metres (y up) with one layer per kind of content, zoom about the
/// cursor, pan, and a scale bar. Today it shows the odometry trajectory and the scan points
/// accumulated in the odometry frame; SLAM maps, nodes and walls join as further layers.
class MapCanvas : public QGraphicsView {
  Q_OBJECT
 public:
  /// Drawing order is the order here, bottom first.
  enum class Layer {
    Occupancy,       ///< SLAM submaps: free space
    OccupancyWalls,  ///< SLAM submaps: occupied cells
    SubmapOutlines,
    GroundTruth,     ///< walls known to be true (simulator)
    Points,          ///< scan points accumulated with odometry
    Trajectory,      ///< odometry trajectory
    SlamTrajectory,  ///< optimised trajectory
    LoopClosures,
    MissingTexture,  ///< stretches of wall the camera has not textured yet: drive there again
    FloorPlan,       ///< the vector floor plan, editable
    Nodes,           ///< the guided session's U-nodes and edges
    Robot,
    kCount
  };

  explicit MapCanvas(QWidget* parent = nullptr);
  ~MapCanvas() override;

  /// Shows what a snapshot holds; cheap when called at 10 Hz (only new chunks are added).
  void showSnapshot(const pipeline::Snapshot& snapshot);
  /// Walls known to be true (simulator), in the frame the map is drawn in.
  void setGroundTruthWalls(const std::vector<geometry::Segment2>& walls);
  /// Stretches of wall (map frame) that have no camera texture yet; drawn as a wide orange band
  /// along them, so that the curator sees where to drive the robot again.
  void setMissingTexture(const std::vector<geometry::Segment2>& stretches);
  std::size_t missingTextureStretches() const { return missing_texture_count_; }
  void setLayerVisible(Layer layer, bool visible);
  bool isLayerVisible(Layer layer) const;
  void clearMap();
  /// Zooms so that everything drawn fits.
  void fitAll();
  /// Where the curator was looking (zoom and centre), to be kept in the session.
  QByteArray viewState() const;
  /// Puts the view back; false (and nothing changed) for bytes it did not write.
  bool restoreViewState(const QByteArray& state);
  void setFollowRobot(bool follow) { follow_robot_ = follow; }
  /// R-nodes are the robot's own; the curator sees them only when she asks.
  void setRobotNodesVisible(bool visible);
  TopologyItem* topologyItem() const { return topology_item_; }
  FloorPlanItem* floorPlanItem() const { return floor_plan_item_; }

  int updatesShown() const { return updates_shown_; }
  std::size_t pointsShown() const;
  std::size_t trajectoryPosesShown() const { return trajectory_poses_; }
  std::size_t submapsShown() const;
  /// Metres per pixel at the current zoom.
  double metresPerPixel() const;

 protected:
  void wheelEvent(QWheelEvent* event) override;
  void drawForeground(QPainter* painter, const QRectF& rect) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 signals:
  void cursorMoved(double x, double y);
  /// A click (not a drag) on the map, in map coordinates, and the node under it (0: none).
  void mapClicked(double x, double y, int node_id);
  /// The curator dragged a node and let it go here (map coordinates).
  void nodeDragged(int node_id, double x, double y);

 private:
  QGraphicsItemGroup* layerGroup(Layer layer) const;
  QRectF visibleLayersBounds() const;
  bool visibleLayersFitInView() const;

  QGraphicsScene* scene_;
  std::vector<QGraphicsItemGroup*> layers_;
  std::vector<PointChunkItem*> full_chunks_;
  std::vector<const void*> full_chunk_ids_;
  PointChunkItem* tail_chunk_ = nullptr;
  QGraphicsPathItem* trajectory_item_ = nullptr;
  QGraphicsPathItem* ground_truth_item_ = nullptr;
  QGraphicsPathItem* missing_texture_item_ = nullptr;
  std::size_t missing_texture_count_ = 0;
  RobotItem* robot_item_ = nullptr;
  TopologyItem* topology_item_ = nullptr;
  FloorPlanItem* floor_plan_item_ = nullptr;
  QPoint press_pos_;
  int dragging_node_ = 0;  ///< a node held by the mouse (the view does not pan meanwhile)
  std::unique_ptr<SlamMapLayer> slam_layer_;
  std::size_t trajectory_poses_ = 0;
  int updates_shown_ = 0;
  bool follow_robot_ = false;
  bool fitted_once_ = false;
  /// Until the curator zooms or pans, the view keeps everything in sight.
  bool auto_fit_ = true;
};

}  // namespace cicerone::widgets
