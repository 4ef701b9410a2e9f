#include "core/modeling/live_map_scans.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/geometry/angle.h"
#include "core/slam/map_compositor.h"
#include "core/slam/slam_map_view.h"

namespace cicerone::modeling {
namespace {

constexpr std::uint8_t kUnknown = slam::SubmapImage::kUnknownPixel;
/// Half-cell steps a beam follows through an occupied band (0.2 m at 5 cm cells): no wall of the
/// map is a thicker band unless it is a solid obstacle, whose middle is no surface.
constexpr int kMaxBandSteps = 8;

/// One 8-bit map in the SubmapImage convention, axis-aligned in the map frame.
struct Raster {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  double resolution = 0.05;
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;

  void paste(const Eigen::Vector2d& p, std::uint8_t v) {
    const int x = int(std::floor((p.x() - origin.x()) / resolution));
    const int y = int(std::floor((p.y() - origin.y()) / resolution));
    if (x < 0 || y < 0 || x >= width || y >= height || v == kUnknown) return;
    std::uint8_t& cell = pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)];
    // The composite's rule: a wall if any source is sure of it, else the clearest value.
    if (cell == kUnknown || v == 0)
      cell = v;
    else if (cell != 0)
      cell = std::max(cell, v);
  }
};

/// P(occupied) of a pixel, inverting renderSubmapImage (0: sure wall, 254: sure free).
float probabilityOfPixel(std::uint8_t v) {
  if (v == 0) return slam::ProbabilityGrid::kMaxProbability;
  return std::clamp(1.0f - float(v) / 254.0f, slam::ProbabilityGrid::kMinProbability,
                    slam::ProbabilityGrid::kMaxProbability);
}

}  // namespace

slam::ProbabilityGrid gridFromSlamView(const slam::SlamMapView& view) {
  const double resolution = view.composite && view.composite->pixels ? view.composite->resolution
                            : !view.submaps.empty() ? view.submaps.front().resolution
                                                    : 0.05;
  // The bounds of everything that has pixels.
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector2d hi = -lo;
  auto include = [&](const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  const slam::CompositeImage* composite =
      view.composite && view.composite->pixels && view.composite->width > 0 ? view.composite.get()
                                                                            : nullptr;
  if (composite) {
    include(composite->origin);
    include(composite->origin +
            composite->resolution * Eigen::Vector2d(composite->width, composite->height));
  }
  std::vector<const slam::SubmapImage*> live;
  for (const auto& s : view.submaps) {
    if (!s.pixels || s.pixels->empty() || s.width <= 0 || s.height <= 0) continue;
    live.push_back(&s);
    const double w = s.width * s.resolution, h = s.height * s.resolution;
    for (const Eigen::Vector2d& c : {Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0),
                                     Eigen::Vector2d(0, h), Eigen::Vector2d(w, h)})
      include(s.T_map_grid * c);
  }
  if (lo.x() > hi.x()) return slam::ProbabilityGrid(resolution, Eigen::Vector2d::Zero(), 2);

  Raster raster;
  raster.resolution = resolution;
  raster.origin = lo - Eigen::Vector2d::Constant(resolution);
  raster.width = int(std::ceil((hi.x() - raster.origin.x()) / resolution)) + 2;
  raster.height = int(std::ceil((hi.y() - raster.origin.y()) / resolution)) + 2;
  raster.pixels.assign(std::size_t(raster.width) * std::size_t(raster.height), kUnknown);
  if (composite) {
    const auto& px = *composite->pixels;
    for (int y = 0; y < composite->height; ++y)
      for (int x = 0; x < composite->width; ++x)
        raster.paste(composite->origin + composite->resolution * Eigen::Vector2d(x + 0.5, y + 0.5),
                     px[std::size_t(y) * std::size_t(composite->width) + std::size_t(x)]);
  }
  // The live submaps are turned: each raster cell takes the submap pixel under its centre
  // (inverse mapping leaves no holes in a wall, which beams would slip through).
  for (const auto* s : live) {
    const auto& px = *s->pixels;
    const geometry::Pose2 T_grid_map = s->T_map_grid.inverse();
    Eigen::Vector2d box_lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::max());
    Eigen::Vector2d box_hi = -box_lo;
    const double w = s->width * s->resolution, h = s->height * s->resolution;
    for (const Eigen::Vector2d& c : {Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0),
                                     Eigen::Vector2d(0, h), Eigen::Vector2d(w, h)}) {
      box_lo = box_lo.cwiseMin(s->T_map_grid * c);
      box_hi = box_hi.cwiseMax(s->T_map_grid * c);
    }
    const int x0 = std::max(0, int(std::floor((box_lo.x() - raster.origin.x()) / resolution)));
    const int y0 = std::max(0, int(std::floor((box_lo.y() - raster.origin.y()) / resolution)));
    const int x1 =
        std::min(raster.width - 1, int(std::ceil((box_hi.x() - raster.origin.x()) / resolution)));
    const int y1 =
        std::min(raster.height - 1, int(std::ceil((box_hi.y() - raster.origin.y()) / resolution)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Eigen::Vector2d centre =
            raster.origin + resolution * Eigen::Vector2d(x + 0.5, y + 0.5);
        const Eigen::Vector2d q = T_grid_map * centre;
        const int ix = int(std::floor(q.x() / s->resolution)),
                  iy = int(std::floor(q.y() / s->resolution));
        if (ix < 0 || iy < 0 || ix >= s->width || iy >= s->height) continue;
        raster.paste(centre, px[std::size_t(iy) * std::size_t(s->width) + std::size_t(ix)]);
      }
  }

  // A square grid whose cells are the raster's (same origin and resolution).
  const int side = std::max(raster.width, raster.height);
  slam::ProbabilityGrid grid(
      resolution, raster.origin + Eigen::Vector2d::Constant(0.5 * side * resolution), side);
  grid.beginUpdate();
  for (int y = 0; y < raster.height; ++y) {
    for (int x = 0; x < raster.width; ++x) {
      const std::uint8_t v =
          raster.pixels[std::size_t(y) * std::size_t(raster.width) + std::size_t(x)];
      if (v == kUnknown) continue;
      const float p = probabilityOfPixel(v);
      const Eigen::Array2i c =
          grid.cellIndex(raster.origin + resolution * Eigen::Vector2d(x + 0.5, y + 0.5));
      if (!grid.contains(c)) continue;
      grid.applyLogOdds(
          c, int(std::lround(std::log(p / (1.0f - p)) * slam::ProbabilityGrid::kLogOddsScale)));
    }
  }
  grid.finishUpdates();
  return grid;
}

