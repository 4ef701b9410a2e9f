#include <QCommandLineParser>
#include <QTemporaryDir>

#include <chrono>
#include <cstdio>

#include "app/cli/commands.h"
#include "app/cli/input_messages.h"
#include "app/cli/plan_image.h"
#include "app/cli/session_results_cli.h"
#include "core/export/session_cache.h"
#include "core/pipeline/offline_plan.h"
#include "core/geometry/angle.h"
#include "core/io/session_store.h"
#include "core/io/carmen_reader.h"
#include "core/modeling/floor_plan_extractor.h"
#include "core/modeling/id_reconciliation.h"
#include "core/modeling/map_scan.h"
#include "core/modeling/plan_evaluator.h"
#include "core/modeling/plan_json.h"
#include "core/modeling/plan_svg.h"
#include "core/slam/offline_slam.h"
#include "drivers/simulator_source.h"

namespace cicerone::cli {
namespace {

using Clock = std::chrono::steady_clock;

int fail(const std::string& message) {
  std::fprintf(stderr, "floorplan: %s\n", message.c_str());
  return 1;
}

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

int runFloorPlan(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Extracts a vector floor plan (walls, corners, openings) from a SLAM run: over a CARMEN log "
      "(offline SLAM first), or over a guided tour in the simulator (the robot FOLLOWs the "
      "curator, then offline SLAM over the recorded tour; the plan is then scored against the "
      "world's true walls).");
  parser.addHelpOption();
  parser.addOption({"log", "A CARMEN log (.clf, .gz, .bz2).", "file"});
  parser.addOption({"session", "Or a session file (*.cicerone): its journal; the plan is also "
                    "cached in the session.", "file"});
  parser.addOption({"sim", "A simulator world (built-in name or file).", "world"});
  parser.addOption(
      {"tour", "With --sim: the curator's tour (default: the world's first).", "name"});
  parser.addOption({"out", "The plan as JSON (walls id, x1, y1, x2, y2, height, support; corners).",
                    "plan.json"});
  parser.addOption({"svg", "The plan as an SVG drawing with a scale bar.", "plan.svg"});
  parser.addOption({"png", "The same drawing as a PNG.", "plan.png"});
  parser.addOption({"truth",
                    "With --log: score the plan against this simulator world's walls (a "
                    "tour recorded with 'simulate --follow --record').",
                    "world"});
  parser.addOption({"previous",
                    "A plan.json of an earlier run: walls that are still there keep "
                    "their ids (so edits made on that plan still apply).",
                    "plan.json"});
  parser.addOption({"no-grid", "Do not use the occupancy grid (people filter, door test)."});
  parser.addOption(
      {"close-gap", "Gaps in a wall narrower than this are closed (m, default 0.7).", "m"});
  parser.addOption({"set",
                    "Sets one extraction option, as key=value (keys as printed); repeatable.",
                    "key=value"});
  parser.process(args);
  if (int(parser.isSet("log")) + int(parser.isSet("sim")) + int(parser.isSet("session")) != 1) {
    std::fprintf(stderr, "floorplan: give one of --log FILE, --session FILE or --sim WORLD\n");
    return 2;
  }
  if (!parser.isSet("out")) {
    std::fprintf(stderr, "floorplan: --out plan.json is required\n");
    return 2;
  }
  modeling::ExtractionOptions options;
  if (parser.isSet("close-gap")) {
    bool ok = false;
    options.walls.close_gap = parser.value("close-gap").toDouble(&ok);
    if (!ok || options.walls.close_gap < 0) return fail("--close-gap: expected a length in metres");
  }
  for (const QString& kv : parser.values("set")) {
    const int eq = kv.indexOf('=');
    if (eq <= 0 || !modeling::setOption(options, kv.left(eq).trimmed().toStdString(),
                                        kv.mid(eq + 1).trimmed().toStdString()))
      return fail("--set: unknown option or bad value in '" + kv.toStdString() + "'");
  }
  std::printf("extraction settings:\n%s", modeling::toString(options).c_str());

  // The scans: a log as it is, or a guided tour in the simulator recorded as a log.
  std::optional<sim::World> world;
  if (parser.isSet("truth")) {
    auto loaded = drivers::loadWorldByName(parser.value("truth").toStdString());
    if (!loaded) return fail(loaded.error().message);
    world = std::move(loaded.value());
  }
  QTemporaryDir scratch;
  QString log_path = parser.value("log");
  std::string source = log_path.toStdString();
  if (parser.isSet("sim")) {
    auto loaded = drivers::loadWorldByName(parser.value("sim").toStdString());
    if (!loaded) return fail(loaded.error().message);
    world = std::move(loaded.value());
    if (!scratch.isValid()) return fail("cannot create a temporary directory");
    log_path = scratch.filePath("tour.clf");
    QStringList simulate{"simulate", "--world",  parser.value("sim"),
                         "--follow", "--record", log_path};
    if (parser.isSet("tour")) simulate << "--tour" << parser.value("tour");
    std::printf("guided tour:\n");
    if (const int code = runSimulate(simulate); code != 0) return code;
    source =
        world->name + (parser.isSet("tour") ? ", tour " + parser.value("tour").toStdString() : "");
  }

