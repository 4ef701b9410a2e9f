#pragma once

#include <QPoint>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

// Forward declarations keep moc fast: this header must not include VTK (or Eigen-heavy core).
namespace cicerone::sim {
struct World;
}
namespace cicerone::geometry {
class Pose2;
}
namespace cicerone::modeling {
struct FloorPlan;
}
namespace cicerone::topology {
class HybridMap;
}

namespace cicerone::widgets {

class VtkWidget;
struct WallFaceImage;

/// The 3D view of the site: the floor plan's walls extruded to their heights (wireframe or
/// solid, optional floor and ceiling), the optimised trajectory and the session's nodes, the
/// simulator's ground truth (textured walls, floor, obstacles) as a layer that can be hidden or
/// overlaid for comparison, and the robot's current pose. A click on a wall picks it
/// (wallPicked). A small toolbar switches the styles and the standard views. Renders only when
/// something changes or the user interacts (left drag: orbit, middle: pan, right drag or wheel:
/// zoom).
class ModelView : public QWidget {
  Q_OBJECT

 public:
  explicit ModelView(QWidget* parent = nullptr);
  ~ModelView() override;

  /// Replaces the ground-truth layer with the walls, floor and obstacles of `world`.
  void setGroundTruthWorld(const sim::World& world);
  void setGroundTruthVisible(bool visible);
  bool isGroundTruthVisible() const;

  /// Shows the robot marker at `pose` (map frame). The marker is hidden until the first call.
  void setRobotPose(const geometry::Pose2& pose);
  void setRobotVisible(bool visible);

  /// Looks at the whole site from above and to the south.
  void resetCamera();
  /// Standard views: straight down (parallel projection, north up), and resetCamera's perspective.
  void viewFromTop();
  void viewInPerspective();

  /// The floor plan (map frame), shown through setMapToWorld; its 3D is rebuilt at every call.
  void setFloorPlan(const modeling::FloorPlan& plan);
  void setSelectedWall(int id);
  /// The camera textures of the plan's wall faces (see TexturedWallsLayer); drawn over the
  /// plan's walls, on the plan last given to setFloorPlan and on every later one.
  void setWallTextures(const std::vector<WallFaceImage>& faces);
  void setWallTexturesVisible(bool visible);
  std::size_t texturedFaces() const;
  void setPlanWireframe(bool wireframe);
  bool isPlanWireframe() const;
  void setFloorAndCeilingVisible(bool visible);
  /// The optimised trajectory and the nodes (map frame).
  void setPath(const std::vector<geometry::Pose2>& trajectory,
               std::shared_ptr<const topology::HybridMap> nodes);
  /// Where the map frame lies in the world frame of the ground truth (identity without one).
  void setMapToWorld(const geometry::Pose2& T_world_map);
  /// Number of wall quads shown.
  std::size_t planQuads() const;
  /// The wall under a point of this widget; 0 if none.
  int wallAt(const QPoint& widget_point);
  /// Where the middle of a wall appears in this widget (for tests and tooltips).
  std::optional<QPoint> wallOnScreen(int id) const;

  /// Wall texture resolution used by the next setGroundTruthWorld() (default 64 px/m).
  void setTexturePixelsPerMetre(double pixels_per_metre);

  int framesRendered() const;
  VtkWidget* vtkWidget() const;

 signals:
  /// The curator clicked a wall in 3D (not a drag).
  void wallPicked(int id);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cicerone::widgets
