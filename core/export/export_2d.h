#pragma once

#include <optional>
#include <string>

#include "core/common/result.h"
#include "core/export/session_results.h"

namespace cicerone::exporting {

/// The 2D results a session can leave Cicerone as.
enum class Format2d {
  Svg,      ///< the floor plan with the U-nodes, scale bar and title block
  Png,      ///< the occupancy map as an image
  Pgm,      ///< the occupancy map for ROS map_server: PATH and PATH's .yaml sibling
  Json,     ///< the topological map (hybrid_map_json.h), readable back
  Graphml,  ///< the topological map for graph tools
  Csv,      ///< the optimised trajectory
};

/// The format's name as the command line takes it ("svg", "png", "pgm", "json", "graphml",
/// "csv"); nullopt for any other name.
std::optional<Format2d> format2dFromName(const std::string& name);
const char* format2dName(Format2d format);

struct Export2dOptions {
  std::string date = {};   ///< for the SVG's title block; empty: today (local time, YYYY-MM-DD)
  bool waypoints = false;  ///< the SVG also marks the R-nodes (unlabelled)
  double pixels_per_metre = 40.0;  ///< the SVG's drawing scale
};

/// Writes one 2D export of `results` to `path`. Fails with a message that names the path and
/// what went wrong (e.g. no occupancy map yet, for png and pgm).
Status writeExport2d(const SessionResults& results, Format2d format, const std::string& path,
                     const Export2dOptions& options = {});

/// The plan as the SVG export draws it: the U-nodes labelled (R-nodes if asked), the title and
/// date in the title block.
std::string sessionFloorPlanSvg(const SessionResults& results, const Export2dOptions& options = {});

}  // namespace cicerone::exporting
