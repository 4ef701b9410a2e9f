#include "core/modeling/plan_json.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace cicerone::modeling {
namespace {

using json = nlohmann::json;

constexpr const char* kFormat = "cicerone-floorplan";

/// Rounded to 0.1 mm: the file stays readable and diffs of re-runs stay small.
double rounded(double v) { return std::round(v * 1e4) / 1e4; }

Result<double> number(const json& item, const char* key, const std::string& where) {
  const auto it = item.find(key);
  if (it == item.end() || !it->is_number())
    return Error{where + ": \"" + key + "\" must be a number"};
  const double v = it->get<double>();
  if (!std::isfinite(v)) return Error{where + ": \"" + key + "\" must be finite"};
  return v;
}

}  // namespace

std::string floorPlanToJson(const FloorPlan& plan) {
  json walls = json::array(), corners = json::array(), openings = json::array();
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
  const json doc = {{"format", kFormat},   {"version", 1},   {"frame", "map"},
                    {"units", "m"},        {"walls", walls}, {"corners", corners},
                    {"openings", openings}};
  return doc.dump(1) + "\n";
}

Result<FloorPlan> floorPlanFromJson(const std::string& text, const std::string& origin) {
  const json doc = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) return Error{origin + ": not valid JSON"};
  if (!doc.is_object()) return Error{origin + ": expected an object"};
  const auto format = doc.find("format");
  if (format == doc.end() || !format->is_string() || format->get<std::string>() != kFormat)
    return Error{origin + ": \"format\" must be \"" + std::string(kFormat) + "\""};
  const auto walls = doc.find("walls");
  if (walls == doc.end() || !walls->is_array())
    return Error{origin + ": \"walls\" must be an array"};
  FloorPlan plan;
  std::set<int> ids;
  for (std::size_t i = 0; i < walls->size(); ++i) {
    const json& item = (*walls)[i];
    const std::string where = origin + ": walls[" + std::to_string(i) + "]";
    if (!item.is_object()) return Error{where + ": expected an object"};
    const auto id = item.find("id");
    if (id == item.end() || !id->is_number_integer())
      return Error{where + ": \"id\" must be an integer"};
    Wall w;
    const auto v = id->get<std::int64_t>();
    if (v < 1 || v > 2'000'000'000) return Error{where + ": \"id\" must be in 1 .. 2000000000"};
    w.id = int(v);
    if (!ids.insert(w.id).second)
      return Error{where + ": id " + std::to_string(w.id) + " is used twice"};
    double* targets[] = {&w.a.x(), &w.a.y(), &w.b.x(), &w.b.y()};
    const char* keys[] = {"x1", "y1", "x2", "y2"};
    for (int k = 0; k < 4; ++k) {
      auto value = number(item, keys[k], where);
      if (!value) return value.error();
      *targets[k] = *value;
    }
    if (item.contains("height")) {
      auto h = number(item, "height", where);
      if (!h) return h.error();
      if (*h <= 0) return Error{where + ": \"height\" must be positive"};
      w.height = *h;
    }
    if (item.contains("support")) {
      if (!item["support"].is_number_integer() || item["support"].get<std::int64_t>() < 0 ||
          item["support"].get<std::int64_t>() > 2'000'000'000)
        return Error{where + ": \"support\" must be a whole number >= 0"};
      w.support = int(item["support"].get<std::int64_t>());
    }
    if (item.contains("confidence")) {
      auto c = number(item, "confidence", where);
      if (!c) return c.error();
      w.confidence = std::clamp(*c, 0.0, 1.0);
    }
    plan.walls.push_back(w);
  }
  deriveTopology(plan);
  return plan;
}

Status writeFloorPlanJson(const FloorPlan& plan, const std::string& path) {
  std::ofstream out(path);
  if (!out) return Error{"cannot write " + path};
  out << floorPlanToJson(plan);
  if (!out) return Error{"cannot write " + path};
  return Ok{};
}

Result<FloorPlan> readFloorPlanJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Error{"cannot read " + path};
  std::stringstream text;
  text << in.rdbuf();
  return floorPlanFromJson(text.str(), path);
}

}  // namespace cicerone::modeling
