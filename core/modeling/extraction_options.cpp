#include "core/modeling/extraction_options.h"

#include <charconv>
#include <cstdio>
#include <functional>
#include <map>
#include <variant>

namespace cicerone::modeling {
namespace {

using Field = std::variant<double*, float*, int*, bool*>;

std::map<std::string, Field> fields(ExtractionOptions& o) {
  return {
      {"selection.min_travel", &o.selection.min_travel},
      {"selection.min_turn", &o.selection.min_turn},
      {"selection.min_range", &o.selection.min_range},
      {"selection.max_range", &o.selection.max_range},
      {"dynamic.enabled", &o.dynamic.enabled},
      {"dynamic.min_probability", &o.dynamic.min_probability},
      {"dynamic.window", &o.dynamic.window},
      {"outliers.enabled", &o.outliers.enabled},
      {"outliers.neighbours", &o.outliers.neighbours},
      {"outliers.sigma", &o.outliers.sigma},
      {"outliers.voxel", &o.outliers.voxel},
      {"segments.break_angle", &o.segments.break_angle},
      {"segments.break_noise", &o.segments.break_noise},
      {"segments.split_distance", &o.segments.split_distance},
      {"segments.max_rms", &o.segments.max_rms},
      {"segments.min_points", &o.segments.min_points},
      {"segments.min_length", &o.segments.min_length},
      {"merge.max_angle", &o.merge.max_angle},
      {"merge.max_offset", &o.merge.max_offset},
      {"merge.max_gap", &o.merge.max_gap},
      {"walls.close_gap", &o.walls.close_gap},
      {"walls.min_seen_free", &o.walls.min_seen_free},
      {"walls.inlier_distance", &o.walls.inlier_distance},
      {"walls.coverage_bin", &o.walls.coverage_bin},
      {"walls.min_support", &o.walls.min_support},
      {"walls.min_scans", &o.walls.min_scans},
      {"walls.min_length", &o.walls.min_length},
      {"walls.min_group_extent", &o.walls.min_group_extent},
      {"walls.height", &o.walls.height},
      {"corners.max_extension", &o.corners.max_extension},
      {"corners.min_angle", &o.corners.min_angle},
      {"corners.max_unseen_extension", &o.corners.max_unseen_extension},
      {"topology.corner_tolerance", &o.topology.corner_tolerance},
      {"topology.max_opening_width", &o.topology.max_opening_width},
      {"topology.collinear_angle", &o.topology.collinear_angle},
      {"topology.collinear_offset", &o.topology.collinear_offset},
  };
}

}  // namespace

std::string toString(const ExtractionOptions& options) {
  ExtractionOptions copy = options;
  std::string out;
  for (const auto& [key, field] : fields(copy)) {
    char line[128];
    std::visit(
        [&](auto* p) {
          using T = std::remove_pointer_t<decltype(p)>;
          if constexpr (std::is_same_v<T, bool>)
            std::snprintf(line, sizeof line, "%s = %s\n", key.c_str(), *p ? "true" : "false");
          else if constexpr (std::is_same_v<T, int>)
            std::snprintf(line, sizeof line, "%s = %d\n", key.c_str(), *p);
          else
            std::snprintf(line, sizeof line, "%s = %g\n", key.c_str(), double(*p));
        },
        field);
    out += line;
  }
  return out;
}

bool setOption(ExtractionOptions& options, const std::string& key, const std::string& value) {
  auto all = fields(options);
  const auto it = all.find(key);
  if (it == all.end()) return false;
  return std::visit(
      [&](auto* p) {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, bool>) {
          if (value != "true" && value != "false") return false;
          *p = value == "true";
          return true;
        } else {
          T v{};
          const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
          if (ec != std::errc() || end != value.data() + value.size()) return false;
          *p = v;
          return true;
        }
      },
      it->second);
}

}  // namespace cicerone::modeling
