#include <QCommandLineParser>
#include <QFile>
#include <QJsonDocument>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>

#include "app/cli/follow_report.h"
#include "app/cli/completion_report.h"
#include "app/cli/ham_report.h"

#include "app/cli/commands.h"
#include "app/curator_script.h"
#include "app/simulator_options_cli.h"
#include "core/export/session_cache.h"
#include "core/pipeline/engine.h"
#include "core/pipeline/session_recorder.h"
#include "core/slam/slam_map_view.h"
#include "core/topology/session_evaluator.h"
#include "drivers/simulator_source.h"

namespace cicerone::cli {
namespace {

/// s a scripted curator stands after asking for a node: the look-around takes about 12 s.
constexpr double kCuratorWaitsForLookAround = 15.0;
/// s of simulated time the completion drive may take before it is stopped (a 30-node museum
/// tour needs about 10 minutes: 60 m at 0.3 m/s and a 15 s look-around per node).
constexpr double kCompletionTimeLimit = 1800.0;

/// --session: the simulated session recorded as it runs, its results cached every few seconds.
class SessionSaving {
 public:
  /// False (and a message) when the file cannot be made.
  bool open(const QString& path, const std::string& title, pipeline::Engine& engine) {
    if (path.isEmpty()) return true;
    auto recorder = pipeline::SessionRecorder::create(path.toStdString(), {{"title", title}, {"source", "simulator"}});
    if (!recorder.ok()) {
      std::fprintf(stderr, "simulate: %s\n", recorder.error().message.c_str());
      return false;
    }
    recorder_ = std::move(*recorder);
    engine.setJournal(recorder_->journal());
    title_ = title;
    last_ = std::chrono::steady_clock::now();
    return true;
  }
  /// Caches the results if the last cache is older than `every` seconds (wall time).
  void maybeSave(const pipeline::Engine& engine, double every = 2.0) {
    if (!recorder_) return;
    const auto now = std::chrono::steady_clock::now();
    if (progress_ && std::chrono::duration<double>(now - last_progress_).count() >= 0.1) {
      // For the crash test: what had been handed to the journal, and when.
      const auto st = recorder_->journalStats();
      std::printf("journal queued %llu committed %llu\n", st.queued, st.records);
      std::fflush(stdout);
      last_progress_ = now;
    }
    if (std::chrono::duration<double>(now - last_).count() < every) return;
    last_ = now;
    save(engine);
  }
  void finish(const pipeline::Engine& engine) {
    if (!recorder_) return;
    recorder_->flush();  // the last cache covers the whole journal
    save(engine);
    const auto st = recorder_->journalStats();
    std::printf("session:          %s (%llu records, %.1f MB)\n", recorder_->path().c_str(), st.records,
                double(st.bytes) / 1e6);
  }

 private:
  void save(const pipeline::Engine& engine) {
    // What the journal held before the snapshot: the cache never claims records it has not seen.
    const std::int64_t covered = recorder_->store().lastSeq();
    const auto snapshot = engine.latestSnapshot();
    if (!snapshot || !snapshot->slam) return;
    auto results = exporting::resultsFromSlam(*snapshot->slam);
    if (const auto computed = engine.computedTopology()) results.topology = *computed;
    results.title = title_;
    if (auto s = recorder_->saveResults(results, covered); !s)
      std::fprintf(stderr, "simulate: %s\n", s.error().message.c_str());
  }
  std::unique_ptr<pipeline::SessionRecorder> recorder_;
  std::string title_;
  std::chrono::steady_clock::time_point last_progress_;

 public:
  bool progress_ = false;  ///< --journal-progress

