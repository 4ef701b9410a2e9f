#pragma once

#include <vector>

#include "core/sensors/sonar_ring.h"
#include "core/sim/rng.h"
#include "core/sim/simulator.h"
#include "core/sim/static_scene.h"

namespace cicerone::sim {

/// Produces the readings of a sonar ring: each transducer casts a fan of rays across its beam
/// through the static scene and the people's legs and reports the nearest echo, with Gaussian
/// noise. Not modelled: specular misses off walls met at a grazing angle and cross-talk.
class SonarSimulator {
 public:
  SonarSimulator(const SonarModel& model, std::uint64_t seed);

  /// `legs`: circles of the people's legs (map frame) that cut the sonars' plane.
  sensors::SonarRing ring(const StaticScene& scene, const geometry::Pose2& T_map_base,
                          const std::vector<Circle>& legs, double timestamp);

 private:
  SonarModel model_;
  Rng rng_;
};

}  // namespace cicerone::sim
