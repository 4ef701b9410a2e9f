#include "core/modeling/plan_json.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "core/common/json_fields.h"
#include "core/common/text_file.h"

namespace cicerone::modeling {
namespace {

using Json = nlohmann::json;

constexpr const char* kFormat = "cicerone-floorplan";

/// Rounded to 0.1 mm: the file stays readable and diffs of re-runs stay small.
double rounded(double v) { return std::round(v * 1e4) / 1e4; }

}  // namespace

std::string floorPlanToJson(const FloorPlan& plan) {
  Json walls = Json::array(), corners = Json::array(), openings = Json::array();
  for (const auto& w : plan.walls)
    walls.push_back({{"id", w.id},
                     {"x1", rounded(w.a.x())},
                     {"y1", rounded(w.a.y())},
                     {"x2", rounded(w.b.x())},
                     {"y2", rounded(w.b.y())},
                     {"height", rounded(w.height)},
                     {"support", w.support},
                     {"confidence", std::round(w.confidence * 1000) / 1000}});
  for (const auto& c : plan.corners)
    corners.push_back({{"id", c.id},
                       {"x", rounded(c.position.x())},
                       {"y", rounded(c.position.y())},
                       {"walls", c.walls}});
  for (const auto& o : plan.openings)
    openings.push_back({{"wall_a", o.wall_a},
                        {"wall_b", o.wall_b},
                        {"x1", rounded(o.a.x())},
                        {"y1", rounded(o.a.y())},
                        {"x2", rounded(o.b.x())},
                        {"y2", rounded(o.b.y())},
                        {"width", rounded(o.width())}});
  const Json doc = {{"format", kFormat},   {"version", 1},   {"frame", "map"},
                    {"units", "m"},        {"walls", walls}, {"corners", corners},
                    {"openings", openings}};
  return doc.dump(1) + "\n";
}

Result<FloorPlan> floorPlanFromJson(const std::string& text, const std::string& origin) {
  return json::decode(text, origin, [&](const nlohmann::json& value) {
    const json::Fields doc(value, origin);
    if (doc.string("format") != kFormat)
      doc.fail("\"format\" must be \"" + std::string(kFormat) + "\"");
    const auto& walls = doc.array("walls");
    FloorPlan plan;
    std::set<int> ids;
    for (std::size_t i = 0; i < walls.size(); ++i) {
      const auto item = json::Fields::element(walls, i, origin + ": walls");
      Wall w;
      w.id = item.integer("id", 1, 2'000'000'000);
      if (!ids.insert(w.id).second) item.fail("id " + std::to_string(w.id) + " is used twice");
      w.a = {item.number("x1"), item.number("y1")};
      w.b = {item.number("x2"), item.number("y2")};
      if (item.has("height")) {
        w.height = item.number("height");
        if (w.height <= 0) item.fail("\"height\" must be positive");
      }
      if (item.has("support")) w.support = item.integer("support", 0, 2'000'000'000);
      if (item.has("confidence")) w.confidence = std::clamp(item.number("confidence"), 0.0, 1.0);
      plan.walls.push_back(w);
    }
    deriveTopology(plan);
    return plan;
  });
}

Status writeFloorPlanJson(const FloorPlan& plan, const std::string& path) {
  return writeTextFile(path, floorPlanToJson(plan));
}

Result<FloorPlan> readFloorPlanJson(const std::string& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return floorPlanFromJson(*text, path);
}

}  // namespace cicerone::modeling