 private:
  std::chrono::steady_clock::time_point last_;
};

void writeTraceRow(std::FILE* trace, const sensors::GroundTruth& truth, const people::FollowStatus& status,
                   const people::PeopleFrame* frame, const sensors::LaserScan* scan) {
  const sensors::GroundTruth::Person* curator = nullptr;
  for (const auto& p : truth.people)
    if (p.is_curator) curator = &p;
  // The tracked target's distance from the true curator (map frame via the true robot pose).
  double error = -1.0;
  int seen = 0;
  if (frame && scan) {
    for (const auto& p : frame->people) seen += p.seen ? 1 : 0;
    if (const auto* target = frame->find(status.target_id); target && curator)
      error = ((truth.robot * scan->T_base_laser) * target->position_laser - curator->position).norm();
  }
  std::fprintf(trace, "%.2f,%.3f,%.3f,%.4f,%.3f,%.3f,%s,%d,%.3f,%.3f,%d,%.3f\n", truth.timestamp,
               truth.robot.x(), truth.robot.y(), truth.robot.theta(), curator ? curator->position.x() : 0.0,
               curator ? curator->position.y() : 0.0, people::followStateName(status.state), status.target_id,
               status.distance, status.bearing, seen, error);
}

/// A whole guided tour with FOLLOW, stepped in lock-step with the engine (every message is
/// processed before the simulator steps on), so a run is deterministic and as fast as the CPU.
/// What `simulate --follow` was asked for, beside the world and the simulator's options.
struct FollowTourRequest {
  double duration = 1800.0;  ///< simulated seconds at most
  double follow_distance = 1.5;
  bool ham = false;       ///< a guided session (nodes, QUIT)
  bool complete = false;  ///< with ham: map completion after the tour
  bool lone_leg_model = false;
  bool journal_progress = false;
  QString report_path, record_path, session_path, trace_path;
  QString slam_out_path;  ///< with ham: the live SLAM trajectory at the end
};

/// --slam-out: the live SLAM trajectory as the session ends, one line per pose-graph node,
/// `timestamp x y theta` in the map frame (as `slam --out`, but nodes only, not every scan).
bool writeLiveTrajectory(const QString& path, const pipeline::Engine& engine) {
  const auto snapshot = engine.latestSnapshot();
  std::FILE* f = std::fopen(qPrintable(path), "w");
  if (!f) {
    std::fprintf(stderr, "simulate: cannot write %s\n", qPrintable(path));
    return false;
  }
  if (snapshot && snapshot->slam) {
    const auto& view = *snapshot->slam;
    for (std::size_t i = 0; i < view.trajectory.size(); ++i)
      std::fprintf(f, "%.6f %.6f %.6f %.6f\n", view.trajectory_stamps[i], view.trajectory[i].x(),
                   view.trajectory[i].y(), view.trajectory[i].theta());
    const auto& g = view.graph;
    std::printf("live SLAM:        %zu nodes, %zu submaps, %zu loop closures (%zu inter-submap "
                "constraints, %zu switched off), %zu optimisations\n",
                g.nodes, g.submaps, g.loop_closures, g.inter_constraints, g.rejected_constraints,
                g.optimizations);
  }
  std::fclose(f);
  return true;
}

int runFollowTour(sim::World world, sim::SimulatorOptions options, const FollowTourRequest& request) {
  const double duration = request.duration;
  const bool ham = request.ham, complete = request.complete;
  const QString& record_path = request.record_path;
  const QString& trace_path = request.trace_path;
  const QString& report_path = request.report_path;
  // --record: the tour as a CARMEN log (FLASER + ODOM) and the people's true legs beside it.
  std::FILE* log = nullptr;
  std::FILE* truth_csv = nullptr;
  if (!record_path.isEmpty()) {
    log = std::fopen(qPrintable(record_path), "w");
    truth_csv = std::fopen(qPrintable(record_path + ".truth.csv"), "w");
    if (!log || !truth_csv) {
      std::fprintf(stderr, "simulate: cannot write %s\n", qPrintable(record_path));
      return 1;
    }
    std::fprintf(log, "# Cicerone simulator recording: world %s; people in %s.truth.csv\n",
                 world.name.c_str(), qPrintable(record_path));
    std::fprintf(truth_csv, "timestamp,person_id,x,y,left_x,left_y,right_x,right_y\n");
  }
  // --trace: one CSV row per ground-truth step, to see why FOLLOW did what it did.
  std::FILE* trace = nullptr;
  if (!trace_path.isEmpty()) {
    trace = std::fopen(qPrintable(trace_path), "w");
    if (!trace) {
      std::fprintf(stderr, "simulate: cannot write %s\n", qPrintable(trace_path));
      return 1;
    }
    std::fprintf(trace, "t,robot_x,robot_y,robot_theta,curator_x,curator_y,state,target,distance,bearing,"
                        "people_seen,curator_track_error\n");
  }
  geometry::Pose2 odometry_pose;
  pipeline::EngineOptions engine_options;
  engine_options.mapping_overflow = pipeline::OverflowPolicy::Block;
  engine_options.slam_enabled = ham;  // the nodes hang on the SLAM trajectory
  engine_options.slam.repeatable_live = true;  // lock-step: the same seed, the same map
  engine_options.watchdog_seconds = 0.0;       // the simulated world waits for the engine
  engine_options.tracking.follow.distance = request.follow_distance;
  engine_options.tracking.follow.robot_radius = options.robot.radius;
  engine_options.tracking.tracker.lone_leg_model = request.lone_leg_model;
  pipeline::Engine engine(engine_options);
  SessionSaving session;
  session.progress_ = request.journal_progress;
  if (!session.open(request.session_path, world.name + (options.tour.empty() ? "" : ", tour " + options.tour), engine))
    return 1;
  std::mutex command_mutex;
  std::optional<sensors::VelocityCommand> command;
  engine.setCommandListener([&](const sensors::VelocityCommand& c) {
    std::lock_guard lock(command_mutex);
    command = c;
  });
  const std::string world_name = world.name;
  FollowReport report(world, options.robot.radius);
  CompletionReport completion_report(world, options.robot.radius);
  // SLAM's map frame is the robot's start pose: the report aligns with that known pose only.
  topology::SessionEvaluator session_truth(world.robot_start);
  int commands_said = 0;
  sim::Simulator simulator(std::move(world), options);
  engine.start();
  engine.setFollow(true);
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<sensors::Message> out;
  double finished_at = -1.0;
  bool completing = false;  // the FOLLOW report ends with the tour
  // One simulator step through the engine, in lock-step; the step's ground truth, if any.
  auto step = [&]() -> std::optional<sensors::GroundTruth> {
    {
      std::lock_guard lock(command_mutex);
      if (command) simulator.setCommand(*command);
      command.reset();
    }
    out.clear();
    simulator.step(out);
    std::optional<sensors::GroundTruth> truth;
    const sensors::LaserScan* recorded = nullptr;
    for (auto& m : out) {
      if (auto* g = std::get_if<sensors::GroundTruth>(&m)) truth = *g;
      if (auto* od = std::get_if<sensors::Odometry>(&m)) {
        odometry_pose = od->pose;
        if (log)
          std::fprintf(log, "ODOM %.6f %.6f %.6f %.6f %.6f 0 %.6f sim %.6f\n", od->pose.x(),
                       od->pose.y(), od->pose.theta(), od->linear_velocity, od->angular_velocity,
                       od->timestamp, od->timestamp);
      }
      if (auto* s = std::get_if<sensors::LaserScan>(&m); s && log) {
        const geometry::Pose2 laser = odometry_pose * s->T_base_laser;
        std::fprintf(log, "FLASER %zu", s->ranges.size());
        for (float r : s->ranges) std::fprintf(log, " %.3f", std::isfinite(r) ? double(r) : 0.0);
        std::fprintf(log, " %.6f %.6f %.6f %.6f %.6f %.6f %.6f sim %.6f\n", laser.x(), laser.y(),
                     laser.theta(), odometry_pose.x(), odometry_pose.y(), odometry_pose.theta(),
                     s->timestamp, s->timestamp);
        recorded = s;
      }
    }
    if (truth_csv && truth && recorded) {
      const geometry::Pose2 T_laser_map = (truth->robot * recorded->T_base_laser).inverse();
      for (const auto& p : truth->people) {
        const Eigen::Vector2d c = T_laser_map * p.position, l = T_laser_map * p.left_leg,
                              r = T_laser_map * p.right_leg;
        std::fprintf(truth_csv, "%.6f,%d,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", recorded->timestamp,
                     p.id, c.x(), c.y(), l.x(), l.y(), r.x(), r.y());
      }
    }
    for (auto& m : out) {
      engine.push(std::move(m));
    }
    if (!out.empty()) engine.flush();
    for (const auto& c : simulator.takeCuratorCommands()) {
      // Without --ham her tour's node commands are not said; FOLLOW and the drive pad (when she
      // comes back for the robot) always are.
      using Kind = sim::CuratorCommand::Kind;
      if (!ham && c.kind != Kind::Follow && c.kind != Kind::TurnRobot) continue;
      const sensors::GroundTruth now = simulator.groundTruth();
      const bool pad_held_already = engine.followStatus().state == people::FollowState::Off;
      app_cli::sayToEngine(c, engine, &now);
      if (c.kind == Kind::Follow) {
        std::printf("t=%7.2f s  the curator came back for the robot: FOLLOW again\n", simulator.time());
      } else if (c.kind == Kind::TurnRobot) {
        if (!pad_held_already)
          std::printf("t=%7.2f s  the curator turns the robot towards her with the drive pad\n", simulator.time());
      } else {
        ++commands_said;
      }
    }
    if (ham) {
      for (const auto& message : engine.takeGuidanceMessages())
        std::printf("t=%7.2f s  guidance: %s\n", simulator.time(), message.c_str());
      if (truth) session_truth.add(*truth);
    }
    if (truth && !completing) {
      const auto frame = engine.latestPeople();
      const auto scan = engine.latestScan();
      const bool same_time = frame && scan && std::abs(frame->timestamp - truth->timestamp) < 1e-6;
      report.add(*truth, engine.followStatus(), same_time ? frame.get() : nullptr,
                 same_time ? scan.get() : nullptr);
      if (trace) writeTraceRow(trace, *truth, engine.followStatus(), same_time ? frame.get() : nullptr,
                               same_time ? scan.get() : nullptr);
    }
    if (truth && completing && trace) {
      // The completion drive: the state column names its phase and the stop under way.
      const auto c = engine.completionStatus();
      std::fprintf(trace, "%.2f,%.3f,%.3f,%.4f,0,0,completion %s,%d,0,0,0,-1\n", truth->timestamp,
                   truth->robot.x(), truth->robot.y(), truth->robot.theta(),
                   pipeline::completionPhaseName(c.phase), c.stop);
    }
    session.maybeSave(engine);
    return truth;
  };
  while (simulator.time() < duration) {
    step();
    if (simulator.tourFinished() && finished_at < 0) finished_at = simulator.time();
    if (finished_at >= 0 && simulator.time() > finished_at + 5.0) break;  // she has arrived
  }
  if (ham) engine.quitGuidance();  // a tour without QUIT ends the guidance when she is done
  // --complete: the robot drives back to its R-nodes alone for their 8 views.
  if (complete) {
    engine.flush();
    step();  // the QUIT reaches the guidance on a scan
    engine.startCompletion();
    completing = true;
    const double until = simulator.time() + kCompletionTimeLimit;
    while (simulator.time() < until) {
      const auto truth = step();
      if (truth) completion_report.add(*truth);
      if (!engine.completionStatus().active()) break;
    }
    if (engine.completionStatus().active()) engine.stopCompletion();
    // The last look-around's views reach the map on the next scans.
    for (const double end = simulator.time() + 1.0; simulator.time() < end;) step();
  }
  engine.flush();
  if (!request.slam_out_path.isEmpty() && !writeLiveTrajectory(request.slam_out_path, engine)) return 1;
  const auto completion_status = engine.completionStatus();
  const auto topology = engine.topology();
  session.finish(engine);
  engine.stop();
  if (log) std::fclose(log);
  if (trace) std::fclose(trace);
  if (truth_csv) std::fclose(truth_csv);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  QJsonObject json = report.toJson(wall, finished_at >= 0);
  json["curator_comebacks"] = simulator.curatorComebacks();
  topology::SessionEvaluation evaluation;
  if (ham) {
    evaluation = session_truth.evaluate(*topology);
    const QJsonObject ham_json = hamReportJson(evaluation, topology::RNodeOptions{});
    for (auto it = ham_json.begin(); it != ham_json.end(); ++it) json[it.key()] = it.value();
    json["curator_commands"] = commands_said;
    if (complete) json["completion"] = completion_report.toJson(completion_status, evaluation);
  }
  std::printf("world:            %s, tour %s\n", world_name.c_str(),
              options.tour.empty() ? "(first)" : options.tour.c_str());
  std::printf("simulated time:   %.1f s (%s), wall %.1f s\n", simulator.time(),
              finished_at >= 0 ? "tour finished" : "tour NOT finished", wall);
  std::printf("%s", report.summary().c_str());
  std::printf("curator came back: %d times for a robot that had lost her\n", simulator.curatorComebacks());
  if (ham) std::printf("curator commands: %d\n%s", commands_said, hamSummary(evaluation).c_str());
  if (complete) std::printf("%s", completion_report.summary(completion_status, evaluation).c_str());
  if (!report_path.isEmpty()) {
    QFile f(report_path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
      std::fprintf(stderr, "simulate: cannot write %s\n", qPrintable(report_path));
      return 1;
    }
    f.write(QJsonDocument(json).toJson());
    std::printf("report:           %s\n", qPrintable(report_path));
  }
  return 0;
}

}  // namespace

int runSimulate(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription("Runs the simulator headless through the engine.");
  parser.addHelpOption();
  app_cli::addSimulatorOptions(parser);
  parser.addOption({"duration", "Simulated seconds (default: 60; with --follow: the whole tour, "
                    "at most 1800).", "s", "60"});
  parser.addOption({"follow", "FOLLOW the curator through her tour (headless, lock-step)."});
  parser.addOption({"ham", "A guided session: FOLLOW her tour and carry out the commands its "
                    "script gives (nodes HERE/THERE with labels, QUIT); the report holds every "
                    "node against the truth. Implies --follow."});
  parser.addOption({"complete", "With --ham: after the tour, the robot drives back to every "
                    "R-node by itself (map completion) and takes its 8 views there."});
  parser.addOption({"report", "With --follow: write the tour's report (JSON) to this file.", "file"});
  parser.addOption({"record", "With --follow: also write the tour as a CARMEN log (FLASER, ODOM) "
                    "with the people's true positions in FILE.truth.csv.", "file"});
  parser.addOption({"session", "Record the session into this new file (*.cicerone): the sensor "
                    "journal, the curator's commands and the cached map.", "file"});
  parser.addOption({"journal-progress", "With --session: print what the journal has taken every "
                    "0.1 s (for the crash test)."});
  parser.addOption({"trace", "With --follow: write one CSV row per ground-truth step (robot and "
                    "curator, FOLLOW's state and target, the target's distance from the true curator).",
                    "file"});
  parser.addOption({"curator-returns", "With --follow: a curator who has waited this long (s) for "
                    "a robot that lost her walks back in front of it and presses FOLLOW again "
                    "(0 = she waits for ever).", "s", "20"});
  parser.addOption({"distance", "With --follow: distance kept to the curator (1-2.5 m).", "m", "1.5"});
  parser.addOption({"curator-waits", "With --follow: the curator waits while the robot is farther "
                    "than this behind her (m; 0 = never).", "m", "2.3"});
  parser.addOption({"lone-leg-model", "With --follow: the people tracker's lone-leg model "
                    "(PeopleTrackerOptions::lone_leg_model)."});
  parser.addOption({"slam-out", "With --ham: write the live SLAM trajectory as the session ends "
                    "(one line per pose-graph node: timestamp x y theta, map frame).", "file"});
  parser.process(args);
  auto options = app_cli::simulatorOptionsFrom(parser);
  auto speed = app_cli::speedFrom(parser, 0.0);
  bool ok = false;
  const double duration = parser.value("duration").toDouble(&ok);
  if (!options || !speed || !ok || duration <= 0) {
    std::fprintf(stderr, "simulate: %s\n",
                 !options ? options.error().message.c_str()
                 : !speed ? speed.error().message.c_str()
                          : "--duration: expected a positive number of seconds");
    return 2;
  }
  auto world = drivers::loadWorldByName(app_cli::worldFrom(parser).toStdString());
  if (!world) {
    std::fprintf(stderr, "simulate: %s\n", world.error().message.c_str());
    return 1;
  }
  const bool ham = parser.isSet("ham");
  if (ham) {
    if (auto problem = app_cli::checkTourCommands(*world, options->tour)) {
      std::fprintf(stderr, "simulate: %s\n", problem->c_str());
      return 1;
    }
  }
  if (parser.isSet("follow") || ham) {
    auto o = options.value();
    // FOLLOW needs no camera, and it is costly; a guided session needs it for the look-around's
    // views at each U-node (2 Hz is enough: the robot stands still for each picture).
    if (!parser.isSet("camera-rate")) {
      o.camera.enabled = ham;
      o.camera.rate_hz = 2.0;
    }
    o.curator_waits_beyond = parser.value("curator-waits").toDouble();
    o.curator_returns_after = parser.value("curator-returns").toDouble();
    if (ham) o.curator_waits_for_look_around = kCuratorWaitsForLookAround;
    if (!o.tour.empty() && !world->findTour(o.tour)) {
      std::fprintf(stderr, "simulate: no tour named '%s' in %s\n", o.tour.c_str(),
                   world->name.c_str());
      return 1;
    }
    FollowTourRequest request;
    request.duration = parser.isSet("duration") ? duration : 1800.0;
    request.follow_distance = parser.value("distance").toDouble();
    request.ham = ham;
    request.complete = ham && parser.isSet("complete");
    request.lone_leg_model = parser.isSet("lone-leg-model");
    request.journal_progress = parser.isSet("journal-progress");
    request.report_path = parser.value("report");
    request.record_path = parser.value("record");
    request.session_path = parser.value("session");
    request.trace_path = parser.value("trace");
    request.slam_out_path = ham ? parser.value("slam-out") : QString();
    return runFollowTour(std::move(world.value()), o, request);
  }
  pipeline::EngineOptions engine_options;
  engine_options.mapping_overflow = pipeline::OverflowPolicy::Block;
  engine_options.slam_enabled = parser.isSet("session");  // a saved session has its map
  pipeline::Engine engine(engine_options);
  SessionSaving session;
  session.progress_ = parser.isSet("journal-progress");
  if (!session.open(parser.value("session"), world->name, engine)) return 1;
  drivers::SimulatorSource source(std::move(world.value()), options.value(), duration);
  engine.setCommandListener([&source](const sensors::VelocityCommand& c) { source.sendCommand(c); });
  engine.start();
  const auto t0 = std::chrono::steady_clock::now();
  source.setSpeed(*speed);
  source.start([&engine](sensors::Message&& m) { engine.push(std::move(m)); });
  while (!source.status().finished) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    session.maybeSave(engine);
  }
  source.waitUntilFinished();
  engine.flush();
  session.finish(engine);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto st = engine.stats();
  engine.stop();
  std::printf("world:            %s\n", source.world().name.c_str());
  std::printf("simulated time:   %.2f s\n", duration);
  for (const auto& t : st.topics)
    if (t.count) std::printf("%-17s %llu messages (%.1f Hz)\n", (t.name + ":").c_str(), t.count, t.rate_hz);
  std::printf("wall time:        %.3f s (%.1fx real time)\n", wall, wall > 0 ? duration / wall : 0.0);
  return 0;
}

}  // namespace cicerone::cli
