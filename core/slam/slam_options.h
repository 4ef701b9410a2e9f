#pragma once

#include <string>

namespace cicerone::slam {

/// How a raw scan becomes the points that are matched and inserted.
struct ScanFilterOptions {
  float min_range = 0.1f;    ///< m; closer returns are the robot itself or noise
  float max_range = 30.0f;   ///< m; farther returns (SICK up to 80 m) are too sparse to help
  float voxel_size = 0.025f; ///< m; one point per voxel keeps dense near walls from dominating
  /// No-return beams (max-range, NaN, inf) clear free space along this length only: a missing
  /// return proves little about far space (glass, black surfaces, open doors).
  float miss_ray_length = 5.0f;
  /// A scan with fewer valid points is "empty": it gets the predicted pose, is not inserted.
  int min_points = 20;
  /// m; in scan matching a return whose nearer neighbour (in beam order) is d > this away
  /// weighs sampling_spacing / d (0: all weigh 1). See samplingWeights() in scan_filter.h.
  float sampling_spacing = 0.1f;
  /// Returns of leg-shaped scan intervals (people::LegDetector) that the submap does not hold
  /// as occupied count nothing in matching. A person walking ahead is the strongest feature of
  /// a corridor scan, and she moves: matched against where the submap saw her legs, the robot
  /// lagged 4 cm behind her in 2 m (corridor world, docs/slam.md session 9). They are still
  /// inserted (later beams clear them), and a leg-shaped object already mapped stays matched.
  bool ignore_legs_in_matching = true;
};

/// Log-odds occupancy update (probabilities are converted to log-odds internally).
struct GridOptions {
  double resolution = 0.05;       ///< m per cell
  float hit_probability = 0.6f;  ///< P(occupied | hit in this cell)
  float miss_probability = 0.49f; ///< P(occupied | beam passed through this cell)
};

/// Scans per submap: each scan goes into two overlapping submaps, a submap is finished after
/// 2 * num_range_data insertions and a new one starts every num_range_data.
struct SubmapOptions {
  int num_range_data = 60;
  /// Until the first submap holds this many scans, scans take the odometry pose. 1: every scan
  /// after the first is matched. A scan inserted at its odometry pose brings that pose's
  /// heading error into the first submap, and every later match then holds the map frame at
  /// that error (1.4 deg in the museum simulator, whose odometry heading wanders 0.5 deg per
  /// scan, with 3 here).
  int min_range_data_for_matching = 1;
};

/// A scan becomes a pose-graph node (and is inserted into the submaps) only after this much motion.
struct MotionFilterOptions {
  double max_time = 5.0;      ///< s
  double max_distance = 0.1;  ///< m
  double max_angle = 0.0175;  ///< rad (1 deg)
};

/// Brute-force correlative search around the odometry prediction (Olson 2009, "real-time CSM").
struct CorrelativeMatcherOptions {
  bool enabled = true;
  double linear_window = 0.15;     ///< m, half width
  double angular_window = 0.3;     ///< rad, half width (~17 deg)
  /// Scores are scaled by exp(-(w_t |dt|^2 + w_r |dtheta|^2)) to prefer the prediction in ties.
  /// (strong enough that along a featureless corridor the odometry decides)
  double translation_delta_cost_weight = 10.0;
  double rotation_delta_cost_weight = 1e-1;
  /// ... and along a direction the scan's shape hardly constrains (a corridor's axis), up to
  /// this: below degenerate_ratio of the best direction's information (translationInformation
  /// in scan_geometry.h) the weight grows linearly towards it. 0: off.
  double degenerate_translation_delta_cost_weight = 100.0;
  double degenerate_ratio = 0.1;
  /// What a never-seen cell counts as. Neutral (0.5) ranks it between seen-free and seen-
  /// occupied: a young submap, or the unexplored end of a corridor, then neither repels nor
  /// attracts the points. (Loop closure, which needs real overlap, counts unknown as free.)
  float unknown_probability = 0.5f;
};

/// Least-squares refinement against the bicubically interpolated probability grid.
struct CeresMatcherOptions {
  /// The occupied-space residuals are scaled by 1/sqrt(N): their sum is the mean cost per point.
  double occupied_space_weight = 1.0;
  double translation_weight = 3.0;   ///< pull towards the odometry prediction
  /// ... and along a direction the scan hardly constrains, up to this (Cartographer's 10). The
  /// scan's information along each axis of the translation is compared with its best axis; at a
  /// ratio below degenerate_ratio the weight grows linearly towards this value. Without it a
  /// 5.6 m lidar lagged 2.5 % along the museum corridor (0.111 m mean error, now 0.052 m). A
  /// uniform weight of 10 did as well there but cost Intel 0.0195 m and ACES 0.0419 m.
  double degenerate_translation_weight = 10.0;
  double degenerate_ratio = 0.1;
  /// Where the information comes from: the scan's shape (surface normals, translationInformation
  /// in scan_geometry.h), or else the grid's gradients at the points. On a wall sampled sparsely
  /// at a grazing angle the gradients of isolated hit cells point along the wall, so a corridor
  /// seemed constrained along its axis by them (and by the legs of a person walking ahead).
  /// Off by default: it also misses what a doorway's jambs tell along a corridor, and a
  /// Hokuyo-class lidar in the museum corridor lagged 0.079 m instead of 0.035 m with it.
  bool geometric_degeneracy = false;
  /// Pull towards the correlative estimate's heading (which is interpolated between its angle
  /// steps, so that it does not keep the odometry's heading error). Weaker than about 4, the
  /// one-scan first submap's sampling pattern wins again (SlamStraightStart).
  double rotation_weight = 4.0;
  int max_iterations = 20;
  /// A never-seen cell counts as the freest cell seen in the grid, and at least this. Then the
  /// unseen side of a wall seen from one side only is as unattractive as its free side, so the
  /// interpolated optimum is not biased either way: in a well-observed grid unknown counts as
  /// free (0.1; 0.5 there biased the synthetic room by 1.7 cm outwards), in a young grid as
  /// once-seen free space (0.49). Counting unknown as 0.1 in a young grid made the seen side of
  /// every wall far more attractive, so each scan was pulled back towards where the map had
  /// been seen from (matched from its first scans, the museum robot "froze": 1.5 m behind).
  float unknown_probability = 0.1f;
};

/// Odometry sanity. A step faster than these speeds (or non-finite) is suspect: the scan is
/// matched both from the odometry prediction and from the previous pose, and the better match
/// wins (a "jump" when it is the previous pose). Timestamps are not trusted for this (logs
/// reorder scans that are milliseconds apart), so steps below min_jump_* are never suspect.
struct OdometryOptions {
  double max_linear_speed = 3.0;    ///< m/s
  double max_angular_speed = 6.0;   ///< rad/s
  double min_jump_distance = 0.1;   ///< m
  double min_jump_angle = 0.2;      ///< rad
};

/// Loop closure: branch-and-bound correlative search (Hess et al. 2016) of nodes in finished
/// submaps, then a Ceres refinement; accepted above a score.
struct LoopClosureOptions {
  float voxel_size = 0.1f;              ///< m; the (coarser) point set used for the search
  double sampling_ratio = 0.3;          ///< fraction of (node, submap) pairs that are searched
  double max_constraint_distance = 15.0;///< m, between node and submap centre (global estimate)
  /// A new node is searched in (at most) this many of the nearest finished submaps, so that the
  /// cost per node stays bounded however long the run.
  int max_submaps_per_node = 2;
  /// When a submap is finished, up to this many older nodes near it (evenly spread over the
  /// candidates) are searched in it: this finds a revisit one submap earlier.
  int max_nodes_per_finished_submap = 0;
  double linear_search_window = 4.0;    ///< m, half width
  double angular_search_window = 0.35;  ///< rad, half width (20 deg)
  /// First a search in this small window around the estimate (cheap, and usually enough once
  /// the graph has been optimised); the full window only if it finds nothing.
  double local_linear_search_window = 0.5;   ///< m
  double local_angular_search_window = 0.1;  ///< rad
  int branch_and_bound_depth = 8;
  double min_score = 0.55;              ///< mean probability at the matched points
  int min_points = 50;                  ///< nodes with fewer points are not searched
  /// Standard deviations of a loop-closure constraint, and the Huber scale in those units.
  double translation_sigma = 0.02;
  double rotation_sigma = 0.01;
  double huber_scale = 2.0;
};

/// Sparse pose graph optimisation.
struct OptimizationOptions {
  int optimize_every_n_nodes = 90;
  /// ... and only once the graph has grown by this fraction since the last run, so that the
  /// total optimisation cost stays near-linear in the length of the run.
  double min_growth = 0.1;
  int max_iterations = 10;
  int final_max_iterations = 100;
  /// Live (not deterministic): loop closures found since the last optimisation start one of
  /// their own once this many seconds (wall time) have passed since it started, between the
  /// node counts above, which late in a long session come minutes apart. 0: node counts only.
  double live_interval = 5.0;
  /// Standard deviations of the constraints from local matching (node in its submaps).
  double intra_translation_sigma = 0.02;
  double intra_rotation_sigma = 0.01;
  /// After optimising, a loop closure whose residual is still beyond this many sigmas is
  /// switched off and the problem solved again: one wrong closure must not bend the map.
  double outlier_sigmas = 10.0;
};

/// Everything, with defaults meant for SICK LMS 200-class and Hokuyo-class lidars alike.
struct SlamOptions {
  ScanFilterOptions filter;
  GridOptions grid;
  SubmapOptions submaps;
  MotionFilterOptions motion_filter;
  CorrelativeMatcherOptions correlative;
  CeresMatcherOptions ceres;
  OdometryOptions odometry;
  LoopClosureOptions loop_closure;
  OptimizationOptions optimization;
  bool loop_closure_enabled = true;
  /// Worker threads for loop-closure search and optimisation (0: local SLAM only, no pose graph).
  int threads = 2;
  /// Offline: background results are applied at fixed node counts, so a log always gives the
  /// same map bit for bit. Live: results are applied as soon as they are ready.
  bool deterministic = true;
  /// Live SLAM (the engine) is never deterministic, unless this is set: for lock-step runs
  /// (a headless guided tour, a session rebuilt from its journal) that must be repeatable.
  bool repeatable_live = false;
};

/// "key = value" lines, one per option: printed before a run and saved beside its results.
std::string toString(const SlamOptions& options);

/// Sets one option from its key (as printed by toString) and text value; false if the key is
/// unknown or the value does not parse.
bool setOption(SlamOptions& options, const std::string& key, const std::string& value);

}  // namespace cicerone::slam
