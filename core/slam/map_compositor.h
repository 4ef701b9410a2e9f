#pragma once

#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "core/slam/slam_map_view.h"

namespace cicerone::slam {

/// One axis-aligned image of many submaps in the map frame, in the SubmapImage pixel
/// convention: a cell is a wall if any submap is sure of it, else the clearest value any
/// submap saw; unknown only where no submap saw it.
struct CompositeImage {
  int width = 0;
  int height = 0;
  double resolution = 0.05;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< map position of pixel (0, 0)'s corner
  std::shared_ptr<const std::vector<std::uint8_t>> pixels;  ///< rows from the lowest y up
  std::size_t submaps = 0;  ///< how many submaps went into it
};

/// Pastes submap images, each at its map pose, into one composite.
CompositeImage compositeSubmaps(const std::vector<SubmapImage>& submaps, double resolution);

/// Makes composites in a thread of its own, so that neither mapping nor the GUI waits for one.
/// request() replaces any request not yet started; latest() is the newest finished composite.
class MapCompositor {
 public:
  explicit MapCompositor(double resolution);
  ~MapCompositor();
  void request(std::vector<SubmapImage> submaps);
  std::shared_ptr<const CompositeImage> latest() const;

 private:
  void run();
  const double resolution_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  bool pending_ = false;
  std::vector<SubmapImage> request_;
  std::shared_ptr<const CompositeImage> latest_;
  std::thread thread_;
};

}  // namespace cicerone::slam
