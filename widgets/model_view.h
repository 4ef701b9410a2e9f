#pragma once

#include <QWidget>
#include <memory>

// Forward declarations keep moc fast: this header must not include VTK (or Eigen-heavy core).
namespace cicerone::sim {
struct World;
}
namespace cicerone::geometry {
class Pose2;
}

namespace cicerone::widgets {

class VtkWidget;

/// The 3D view of the site: the simulator's ground truth (textured walls, floor, obstacles) as a
/// layer that can be hidden, and the robot's current pose. Renders only when something changes
/// or the user interacts (left drag: orbit, middle: pan, right drag or wheel: zoom).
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

  /// Wall texture resolution used by the next setGroundTruthWorld() (default 64 px/m).
  void setTexturePixelsPerMetre(double pixels_per_metre);

  int framesRendered() const;
  VtkWidget* vtkWidget() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cicerone::widgets