std::vector<MapScan> castScans(const slam::ProbabilityGrid& grid,
                               const std::vector<geometry::Pose2>& trajectory,
                               const LiveScanOptions& options, const CastProgress& progress) {
  // The poses to cast from: one per min_travel or min_turn of motion, as for recorded scans.
  std::vector<geometry::Pose2> poses;
  for (const auto& p : trajectory) {
    if (!poses.empty() && p.distanceTo(poses.back()) < options.min_travel &&
        std::abs(geometry::angleDiff(p.theta(), poses.back().theta())) < options.min_turn)
      continue;
    poses.push_back(p);
  }
  const double res = grid.resolution();
  const double step = 0.5 * res;  // never jumps over a cell corner by more than half a cell
  const int beams = std::max(8, int(std::lround(2.0 * std::numbers::pi / options.beam_increment)));
  const double increment = 2.0 * std::numbers::pi / beams;
  const int steps = int(options.max_range / step);
  std::vector<MapScan> scans;
  scans.reserve(poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Eigen::Vector2d origin = poses[k].translation();
    MapScan scan;
    scan.origin = origin;
    scan.angle_increment = increment;
    // A pose inside a wall cell (it should not be) casts nothing.
    if (grid.probabilityOr(grid.cellIndex(origin), 0.0f) < options.occupied) {
      for (int b = 0; b < beams; ++b) {
        const double a = poses[k].theta() + b * increment;
        const Eigen::Vector2d dir(std::cos(a), std::sin(a));
        for (int i = 1; i <= steps; ++i) {
          const Eigen::Vector2d p = origin + (i * step) * dir;
          const Eigen::Array2i c = grid.cellIndex(p);
          if (!grid.contains(c)) break;
          if (grid.probabilityOr(c, 0.0f) >= options.occupied) {
            // A thin wall is a band of occupied cells around its true line, seen from either
            // side: the point is the middle of the band along the beam, so that both sides
            // give the same line. A thick wall's inside is never seen (unknown), so its band
            // is only its face.
            int last = i;
            while (last < steps && last - i < kMaxBandSteps &&
                   grid.probabilityOr(grid.cellIndex(origin + ((last + 1) * step) * dir), 0.0f) >=
                       options.occupied)
              ++last;
            scan.points.push_back(origin + (0.5 * (i + last) * step) * dir);
            break;
          }
        }
      }
    }
    scans.push_back(std::move(scan));
    if (progress && !progress(k + 1, poses.size())) return {};
  }
  return scans;
}

std::size_t removeWallsOnLongerWalls(FloorPlan& plan, double max_offset) {
  auto distance = [](const Wall& w, const Eigen::Vector2d& p) {
    const Eigen::Vector2d d = w.b - w.a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - w.a).dot(d) / len2, 0.0, 1.0) : 0.0;
    return (w.a + t * d - p).norm();
  };
  std::vector<bool> drop(plan.walls.size(), false);
  for (std::size_t i = 0; i < plan.walls.size(); ++i) {
    const Wall& w = plan.walls[i];
    for (std::size_t j = 0; j < plan.walls.size() && !drop[i]; ++j) {
      const Wall& longer = plan.walls[j];
      if (j == i || drop[j] || longer.length() <= w.length()) continue;
      if (distance(longer, w.a) <= max_offset && distance(longer, w.b) <= max_offset)
        drop[i] = true;
    }
  }
  std::size_t k = 0, dropped = 0;
  for (std::size_t i = 0; i < plan.walls.size(); ++i) {
    if (drop[i]) {
      ++dropped;
      continue;
    }
    plan.walls[k++] = plan.walls[i];
  }
  plan.walls.resize(k);
  deriveTopology(plan);
  return dropped;
}

}  // namespace cicerone::modeling
