#include "core/slam/map_writer.h"

#include <filesystem>
#include <fstream>

namespace cicerone::slam {

Status writeMapPgmYaml(const ProbabilityGrid& grid, const std::string& prefix) {
  Eigen::Array2i lo, hi;
  grid.knownBounds(lo, hi);
  if ((lo > hi).any()) lo = hi = Eigen::Array2i(0, 0);
  const int w = hi.x() - lo.x() + 1, h = hi.y() - lo.y() + 1;
  const std::string pgm_path = prefix + ".pgm";
  std::ofstream pgm(pgm_path, std::ios::binary);
  if (!pgm) return Error{"cannot write " + pgm_path};
  pgm << "P5\n" << w << ' ' << h << "\n255\n";
  std::string row(size_t(w), '\0');
  for (int y = hi.y(); y >= lo.y(); --y) {
    for (int x = lo.x(); x <= hi.x(); ++x) {
      const Eigen::Array2i c(x, y);
      unsigned char v = 205;
      if (grid.isKnown(c)) {
        const float p = grid.probability(c);
        v = p > 0.65f ? 0 : p < 0.196f ? 254 : (unsigned char)(254.0f * (1.0f - p));
      }
      row[size_t(x - lo.x())] = char(v);
    }
    pgm.write(row.data(), std::streamsize(row.size()));
  }
  if (!pgm) return Error{"cannot write " + pgm_path};

  const std::string yaml_path = prefix + ".yaml";
  std::ofstream yaml(yaml_path);
  if (!yaml) return Error{"cannot write " + yaml_path};
  const Eigen::Vector2d origin = grid.origin() + grid.resolution() * lo.cast<double>().matrix();
  yaml.precision(9);
  yaml << "image: " << std::filesystem::path(pgm_path).filename().string() << '\n'
       << "resolution: " << grid.resolution() << '\n'
       << "origin: [" << origin.x() << ", " << origin.y() << ", 0.0]\n"
       << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  if (!yaml) return Error{"cannot write " + yaml_path};
  return Ok{};
}

}  // namespace cicerone::slam
