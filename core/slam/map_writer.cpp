#include "core/slam/map_writer.h"

#include <filesystem>
#include <locale>
#include <sstream>

#include "core/common/text_file.h"
#include "core/slam/map_pixel.h"

namespace cicerone::slam {

RosMapImage rosMapImage(const ProbabilityGrid& grid) {
  Eigen::Array2i lo, hi;
  grid.knownBounds(lo, hi);
  if ((lo > hi).any()) lo = hi = Eigen::Array2i(0, 0);
  RosMapImage map;
  map.width = hi.x() - lo.x() + 1;
  map.height = hi.y() - lo.y() + 1;
  map.resolution = grid.resolution();
  map.origin = grid.origin() + grid.resolution() * lo.cast<double>().matrix();
  map.pixels.reserve(std::size_t(map.width) * std::size_t(map.height));
  for (int y = hi.y(); y >= lo.y(); --y)
    for (int x = lo.x(); x <= hi.x(); ++x) {
      const Eigen::Array2i c(x, y);
      map.pixels.push_back(grid.isKnown(c) ? occupancyPixel(grid.probability(c))
                                           : kRosUnknownPixel);
    }
  return map;
}

RosMapImage rosMapImage(const CompositeImage& image) {
  RosMapImage map;
  map.width = image.width;
  map.height = image.height;
  map.resolution = image.resolution;
  map.origin = image.origin;
  const std::size_t w = std::size_t(image.width), h = std::size_t(image.height);
  if (!image.pixels || image.pixels->size() < w * h) return RosMapImage{};
  map.pixels.resize(w * h);
  for (std::size_t row = 0; row < h; ++row)
    for (std::size_t x = 0; x < w; ++x) {
      const std::uint8_t v = (*image.pixels)[(h - 1 - row) * w + x];
      map.pixels[row * w + x] = v == SubmapImage::kUnknownPixel ? kRosUnknownPixel : v;
    }
  return map;
}

std::string yamlPathFor(const std::string& pgm_path) {
  return std::filesystem::path(pgm_path).replace_extension(".yaml").string();
}

Status writePgmYaml(const RosMapImage& map, const std::string& pgm_path) {
  if (map.width <= 0 || map.height <= 0 ||
      map.pixels.size() != std::size_t(map.width) * std::size_t(map.height))
    return Error{"cannot write " + pgm_path + ": the map is empty"};
  std::string pgm =
      "P5\n" + std::to_string(map.width) + ' ' + std::to_string(map.height) + "\n255\n";
  pgm.append(map.pixels.begin(), map.pixels.end());
  if (auto s = writeTextFile(pgm_path, pgm); !s) return s;

  std::ostringstream yaml;
  yaml.imbue(std::locale::classic());
  yaml.precision(9);
  yaml << "image: " << std::filesystem::path(pgm_path).filename().string() << '\n'
       << "resolution: " << map.resolution << '\n'
       << "origin: [" << map.origin.x() << ", " << map.origin.y() << ", 0.0]\n"
       << "negate: 0\noccupied_thresh: " << kRosOccupiedThreshold << '\n'
       << "free_thresh: " << kRosFreeThreshold << '\n';
  return writeTextFile(yamlPathFor(pgm_path), yaml.str());
}

Status writeMapPgmYaml(const ProbabilityGrid& grid, const std::string& prefix) {
  return writePgmYaml(rosMapImage(grid), prefix + ".pgm");
}

}  // namespace cicerone::slam
