#include "core/modeling/plan_edit_json.h"

#include <nlohmann/json.hpp>

#include "core/common/json_fields.h"
#include "core/common/overloaded.h"

namespace cicerone::modeling {
namespace {

using Json = nlohmann::json;

constexpr const char* kFormat = "cicerone-plan-edits";
constexpr int kVersion = 1;
constexpr int kMaxWallId = 2'000'000'000;  // as in plan.json

Json editToJson(const PlanEdit& edit) {
  return std::visit(
      Overloaded{
          [](const edit::MoveEndpoint& e) -> Json {
            return {{"edit", "move_endpoint"},
                    {"wall", e.wall},
                    {"end", e.end == WallEnd::A ? "a" : "b"},
                    {"x", e.position.x()},
                    {"y", e.position.y()},
                    {"with_connected", e.with_connected}};
          },
          [](const edit::SplitWall& e) -> Json {
            return {{"edit", "split"}, {"wall", e.wall},         {"x", e.at.x()},
                    {"y", e.at.y()},   {"first_id", e.first_id}, {"second_id", e.second_id}};
          },
          [](const edit::MergeWalls& e) -> Json {
            return {{"edit", "merge"}, {"first", e.first}, {"second", e.second}};
          },
          [](const edit::DeleteWall& e) -> Json {
            return {{"edit", "delete"}, {"wall", e.wall}};
          },
          [](const edit::AddWall& e) -> Json {
            return {{"edit", "add"}, {"id", e.id},    {"x1", e.a.x()},     {"y1", e.a.y()},
                    {"x2", e.b.x()}, {"y2", e.b.y()}, {"height", e.height}};
          },
          [](const edit::SetHeight& e) -> Json {
            return {{"edit", "set_height"}, {"wall", e.wall}, {"height", e.height}};
          },
      },
      edit);
}

PlanEdit editFromJson(const json::Fields& item) {
  const std::string kind = item.string("edit");
  auto id = [&](const char* key) { return item.integer(key, 1, kMaxWallId); };
  auto point = [&](const char* x, const char* y) {
    return Eigen::Vector2d(item.number(x), item.number(y));
  };
  if (kind == "move_endpoint") {
    edit::MoveEndpoint e;
    e.wall = id("wall");
    const std::string end = item.string("end");
    if (end != "a" && end != "b") item.fail("\"end\" must be \"a\" or \"b\"");
    e.end = end == "a" ? WallEnd::A : WallEnd::B;
    e.position = point("x", "y");
    e.with_connected = item.boolean("with_connected");
    return e;
  }
  if (kind == "split") {
    edit::SplitWall e;
    e.wall = id("wall");
    e.at = point("x", "y");
    e.first_id = id("first_id");
    e.second_id = id("second_id");
    return e;
  }
  if (kind == "merge") return edit::MergeWalls{id("first"), id("second")};
  if (kind == "delete") return edit::DeleteWall{id("wall")};
  if (kind == "add") {
    edit::AddWall e;
    e.id = id("id");
    e.a = point("x1", "y1");
    e.b = point("x2", "y2");
    e.height = item.number("height");
    return e;
  }
  if (kind == "set_height") return edit::SetHeight{id("wall"), item.number("height")};
  item.fail("\"edit\" \"" + kind +
            "\" is unknown (move_endpoint, split, merge, delete, add, set_height)");
}

}  // namespace

std::string planEditToJson(const PlanEdit& edit) { return editToJson(edit).dump(); }

std::string planEditsToJson(const std::vector<PlanEdit>& edits) {
  Json items = Json::array();
  for (const auto& e : edits) items.push_back(editToJson(e));
  return json::listDocument(kFormat, kVersion, "edits", std::move(items));
}

Result<PlanEdit> planEditFromJson(const std::string& text, const std::string& origin) {
  return json::decode(text, origin,
                      [&](const Json& value) { return editFromJson(json::Fields(value, origin)); });
}

Result<std::vector<PlanEdit>> planEditsFromJson(const std::string& text,
                                                const std::string& origin) {
  return json::decodeList(text, origin, kFormat, kVersion, "edits", editFromJson);
}

}  // namespace cicerone::modeling
