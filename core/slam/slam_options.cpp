#include "core/slam/slam_options.h"

#include <sstream>
#include <type_traits>

namespace cicerone::slam {

namespace {

/// Every option with its key: one list for printing and for setting.
template <typename Options, typename Visit>
void visitOptions(Options& o, Visit&& kv) {
  kv("filter.min_range", o.filter.min_range);
  kv("filter.max_range", o.filter.max_range);
  kv("filter.voxel_size", o.filter.voxel_size);
  kv("filter.miss_ray_length", o.filter.miss_ray_length);
  kv("filter.min_points", o.filter.min_points);
  kv("filter.sampling_spacing", o.filter.sampling_spacing);
  kv("filter.ignore_legs_in_matching", o.filter.ignore_legs_in_matching);
  kv("grid.resolution", o.grid.resolution);
  kv("grid.hit_probability", o.grid.hit_probability);
  kv("grid.miss_probability", o.grid.miss_probability);
  kv("submaps.num_range_data", o.submaps.num_range_data);
  kv("submaps.min_range_data_for_matching", o.submaps.min_range_data_for_matching);
  kv("motion_filter.max_time", o.motion_filter.max_time);
  kv("motion_filter.max_distance", o.motion_filter.max_distance);
  kv("motion_filter.max_angle", o.motion_filter.max_angle);
  kv("correlative.enabled", o.correlative.enabled);
  kv("correlative.linear_window", o.correlative.linear_window);
  kv("correlative.angular_window", o.correlative.angular_window);
  kv("correlative.translation_delta_cost_weight", o.correlative.translation_delta_cost_weight);
  kv("correlative.rotation_delta_cost_weight", o.correlative.rotation_delta_cost_weight);
  kv("correlative.degenerate_translation_delta_cost_weight",
     o.correlative.degenerate_translation_delta_cost_weight);
  kv("correlative.degenerate_ratio", o.correlative.degenerate_ratio);
  kv("correlative.unknown_probability", o.correlative.unknown_probability);
  kv("ceres.occupied_space_weight", o.ceres.occupied_space_weight);
  kv("ceres.translation_weight", o.ceres.translation_weight);
  kv("ceres.degenerate_translation_weight", o.ceres.degenerate_translation_weight);
  kv("ceres.degenerate_ratio", o.ceres.degenerate_ratio);
  kv("ceres.geometric_degeneracy", o.ceres.geometric_degeneracy);
  kv("ceres.rotation_weight", o.ceres.rotation_weight);
  kv("ceres.max_iterations", o.ceres.max_iterations);
  kv("ceres.unknown_probability", o.ceres.unknown_probability);
  kv("odometry.max_linear_speed", o.odometry.max_linear_speed);
  kv("odometry.max_angular_speed", o.odometry.max_angular_speed);
  kv("odometry.min_jump_distance", o.odometry.min_jump_distance);
  kv("odometry.min_jump_angle", o.odometry.min_jump_angle);
  kv("loop_closure_enabled", o.loop_closure_enabled);
  kv("loop_closure.voxel_size", o.loop_closure.voxel_size);
  kv("loop_closure.sampling_ratio", o.loop_closure.sampling_ratio);
  kv("loop_closure.max_constraint_distance", o.loop_closure.max_constraint_distance);
  kv("loop_closure.max_submaps_per_node", o.loop_closure.max_submaps_per_node);
  kv("loop_closure.max_nodes_per_finished_submap", o.loop_closure.max_nodes_per_finished_submap);
  kv("loop_closure.linear_search_window", o.loop_closure.linear_search_window);
  kv("loop_closure.angular_search_window", o.loop_closure.angular_search_window);
  kv("loop_closure.local_linear_search_window", o.loop_closure.local_linear_search_window);
  kv("loop_closure.local_angular_search_window", o.loop_closure.local_angular_search_window);
  kv("loop_closure.branch_and_bound_depth", o.loop_closure.branch_and_bound_depth);
  kv("loop_closure.min_score", o.loop_closure.min_score);
  kv("loop_closure.min_points", o.loop_closure.min_points);
  kv("loop_closure.translation_sigma", o.loop_closure.translation_sigma);
  kv("loop_closure.rotation_sigma", o.loop_closure.rotation_sigma);
  kv("loop_closure.huber_scale", o.loop_closure.huber_scale);
  kv("optimization.optimize_every_n_nodes", o.optimization.optimize_every_n_nodes);
  kv("optimization.min_growth", o.optimization.min_growth);
  kv("optimization.max_iterations", o.optimization.max_iterations);
  kv("optimization.final_max_iterations", o.optimization.final_max_iterations);
  kv("optimization.live_interval", o.optimization.live_interval);
  kv("optimization.intra_translation_sigma", o.optimization.intra_translation_sigma);
  kv("optimization.intra_rotation_sigma", o.optimization.intra_rotation_sigma);
  kv("optimization.outlier_sigmas", o.optimization.outlier_sigmas);
  kv("threads", o.threads);
  kv("deterministic", o.deterministic);
  kv("repeatable_live", o.repeatable_live);
}

template <typename T>
bool parseValue(const std::string& text, T& value) {
  std::istringstream in(text);
  if constexpr (std::is_same_v<T, bool>) {
    if (text == "true" || text == "1") return value = true, true;
    if (text == "false" || text == "0") return value = false, true;
    return false;
  } else {
    T v{};
    in >> v;
    if (!in || !in.eof()) return false;
    value = v;
    return true;
  }
}

}  // namespace

std::string toString(const SlamOptions& options) {
  std::ostringstream s;
  s.precision(6);
  s << std::boolalpha;
  visitOptions(options, [&s](const char* key, const auto& value) { s << key << " = " << value << '\n'; });
  return s.str();
}

bool setOption(SlamOptions& options, const std::string& key, const std::string& value) {
  bool found = false, ok = false;
  visitOptions(options, [&](const char* k, auto& v) {
    if (key == k) {
      found = true;
      ok = parseValue(value, v);
    }
  });
  return found && ok;
}

}  // namespace cicerone::slam
