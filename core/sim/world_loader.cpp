// Reads world files (docs/world-format.md). Parsing walks the JSON with a path of item names so
// that every error can say where it is ("museum.json: walls[3]: ..."). Internally a small
// exception carries the message to parseWorld, which turns it into an Error; nothing escapes.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>

#include "core/sim/procedural_material.h"
#include "core/sim/world.h"

namespace cicerone::sim {
namespace {

using nlohmann::json;

struct WorldFileError {
  std::string message;
};

[[noreturn]] void fail(const std::string& where, const std::string& what) {
  throw WorldFileError{where.empty() ? what : where + ": " + what};
}

std::string itemPath(const std::string& array, size_t i) {
  return array + "[" + std::to_string(i) + "]";
}

const json* member(const json& obj, const char* key) {
  auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

double number(const json& obj, const char* key, double fallback, const std::string& where,
              bool required = false) {
  const json* v = member(obj, key);
  if (!v) {
    if (required) fail(where, std::string("missing \"") + key + "\"");
    return fallback;
  }
  if (!v->is_number()) fail(where, std::string("\"") + key + "\" must be a number");
  const double d = v->get<double>();
  if (!std::isfinite(d)) fail(where, std::string("\"") + key + "\" must be finite");
  return d;
}

std::string text(const json& obj, const char* key, const std::string& fallback,
                 const std::string& where, bool required = false) {
  const json* v = member(obj, key);
  if (!v) {
    if (required) fail(where, std::string("missing \"") + key + "\"");
    return fallback;
  }
  if (!v->is_string()) fail(where, std::string("\"") + key + "\" must be a string");
  return v->get<std::string>();
}

bool flag(const json& obj, const char* key, bool fallback, const std::string& where) {
  const json* v = member(obj, key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(where, std::string("\"") + key + "\" must be true or false");
  return v->get<bool>();
}

Eigen::Vector2d point(const json& v, const std::string& where) {
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
    fail(where, "a point must be [x, y] in metres");
  }
  const Eigen::Vector2d p(v[0].get<double>(), v[1].get<double>());
  if (!p.allFinite()) fail(where, "a point must be finite");
  return p;
}

const json& array(const json& obj, const char* key, const std::string& where, bool required) {
  static const json kEmpty = json::array();
  const json* v = member(obj, key);
  if (!v) {
    if (required) fail(where, std::string("missing \"") + key + "\"");
    return kEmpty;
  }
  if (!v->is_array()) fail(where, std::string("\"") + key + "\" must be an array");
  return *v;
}

void requireObject(const json& v, const std::string& where) {
  if (!v.is_object()) fail(where, "must be an object");
}

/// A pose as {"x", "y", "theta"} (radians) or {"x", "y", "theta_deg"}.
geometry::Pose2 pose(const json& v, const std::string& where) {
  requireObject(v, where);
  const double x = number(v, "x", 0.0, where, true);
  const double y = number(v, "y", 0.0, where, true);
  double theta = number(v, "theta", 0.0, where);
  if (member(v, "theta_deg")) theta = number(v, "theta_deg", 0.0, where) * std::numbers::pi / 180.0;
  return {x, y, theta};
}

Wall readWall(const json& v, const std::string& where) {
  requireObject(v, where);
  Wall w;
  w.id = text(v, "id", "", where, true);
  if (w.id.empty()) fail(where, "\"id\" must not be empty");
  const json& pts = array(v, "polyline", where, true);
  for (size_t i = 0; i < pts.size(); ++i) {
    w.polyline.push_back(point(pts[i], where + ": " + itemPath("polyline", i)));
  }
  if (w.polyline.size() < 2) fail(where, "polyline needs at least 2 points");
  for (size_t i = 0; i + 1 < w.polyline.size(); ++i) {
    if ((w.polyline[i + 1] - w.polyline[i]).norm() < 1e-6) {
      fail(where, "polyline segment " + std::to_string(i) + " has zero length");
    }
  }
  w.height = number(v, "height", w.height, where);
  if (w.height <= 0.0) fail(where, "\"height\" must be positive");
  w.texture = text(v, "texture", w.texture, where);
  if (!isKnownMaterial(w.texture)) fail(where, "unknown texture \"" + w.texture + "\"");
  w.thickness = number(v, "thickness", w.thickness, where);
  if (w.thickness < 0.0) fail(where, "\"thickness\" must not be negative");
  return w;
}

Painting readPainting(const json& v, const std::string& where, const std::vector<Wall>& walls) {
  requireObject(v, where);
  Painting p;
  p.wall_id = text(v, "wall", "", where, true);
  const Wall* wall = nullptr;
  for (const Wall& w : walls) {
    if (w.id == p.wall_id) wall = &w;
  }
  if (!wall) fail(where, "no wall with id \"" + p.wall_id + "\"");
  const double seg = number(v, "segment", 0.0, where);
  const int segments = int(wall->polyline.size()) - 1;
  if (seg != std::floor(seg) || seg < 0 || seg >= segments) {
    fail(where, "\"segment\" must be an integer in [0, " + std::to_string(segments - 1) + "]");
  }
  p.segment = int(seg);
  p.offset = number(v, "offset", p.offset, where);
  p.width = number(v, "width", p.width, where);
  p.height = number(v, "height", p.height, where);
  p.bottom = number(v, "bottom", p.bottom, where);
  if (p.width <= 0.0 || p.height <= 0.0) fail(where, "\"width\" and \"height\" must be positive");
  const double len = (wall->polyline[p.segment + 1] - wall->polyline[p.segment]).norm();
  if (p.offset < 0.0 || p.offset + p.width > len + 1e-6) {
    fail(where, "does not fit on the wall segment (offset + width > " + std::to_string(len) + ")");
  }
  if (p.bottom < 0.0 || p.bottom + p.height > wall->height + 1e-6) {
    fail(where, "does not fit below the top of the wall");
  }
  p.style = text(v, "style", p.style, where);
  if (!isKnownPaintingStyle(p.style)) fail(where, "unknown style \"" + p.style + "\"");
  const double seed = number(v, "seed", 0.0, where);
  if (seed < 0 || seed > 4294967295.0 || seed != std::floor(seed)) {
    fail(where, "\"seed\" must be a non-negative integer");
  }
  p.seed = unsigned(seed);
  p.title = text(v, "title", "", where);
  return p;
}

Obstacle::Kind obstacleKind(const std::string& name, const std::string& where) {
  if (name == "pillar") return Obstacle::Kind::Pillar;
  if (name == "pedestal") return Obstacle::Kind::Pedestal;
  if (name == "chair") return Obstacle::Kind::Chair;
  if (name == "table") return Obstacle::Kind::Table;
  if (name == "easel") return Obstacle::Kind::Easel;
  if (name == "box") return Obstacle::Kind::Box;
  fail(where,
       "unknown kind \"" + name + "\" (expected pillar, pedestal, chair, table, easel or box)");
}

Obstacle readObstacle(const json& v, const std::string& where) {
  requireObject(v, where);
  Obstacle o;
  o.kind = obstacleKind(text(v, "kind", "", where, true), where);
  o.id = text(v, "id", "", where);
  const json* at = member(v, "at");
  if (!at) fail(where, "missing \"at\"");
  const Eigen::Vector2d c = point(*at, where + ": at");
  double theta = number(v, "theta", 0.0, where);
  if (member(v, "theta_deg")) theta = number(v, "theta_deg", 0.0, where) * std::numbers::pi / 180.0;
  o.pose = geometry::Pose2{c.x(), c.y(), theta};
  if (const json* s = member(v, "size")) {
    if (s->is_number()) {
      o.size = Eigen::Vector2d::Constant(s->get<double>());
    } else {
      o.size = point(*s, where + ": size");
    }
  } else if (o.kind == Obstacle::Kind::Pillar) {
    o.size = {0.4, 0.4};
  }
  if (!(o.size.x() > 0.0 && o.size.y() > 0.0)) fail(where, "\"size\" must be positive");
  o.height = number(v, "height", o.height, where);
  if (o.height <= 0.0) fail(where, "\"height\" must be positive");
  o.texture = text(v, "texture", o.texture, where);
  if (!isKnownMaterial(o.texture)) fail(where, "unknown texture \"" + o.texture + "\"");
  return o;
}

CuratorCommand readCuratorCommand(const json& v, const std::string& where) {
  requireObject(v, where);
  CuratorCommand c;
  const std::string kind = text(v, "do", "", where, true);
  if (kind == "follow") c.kind = CuratorCommand::Kind::Follow;
  else if (kind == "node_here") c.kind = CuratorCommand::Kind::NodeHere;
  else if (kind == "node_there") c.kind = CuratorCommand::Kind::NodeThere;
  else if (kind == "quit") c.kind = CuratorCommand::Kind::Quit;
  else fail(where, "\"do\" must be follow, node_here, node_there or quit, not \"" + kind + "\"");
  c.label = text(v, "label", "", where);
  c.category = text(v, "category", c.category, where);
  c.notes = text(v, "notes", "", where);
  c.delay = number(v, "delay", c.delay, where);
  if (c.delay < 0.0) fail(where, "\"delay\" must not be negative");
  return c;
}

Walk readWalk(const json& v, const std::string& where) {
  requireObject(v, where);
  Walk w;
  w.name = text(v, "name", "", where, true);
  w.loop = flag(v, "loop", false, where);
  w.start_delay = number(v, "start_delay", 0.0, where);
  if (w.start_delay < 0.0) fail(where, "\"start_delay\" must not be negative");
  const double default_speed = number(v, "speed", 1.0, where);
  const json& wps = array(v, "waypoints", where, true);
  for (size_t i = 0; i < wps.size(); ++i) {
    const std::string at = where + ": " + itemPath("waypoints", i);
    requireObject(wps[i], at);
    Waypoint wp;
    const json* p = member(wps[i], "at");
    if (!p) fail(at, "missing \"at\"");
    wp.position = point(*p, at + ": at");
    wp.speed = number(wps[i], "speed", default_speed, at);
    if (wp.speed <= 0.0 || wp.speed > 3.0) fail(at, "\"speed\" must be in (0, 3] m/s");
    wp.pause = number(wps[i], "pause", 0.0, at);
    if (wp.pause < 0.0) fail(at, "\"pause\" must not be negative");
    if (const json* c = member(wps[i], "commands")) {
      if (!c->is_array()) fail(at, "\"commands\" must be an array");
      for (size_t k = 0; k < c->size(); ++k)
        wp.commands.push_back(readCuratorCommand((*c)[k], at + ": " + itemPath("commands", k)));
    }
    w.waypoints.push_back(wp);
  }
  if (w.waypoints.empty()) fail(where, "needs at least one waypoint");
  return w;
}

World readWorld(const json& root, const std::string& fallback_name) {
  if (!root.is_object()) fail("", "the top level must be an object");
  World world;
  world.name = text(root, "name", fallback_name, "");
  world.description = text(root, "description", "", "");

  const json& walls = array(root, "walls", "", true);
  std::set<std::string> ids;
  for (size_t i = 0; i < walls.size(); ++i) {
    const std::string where = itemPath("walls", i);
    world.walls.push_back(readWall(walls[i], where));
    if (!ids.insert(world.walls.back().id).second) {
      fail(where, "duplicate wall id \"" + world.walls.back().id + "\"");
    }
  }
  if (world.walls.empty()) fail("walls", "needs at least one wall");

  const json& paintings = array(root, "paintings", "", false);
  for (size_t i = 0; i < paintings.size(); ++i) {
    world.paintings.push_back(readPainting(paintings[i], itemPath("paintings", i), world.walls));
  }
  const json& obstacles = array(root, "obstacles", "", false);
  for (size_t i = 0; i < obstacles.size(); ++i) {
    world.obstacles.push_back(readObstacle(obstacles[i], itemPath("obstacles", i)));
  }
  const json& tours = array(root, "tours", "", false);
  for (size_t i = 0; i < tours.size(); ++i) {
    world.tours.push_back(readWalk(tours[i], itemPath("tours", i)));
  }
  const json& visitors = array(root, "visitors", "", false);
  for (size_t i = 0; i < visitors.size(); ++i) {
    world.visitors.push_back(readWalk(visitors[i], itemPath("visitors", i)));
  }
  const json* start = member(root, "robot_start");
  if (!start) fail("", "missing \"robot_start\"");
  world.robot_start = pose(*start, "robot_start");
  const json* curator = member(root, "curator_start");
  if (!curator) fail("", "missing \"curator_start\"");
  world.curator_start = point(*curator, "curator_start");
  return world;
}

}  // namespace

Result<World> parseWorld(const std::string& json_text, const std::string& origin_name) {
  try {
    json root;
    try {
      root = json::parse(json_text);
    } catch (const json::parse_error& e) {
      return Error{origin_name + ": invalid JSON at byte " + std::to_string(e.byte) + ": " +
                   e.what()};
    }
    const std::string stem = std::filesystem::path(origin_name).stem().string();
    return readWorld(root, stem);
  } catch (const WorldFileError& e) {
    return Error{origin_name + ": " + e.message};
  } catch (const std::exception& e) {  // safety net: a malformed file must never crash the app
    return Error{origin_name + ": " + e.what()};
  }
}

Result<World> loadWorld(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{name + ": cannot open file (" + path + ")"};
  std::ostringstream buf;
  buf << in.rdbuf();
  return parseWorld(buf.str(), name);
}

}  // namespace cicerone::sim