  auto t = Clock::now();
  const bool from_session = parser.isSet("session");
  if (from_session) source = parser.value("session").toStdString();
  auto log = from_session ? readSessionMessages(source) : readLogMessages(log_path.toStdString());
  if (!log) return fail(log.error().message);
  for (const auto& issue : log->issues) std::fprintf(stderr, "%s\n", issue.c_str());
  // A session's results live in its live map's frame; the offline map starts from its own
  // anchor (they differ by centimetres). The plan, and the trajectory it was extracted from, are
  // moved into the session's frame so that they fit its nodes and images.
  std::vector<exporting::TrajectoryPose> live;
  if (from_session) {
    auto session = sessionResults(source, false, "floorplan");
    if (!session) return fail(session.error().message);
    live = session->trajectory;
  }
  const auto offline = pipeline::offlinePlan(log->messages, live, options, {}, {}, !parser.isSet("no-grid"));
  const auto& slam = offline.slam;
  std::printf("slam:             %zu scans, %zu loop closures, %.2f s (reading and extraction included)\n",
              slam.report.scans, slam.report.graph.loop_closures, since(t));
  modeling::FloorPlan plan = offline.plan;
  const modeling::ExtractionReport& report = offline.extraction;
  const double extraction_seconds = report.seconds;
  std::vector<exporting::TrajectoryPose> refined;
  if (from_session && offline.frame) {
    refined = offline.trajectory;
    const auto& change = *offline.frame;
    std::printf("frame:            offline map moved into the session's by (%.3f m, %.3f m, %.3f deg); "
                "%d poses agree to %.3f m rms\n",
                change.T_to_from.x(), change.T_to_from.y(), geometry::radToDeg(change.T_to_from.theta()), change.poses,
                change.rms);
  } else if (from_session) {
    std::printf("frame:            the session has no trajectory to fit; the plan stays in the offline map's frame\n");
  }
  if (parser.isSet("previous")) {
    auto previous = modeling::readFloorPlanJson(parser.value("previous").toStdString());
    if (!previous) return fail(previous.error().message);
    const int kept = modeling::reconcileIds(*previous, plan, {}, options.topology);
    std::printf("ids:              %d of %zu walls kept their id from %s\n", kept,
                plan.walls.size(), qPrintable(parser.value("previous")));
  }
  std::printf("extraction:       %s", report.toString().c_str());
  std::printf("extraction time:  %.3f s\n", extraction_seconds);
  std::printf("plan:             %zu walls, %zu corners, %zu openings\n", plan.walls.size(),
              plan.corners.size(), plan.openings.size());

  if (world) {
    // The SLAM map frame starts at the robot's start pose in the world. A true wall counts as
    // observed where the map is sure of an occupied cell within one cell of it.
    const geometry::Pose2 T_map_world = world->robot_start.inverse();
    const slam::ProbabilityGrid& grid = slam.map;
    const float sure = options.dynamic.min_probability;
    auto observed = [&](const Eigen::Vector2d& p_world) {
      const Eigen::Array2i c = grid.cellIndex(T_map_world * p_world);
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (grid.probabilityOr(c + Eigen::Array2i(dx, dy), 0.0f) >= sure) return true;
      return false;
    };
    const auto evaluation = modeling::evaluatePlan(
        modeling::transformPlan(plan, world->robot_start), world->wallSegments(), {}, observed);
    std::printf("against the truth:\n%s", evaluation.toString().c_str());
    for (const auto& r : evaluation.recovery)
      if (r.fraction < 0.95)
        std::printf(
            "  true wall segment %d (%.2f m): %.1f %% recovered; %.2f m observed, %.1f %% of it\n",
            r.segment, r.length, 100 * r.fraction, r.observed_length, 100 * r.observed_fraction);
  }

  if (auto s = modeling::writeFloorPlanJson(plan, parser.value("out").toStdString()); !s)
    return fail(s.error().message);
  if (from_session) {
    // The computed plan goes into the session's cache; the curator's edits stay on top of it.
    auto store = io::SessionStore::open(source);
    if (!store) return fail(store.error().message);
    if (auto s = exporting::saveComputedPlan(**store, plan, refined, (*store)->lastSeq()); !s)
      return fail(s.error().message);
    std::printf("session:          plan cached in %s\n", source.c_str());
  }
  const std::string title = "Cicerone floor plan: " + source;
  if (parser.isSet("svg"))
    if (auto s =
            modeling::writeFloorPlanSvg(plan, parser.value("svg").toStdString(), {.title = title});
        !s)
      return fail(s.error().message);
  if (parser.isSet("png") &&
      !writeFloorPlanPng(plan, parser.value("png"), QString::fromStdString(title)))
    return fail("cannot write " + parser.value("png").toStdString());
  return 0;
}

}  // namespace cicerone::cli
