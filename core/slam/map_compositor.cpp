#include "core/slam/map_compositor.h"
#include "core/common/thread_role.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cicerone::slam {

CompositeImage compositeSubmaps(const std::vector<SubmapImage>& submaps, double resolution) {
  CompositeImage out;
  out.resolution = resolution;
  Eigen::Vector2d lo(std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
  Eigen::Vector2d hi = -lo;
  for (const auto& s : submaps) {
    if (s.width <= 0 || s.height <= 0) continue;
    for (const auto& corner : {Eigen::Vector2d(0, 0), Eigen::Vector2d(s.width, 0),
                               Eigen::Vector2d(0, s.height), Eigen::Vector2d(s.width, s.height)}) {
      const Eigen::Vector2d p = s.T_map_grid * Eigen::Vector2d(corner * s.resolution);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  if (lo.x() > hi.x()) {
    out.pixels = std::make_shared<const std::vector<std::uint8_t>>();
    return out;
  }
  out.origin = lo;
  out.width = int(std::ceil((hi.x() - lo.x()) / resolution)) + 1;
  out.height = int(std::ceil((hi.y() - lo.y()) / resolution)) + 1;
  auto pixels = std::make_shared<std::vector<std::uint8_t>>(
      std::size_t(out.width) * std::size_t(out.height), SubmapImage::kUnknownPixel);
  // Forward mapping of every known submap cell to the composite cell under its centre: at equal
  // resolutions this leaves no holes worth mentioning and costs one transform per cell.
  for (const auto& s : submaps) {
    if (s.width <= 0 || s.height <= 0 || !s.pixels) continue;
    const double c = std::cos(s.T_map_grid.theta()), sn = std::sin(s.T_map_grid.theta());
    const double scale = s.resolution / resolution;
    const double ox = (s.T_map_grid.x() - lo.x()) / resolution;
    const double oy = (s.T_map_grid.y() - lo.y()) / resolution;
    for (int y = 0; y < s.height; ++y) {
      const std::uint8_t* row = s.pixels->data() + std::size_t(y) * std::size_t(s.width);
      for (int x = 0; x < s.width; ++x) {
        const std::uint8_t v = row[x];
        if (v == SubmapImage::kUnknownPixel) continue;
        const double u = (x + 0.5) * scale, w = (y + 0.5) * scale;
        const int cx = int(ox + c * u - sn * w), cy = int(oy + sn * u + c * w);
        if (cx < 0 || cy < 0 || cx >= out.width || cy >= out.height) continue;
        std::uint8_t& dst = (*pixels)[std::size_t(cy) * std::size_t(out.width) + std::size_t(cx)];
        // A cell any submap is sure is occupied stays a wall; otherwise the clearest view
        // wins, so that people walking through and grazing beams do not grey out free space.
        if (dst == SubmapImage::kUnknownPixel || v == 0) dst = v;
        else if (dst != 0) dst = std::max(dst, v);
      }
    }
    ++out.submaps;
  }
  out.pixels = std::move(pixels);
  return out;
}

MapCompositor::MapCompositor(double resolution) : resolution_(resolution) {
  thread_ = std::thread([this] { run(); });
}

MapCompositor::~MapCompositor() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void MapCompositor::request(std::vector<SubmapImage> submaps) {
  {
    std::lock_guard lock(mutex_);
    request_ = std::move(submaps);
    pending_ = true;
  }
  wake_.notify_all();
}

std::shared_ptr<const CompositeImage> MapCompositor::latest() const {
  std::lock_guard lock(mutex_);
  return latest_;
}

void MapCompositor::run() {
  threads::setCurrentThreadRole(threads::Role::Background, "cic-compositor");
  for (;;) {
    std::vector<SubmapImage> work;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || pending_; });
      if (stop_) return;
      work = std::move(request_);
      pending_ = false;
    }
    auto image = std::make_shared<const CompositeImage>(compositeSubmaps(work, resolution_));
    std::lock_guard lock(mutex_);
    latest_ = std::move(image);
  }
}

}  // namespace cicerone::slam
