#include "core/export/point_cloud_ply.h"

#include <cmath>
#include <cstring>

#include "core/export/model_files.h"
#include "core/export/occupancy_texture.h"

namespace cicerone::exporting {
namespace {

void appendFloat(std::vector<std::uint8_t>& out, float v) {
  std::uint8_t b[4];
  std::memcpy(b, &v, 4);  // x86 and ARM are little-endian, as the header says
  out.insert(out.end(), b, b + 4);
}

}  // namespace

std::vector<Eigen::Vector3f> sessionPoints(const SessionResults& results, double spacing) {
  std::vector<Eigen::Vector3f> points;
  if (const auto& map = results.occupancy; map && map->pixels && map->width > 0) {
    for (int r = 0; r < map->height; ++r)
      for (int c = 0; c < map->width; ++c)
        if ((*map->pixels)[static_cast<std::size_t>(r) * map->width + c] <= kOccupiedBelow)
          points.emplace_back(static_cast<float>(map->origin.x() + (c + 0.5) * map->resolution),
                              static_cast<float>(map->origin.y() + (r + 0.5) * map->resolution),
                              0.f);
    return points;
  }
  for (const auto& w : results.plan.walls) {
    const int along = std::max(1, static_cast<int>(std::ceil(w.length() / spacing)));
    const int up = std::max(1, static_cast<int>(std::ceil(w.height / spacing)));
    for (int i = 0; i <= along; ++i) {
      const Eigen::Vector2d p = w.a + (w.b - w.a) * (static_cast<double>(i) / along);
      for (int k = 0; k <= up; ++k)
        points.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                            static_cast<float>(w.height * k / up));
    }
  }
  return points;
}

Status writePointCloudPly(const std::vector<Eigen::Vector3f>& points, const std::string& path) {
  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment Cicerone point cloud, metres, z up\n"
      "element vertex " +
      std::to_string(points.size()) +
      "\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  std::vector<std::uint8_t> out(header.begin(), header.end());
  out.reserve(out.size() + points.size() * 15);
  for (const auto& p : points) {
    for (int i = 0; i < 3; ++i) appendFloat(out, p[i]);
    // Dark grey, as walls are drawn in the plan; a height ramp would only repeat z.
    out.insert(out.end(), {40, 40, 40});
  }
  return writeBytes(path, out);
}

}  // namespace cicerone::exporting
