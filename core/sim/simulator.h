#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/sensors/message.h"
#include "core/sensors/velocity_command.h"
#include "core/sim/world.h"

namespace cicerone::sim {

/// A 2D scanning range finder.
struct LidarModel {
  std::string name = "SICK LMS 200";
  double fov = 3.14159265358979323846;      ///< radians, centred on the laser x axis
  double angular_step = 0.00872664625997;   ///< radians (0.5 deg)
  double max_range = 80.0;                  ///< m
  double min_range = 0.05;
  double range_noise_sigma = 0.01;          ///< m, Gaussian
  double dropout_probability = 0.002;       ///< beam returns nothing (max range)
  double rate_hz = 10.0;
  double mount_height = 0.3;                ///< m above the floor
  geometry::Pose2 T_base_laser{0.15, 0.0, 0.0};

  static LidarModel sickLms200(double max_range = 80.0);  ///< 180 deg, 0.5 deg, 361 beams
  static LidarModel hokuyoUrg04lx();                      ///< 240 deg, 360/1024 deg, 5.6 m
  int beamCount() const;
};

/// A ring of ultrasonic range finders, as on a Pioneer 3: eight facing forwards and sideways,
/// eight backwards. Each reports the nearest echo within its beam. The rear ones are the only
/// eyes the robot has behind it.
struct SonarModel {
  bool enabled = true;
  std::vector<geometry::Pose2> T_base_sonar = pioneerRing();
  double half_beam = 0.26;         ///< rad: the nearest echo within about +-15 deg is heard
  int rays = 7;                    ///< rays cast across the beam
  double max_range = 5.0;          ///< m; nothing nearer: no echo (+inf)
  double range_noise_sigma = 0.02; ///< m, Gaussian
  double rate_hz = 10.0;           ///< the whole ring (a real ring fires in turn, ~25 Hz each)
  double mount_height = 0.22;      ///< m above the floor
  /// The 16 transducers of a Pioneer 3-DX (positions and headings from its data sheet).
  static std::vector<geometry::Pose2> pioneerRing();
};

/// Differential (or skid-steer) base limits.
struct RobotModel {
  double radius = 0.28;             ///< m, footprint for collisions (Pioneer 3-DX-like)
  double wheel_base = 0.33;         ///< m
  double max_linear = 0.8;          ///< m/s
  double max_angular = 1.75;        ///< rad/s (100 deg/s)
  double max_linear_accel = 0.6;    ///< m/s^2
  double max_linear_decel = 3.0;    ///< m/s^2 when braking
  double max_angular_accel = 2.0;   ///< rad/s^2
  double height = 1.3;              ///< m; it passes under nothing lower (table tops collide)
};

/// Odometry error: per-wheel scale (systematic) and random slip proportional to the distance.
struct OdometryErrorModel {
  double left_scale = 1.005;
  double right_scale = 0.995;
  double slip_sigma_per_metre = 0.01;  ///< std of each wheel's distance error per metre rolled
};

struct CameraModel {
  bool enabled = true;
  sensors::CameraIntrinsics intrinsics;  ///< default 640x480
  double rate_hz = 5.0;
  double height = 1.2;                   ///< optical centre above the floor (m)
  double yaw = -1.57079632679489661923;  ///< looks 90 deg to the right of the heading
};

struct SimulatorOptions {
  std::uint64_t seed = 1;
  LidarModel lidar = LidarModel::sickLms200();
  SonarModel sonar;
  CameraModel camera;
  RobotModel robot;
  OdometryErrorModel odometry_error;
  double odometry_rate_hz = 50.0;
  double ground_truth_rate_hz = 10.0;
  double inclinometer_rate_hz = 10.0;
  double physics_dt = 0.01;  ///< s
  std::string tour;          ///< curator's tour; empty = the world's first
  bool visitors = true;      ///< other visitors walk through
  /// A curator leading the robot waits while it is farther than this behind her (m); 0 = she
  /// walks her tour regardless (the robot's 0.5 m/s cannot keep up with her 0.8 m/s).
  double curator_waits_beyond = 0.0;
  /// A scripted curator who asks for a node stands this long after saying so (s), while the
  /// robot looks around there (0: she keeps to her script's pauses).
  double curator_waits_for_look_around = 0.0;
  /// A curator who has waited this long (s) for a robot that does not come (it lost her)
  /// walks back to stand in front of it and presses FOLLOW again (a Follow command, "again");
  /// 0: she waits for ever. Needs curator_waits_beyond.
  double curator_returns_after = 0.0;
};

/// The virtual museum: robot, sensors and people, stepped at a fixed rate. Deterministic for a
/// given world, options and sequence of commands. Not thread-safe: one thread steps it.
class Simulator {
 public:
  Simulator(World world, SimulatorOptions options);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// The velocity the base should follow from now on (clamped to the robot's limits).
  void setCommand(const sensors::VelocityCommand& command);
  /// Advances one physics step and appends what the sensors produced, in timestamp order.
  void step(std::vector<sensors::Message>& out);

  double time() const;
  bool tourFinished() const;
  /// What the scripted curator has said to the laptop since the last call (her tour's
  /// waypoint commands), in order.
  std::vector<CuratorCommand> takeCuratorCommands();
  /// How often the curator came back for a robot that had lost her (curator_returns_after).
  int curatorComebacks() const;
  const World& world() const;
  const SimulatorOptions& options() const;
  sensors::GroundTruth groundTruth() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cicerone::sim
