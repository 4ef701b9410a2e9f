#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/geometry/polygon.h"
#include "core/geometry/pose2.h"
#include "core/geometry/segment.h"

namespace cicerone::sim {

/// A wall: a polyline extruded to `height`, covered with a named texture (see texture.h).
struct Wall {
  std::string id;
  std::vector<Eigen::Vector2d> polyline;  ///< map frame, metres
  double height = 3.0;
  std::string texture = "plaster";
  double thickness = 0.1;  ///< for display only; the lidar sees the polyline itself
};

/// A framed picture hung on one segment of a wall.
struct Painting {
  std::string wall_id;
  int segment = 0;         ///< index of the polyline segment it hangs on
  double offset = 0.0;     ///< distance of its left edge from the segment start (m)
  double width = 1.0;
  double height = 0.8;
  double bottom = 1.0;     ///< height of its lower edge above the floor
  std::string style = "landscape";  ///< procedural style, see texture.h
  unsigned seed = 0;
  std::string title;
};

/// Something on the floor. The lidar and the robot see its footprint at leg height:
/// circles and polygons in the map frame, computed from kind, pose and size.
struct Obstacle {
  enum class Kind { Pillar, Pedestal, Chair, Table, Easel, Box };
  Kind kind = Kind::Box;
  std::string id;
  geometry::Pose2 pose;      ///< centre and orientation in the map frame
  Eigen::Vector2d size{0.5, 0.5};  ///< footprint extent (m); pillar: diameter in size.x()
  double height = 1.0;
  std::string texture = "stone";
};

/// The collision/perception footprint of the world at lidar height.
struct Circle {
  Eigen::Vector2d center;
  double radius;
  double height;
};

/// What a scripted curator says to the laptop at a waypoint of her tour (the guided session's
/// commands). The simulator only carries them; the runner turns them into engine commands.
struct CuratorCommand {
  /// TurnRobot: she holds the drive pad's turn (teleoperation on the spot), said every step
  /// while she holds it; the simulator's curator does so only to bring a robot that faces away
  /// from her, where she cannot walk round it, to face her.
  enum class Kind { Follow, NodeHere, NodeThere, Quit, TurnRobot };
  Kind kind = Kind::NodeHere;
  std::string label;
  std::string category = "other";  ///< a topology node category name (checked by the runner)
  std::string notes;
  double delay = 1.5;  ///< seconds after her arrival (the robot has come to a stop)
  double turn_rate = 0.0;  ///< TurnRobot: rad/s asked of the drive pad (+ left)
};

/// A point on a scripted walk.
struct Waypoint {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double speed = 1.0;  ///< walking speed towards this waypoint (m/s)
  double pause = 0.0;  ///< seconds to stand here on arrival (e.g. in front of a painting)
  std::vector<CuratorCommand> commands;  ///< said on arrival (tours only)
};

/// A scripted walk of the curator (a tour) or of another visitor.
struct Walk {
  std::string name;
  std::vector<Waypoint> waypoints;
  bool loop = false;
  double start_delay = 0.0;  ///< seconds before the walker appears/starts
};

struct World {
  std::string name;
  std::string description;
  std::vector<Wall> walls;
  std::vector<Painting> paintings;
  std::vector<Obstacle> obstacles;
  std::vector<Walk> tours;     ///< the curator's tours; the first is the default
  std::vector<Walk> visitors;  ///< other people walking through
  geometry::Pose2 robot_start;
  Eigen::Vector2d curator_start = Eigen::Vector2d::Zero();

  /// Axis-aligned bounds of all walls: min and max corners.
  std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds() const;
  /// Every wall's polyline as segments, in file order (the true walls, for evaluations).
  std::vector<geometry::Segment2> wallSegments() const;
  /// Finds a tour by name; empty name = the first tour. Returns nullptr when absent.
  const Walk* findTour(const std::string& name) const;
};

/// Reads a world file (JSON, format in docs/world-format.md). Errors name the file and the item.
Result<World> loadWorld(const std::string& path);
Result<World> parseWorld(const std::string& json_text, const std::string& origin_name);

}  // namespace cicerone::sim
