#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

// VTK stays in the .cpp (compile time): only a forward declaration here.
class vtkRenderer;
class vtkTransform;

namespace cicerone::modeling {
struct FloorPlan;
}
namespace cicerone::geometry {
class Pose2;
}
namespace cicerone::topology {
class HybridMap;
}

namespace cicerone::widgets {

/// The floor plan in the 3D view: each wall extruded into a vertical quad of its height (one
/// polydata, one cell per wall, so that a 200-wall plan is rebuilt in well under a millisecond),
/// the selected wall highlighted, optional floor and ceiling, the robot's optimised trajectory and
/// the guided session's nodes (U-nodes as pins, R-nodes as dots). Everything is given in the map
/// frame and shown in the world frame through setMapToWorld (the ground truth's frame).
class PlanModelLayer {
 public:
  explicit PlanModelLayer(vtkRenderer* renderer);
  ~PlanModelLayer();

  void setPlan(const modeling::FloorPlan& plan);
  void setSelectedWall(int id);
  void setWireframe(bool wireframe);
  bool isWireframe() const;
  void setFloorAndCeilingVisible(bool visible);
  bool isFloorAndCeilingVisible() const;
  void setPath(const std::vector<geometry::Pose2>& trajectory, const topology::HybridMap* nodes);
  void setMapToWorld(const geometry::Pose2& T_world_map);
  /// The map-to-world transform its actors use (for layers drawn with the plan).
  vtkTransform* mapToWorldTransform() const;

  /// The wall under a display point (VTK display coordinates: pixels, origin bottom left); 0 if
  /// none.
  int wallAt(double display_x, double display_y);
  /// The middle of a wall's quad, world frame.
  std::optional<Eigen::Vector3d> wallCentre(int id) const;
  /// Quads shown (one per wall).
  std::size_t quadCount() const;
  /// World-frame bounds of the plan (x0, x1, y0, y1, z0, z1); false if it has no wall.
  bool bounds(double out[6]) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cicerone::widgets
