#include "core/export/export_2d.h"

#include <array>
#include <chrono>
#include <ctime>
#include <utility>

#include "core/common/text_file.h"
#include "core/export/occupancy_export.h"
#include "core/export/topology_graphml.h"
#include "core/export/trajectory_csv.h"
#include "core/modeling/plan_svg.h"
#include "core/topology/hybrid_map_json.h"

namespace cicerone::exporting {
namespace {

constexpr std::array<std::pair<Format2d, const char*>, 6> kNames{{
    {Format2d::Svg, "svg"},
    {Format2d::Png, "png"},
    {Format2d::Pgm, "pgm"},
    {Format2d::Json, "json"},
    {Format2d::Graphml, "graphml"},
    {Format2d::Csv, "csv"},
}};

std::string today() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm local{};
  localtime_r(&now, &local);
  char text[16];
  std::strftime(text, sizeof text, "%Y-%m-%d", &local);
  return text;
}

std::vector<modeling::PlanMark> nodeMarks(const topology::HybridMap& map, bool waypoints) {
  std::vector<modeling::PlanMark> marks;
  for (const topology::Node& n : map.nodes()) {
    if (n.type == topology::NodeType::User)
      marks.push_back({n.pose.translation(),
                       n.label.empty() ? "node " + std::to_string(n.id) : n.label,
                       modeling::PlanMark::Kind::Place});
    else if (waypoints)
      marks.push_back({n.pose.translation(), {}, modeling::PlanMark::Kind::Waypoint});
  }
  return marks;
}

}  // namespace

std::optional<Format2d> format2dFromName(const std::string& name) {
  for (const auto& [format, n] : kNames)
    if (name == n) return format;
  return std::nullopt;
}

const char* format2dName(Format2d format) {
  for (const auto& [f, name] : kNames)
    if (f == format) return name;
  return "?";
}

std::string sessionFloorPlanSvg(const SessionResults& results, const Export2dOptions& options) {
  modeling::SvgOptions svg;
  svg.pixels_per_metre = options.pixels_per_metre;
  svg.title = results.title;
  svg.date = options.date.empty() ? today() : options.date;
  svg.marks = nodeMarks(results.topology, options.waypoints);
  return modeling::floorPlanToSvg(results.plan, svg);
}

Status writeExport2d(const SessionResults& results, Format2d format, const std::string& path,
                     const Export2dOptions& options) {
  if ((format == Format2d::Png || format == Format2d::Pgm) && !results.occupancy)
    return Error{"cannot write " + path + ": the session has no occupancy map yet"};
  switch (format) {
    case Format2d::Svg:
      return writeTextFile(path, sessionFloorPlanSvg(results, options));
    case Format2d::Png:
      return writeOccupancyPng(*results.occupancy, path);
    case Format2d::Pgm:
      return writeOccupancyPgmYaml(*results.occupancy, path);
    case Format2d::Json:
      return writeTextFile(path, topology::hybridMapToJson(results.topology));
    case Format2d::Graphml:
      return writeTextFile(path, hybridMapToGraphml(results.topology, results.title));
    case Format2d::Csv:
      return writeTextFile(path, trajectoryToCsv(results.trajectory));
  }
  return Error{"cannot write " + path + ": unknown format"};
}

}  // namespace cicerone::exporting
