#include "core/slam/slam_map_view.h"

#include "core/slam/map_pixel.h"

namespace cicerone::slam {

SubmapImage renderSubmapImage(const Submap& submap, const geometry::Pose2& T_map_submap, int id) {
  const ProbabilityGrid& grid = submap.grid();
  Eigen::Array2i lo, hi;
  grid.knownBounds(lo, hi);
  SubmapImage image;
  image.id = id;
  image.finished = submap.finished();
  image.resolution = grid.resolution();
  if ((lo > hi).any()) {
    image.pixels = std::make_shared<const std::vector<std::uint8_t>>();
    return image;
  }
  image.width = hi.x() - lo.x() + 1;
  image.height = hi.y() - lo.y() + 1;
  auto pixels = std::make_shared<std::vector<std::uint8_t>>(
      std::size_t(image.width) * std::size_t(image.height), SubmapImage::kUnknownPixel);
  for (int y = lo.y(); y <= hi.y(); ++y) {
    std::uint8_t* row = pixels->data() + std::size_t(y - lo.y()) * std::size_t(image.width);
    for (int x = lo.x(); x <= hi.x(); ++x) {
      const Eigen::Array2i c(x, y);
      if (!grid.isKnown(c)) continue;
      row[x - lo.x()] = occupancyPixel(grid.probability(c));
    }
  }
  image.pixels = std::move(pixels);
  // Pixel (0, 0) is cell lo; the grid lives in the submap's local frame (T_local_grid is a
  // pure translation to the grid origin), and T_map_local = T_map_submap * T_local_submap^-1.
  const Eigen::Vector2d corner = grid.origin() + grid.resolution() * lo.cast<double>().matrix();
  const geometry::Pose2 T_map_local = T_map_submap * submap.localPose().inverse();
  image.T_map_grid = T_map_local * geometry::Pose2(corner.x(), corner.y(), 0.0);
  return image;
}

}  // namespace cicerone::slam
