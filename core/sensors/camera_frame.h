#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry/pose3.h"
#include "core/sensors/timestamp.h"

namespace cicerone::sensors {

/// Pinhole intrinsics in pixels (no distortion).
struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 500.0;
  double fy = 500.0;
  double cx = 319.5;
  double cy = 239.5;
};

/// An RGB8 image, rows top to bottom, tightly packed (stride = 3 * width).
struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;

  RgbImage() = default;
  RgbImage(int w, int h) : width(w), height(h), pixels(size_t(w) * size_t(h) * 3, 0) {}
  std::uint8_t* row(int y) { return pixels.data() + size_t(y) * size_t(width) * 3; }
  const std::uint8_t* row(int y) const { return pixels.data() + size_t(y) * size_t(width) * 3; }
};

/// One camera image. The image is shared and immutable so that frames travel without copies.
struct CameraFrame {
  Timestamp timestamp = 0.0;
  std::string camera = "side";
  CameraIntrinsics intrinsics;
  /// Pose of the camera in the base frame; camera frame is x right, y down, z forward (optical).
  geometry::Pose3 T_base_camera = geometry::Pose3::Identity();
  std::shared_ptr<const RgbImage> image;
};

}  // namespace cicerone::sensors
