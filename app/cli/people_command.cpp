// cicerone-cli people: leg detection and people tracking over a CARMEN log.
#include <QCommandLineParser>
#include <QFile>
#include <QTextStream>
#include <chrono>
#include <cstdio>
#include <deque>
#include <map>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "core/io/carmen_reader.h"
#include "core/io/line_source.h"
#include "core/people/offline_tracks.h"
#include "core/people/people_tracker.h"
#include "core/people/tracking_evaluator.h"

namespace cicerone::cli {
namespace {

/// The ipc_timestamp field exactly as written: the third token from the end of the line.
std::string ipcTimestampText(std::string_view line) {
  std::vector<std::string_view> tokens;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens.size() >= 3 ? std::string(tokens[tokens.size() - 3]) : std::string();
}

/// Ground truth side-car (written by `simulate --follow --record`): per scan timestamp, people
/// in the laser frame: timestamp,person_id,x,y,left_x,left_y,right_x,right_y.
std::map<std::string, sensors::GroundTruth> readTruth(const QString& path, bool& ok) {
  std::map<std::string, sensors::GroundTruth> out;
  QFile f(path);
  ok = f.open(QIODevice::ReadOnly | QIODevice::Text);
  if (!ok) return out;
  QTextStream in(&f);
  in.readLine();  // header
  while (!in.atEnd()) {
    const QStringList c = in.readLine().split(',');
    if (c.size() < 8) continue;
    auto& g = out[c[0].toStdString()];
    sensors::GroundTruth::Person p;
    p.id = c[1].toInt();
    p.is_curator = p.id == 0;
    p.position = {c[2].toDouble(), c[3].toDouble()};
    p.left_leg = {c[4].toDouble(), c[5].toDouble()};
    p.right_leg = {c[6].toDouble(), c[7].toDouble()};
    g.people.push_back(p);
  }
  return out;
}

}  // namespace

int runPeople(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Detects legs and tracks people in a CARMEN log (FLASER / ROBOTLASER1 with odometry). "
      "Writes timestamp,track_id,x,y,vx,vy per confirmed person per scan, in the scan's laser "
      "frame (x forward, y left; velocity over ground, in the laser's axes).");
  parser.addHelpOption();
  parser.addOption({"log", "The CARMEN log (.clf, .gz, .bz2).", "file"});
  parser.addOption({"out", "Tracks CSV to write.", "file"});
  parser.addOption({"truth",
                    "Ground truth CSV of the log's people: prints precision, recall, "
                    "position error and identity switches.",
                    "file"});
  parser.addOption(
      {"max-coast", "Also report a person unseen for up to this long (s).", "s", "0.2"});
  parser.addOption({"online",
                    "Report each scan as the live tracker saw it then. By default a person is "
                    "also reported at the scans that saw her before she was confirmed (the log "
                    "is read offline, with 3 s of look-ahead)."});
  parser.addOption({"lone-leg-model",
                    "Place a person seen by one leg, the other hidden behind it, beyond that leg "
                    "along the beam (PeopleTrackerOptions::lone_leg_model; off by default)."});
  parser.process(args);
  if (!parser.isSet("log") || !parser.isSet("out")) {
    std::fprintf(stderr, "people: --log FILE and --out FILE are required\n");
    return 2;
  }
  const double max_coast = parser.value("max-coast").toDouble();
  auto source = io::LineSource::open(parser.value("log").toStdString());
  if (!source) {
    std::fprintf(stderr, "people: %s\n", source.error().message.c_str());
    return 1;
  }
  QFile out(parser.value("out"));
  if (!out.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) {
    std::fprintf(stderr, "people: cannot write %s\n", qPrintable(parser.value("out")));
    return 1;
  }
  bool truth_ok = true;
  const auto truth = parser.isSet("truth") ? readTruth(parser.value("truth"), truth_ok)
                                           : std::map<std::string, sensors::GroundTruth>{};
  if (!truth_ok) {
    std::fprintf(stderr, "people: cannot read %s\n", qPrintable(parser.value("truth")));
    return 1;
  }
  people::TrackingEvaluatorOptions eval_options;
  eval_options.max_coast = max_coast;
  people::TrackingEvaluator evaluator(eval_options);

  QTextStream csv(&out);
  csv << "timestamp,track_id,x,y,vx,vy\n";
  people::PeopleTrackerOptions tracker_options;
  tracker_options.lone_leg_model = parser.isSet("lone-leg-model");
  people::PeopleTracker tracker(tracker_options);
  std::map<std::string, std::string> params;
  std::optional<geometry::Pose2> odometry;
  // What each held-back frame needs when it comes out (OfflineTracks keeps the same order).
  struct ScanRecord {
    std::string stamp;
    sensors::LaserScan scan;  ///< kept only to score against --truth
  };
  std::deque<ScanRecord> held;
  const bool online = parser.isSet("online");
  people::OfflineTracksOptions offline_options;
  if (online) offline_options.lag = offline_options.smoothing_half_window = 0.0;
  people::OfflineTracks offline(offline_options);
  long scans = 0, rows = 0, bad = 0;
  auto report = [&](const people::PeopleFrame& frame) {
    ScanRecord record = std::move(held.front());
    held.pop_front();
    for (const auto& p : frame.people) {
      if (!p.seen && frame.timestamp - p.last_seen > max_coast) continue;
      csv << QString::fromStdString(record.stamp) << ',' << p.id << ','
          << QString::number(p.position_laser.x(), 'f', 4) << ','
          << QString::number(p.position_laser.y(), 'f', 4) << ','
          << QString::number(p.velocity_laser.x(), 'f', 4) << ','
          << QString::number(p.velocity_laser.y(), 'f', 4) << '\n';
      ++rows;
    }
    if (!truth.empty()) {
      auto it = truth.find(record.stamp);
      sensors::GroundTruth g = it != truth.end() ? it->second : sensors::GroundTruth{};
      g.timestamp = record.scan.timestamp;
      g.robot = record.scan.T_base_laser.inverse();  // truth is in the laser frame
      evaluator.add(frame, record.scan, g);
    }
  };
  std::string_view line;
  bool terminated = false;
  const auto t0 = std::chrono::steady_clock::now();
  double track_seconds = 0.0;
  while ((*source)->next(line, terminated)) {
    auto parsed = io::parseCarmenLine(line, params);
    if (!parsed) {
      ++bad;
      continue;
    }
    if (!parsed.value()) continue;
    sensors::Message& m = *parsed.value();
    if (const auto* o = std::get_if<sensors::Odometry>(&m)) odometry = o->pose;
    const auto* scan = std::get_if<sensors::LaserScan>(&m);
    if (!scan) continue;
    ++scans;
    const geometry::Pose2 T_odom_base =
        scan->has_odometry_pose ? scan->odometry_pose : odometry.value_or(geometry::Pose2{});
    const auto a = std::chrono::steady_clock::now();
    const auto& frame = tracker.update(*scan, T_odom_base);
    track_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
    held.push_back({ipcTimestampText(line), truth.empty() ? sensors::LaserScan{} : *scan});
    for (const auto& due : offline.push(frame)) report(due);
  }
  for (const auto& due : offline.finish()) report(due);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("log:              %s\n", qPrintable(parser.value("log")));
  std::printf("laser scans:      %ld\n", scans);
  std::printf("track rows:       %ld (%s)\n", rows,
              online ? "online" : qPrintable(QString("%1 of them from before confirmation").arg(offline.backfilled())));
  std::printf("malformed lines:  %ld\n", bad);
  std::printf("time:             %.3f s, detection + tracking %.3f ms per scan\n", wall,
              scans ? 1e3 * track_seconds / double(scans) : 0.0);
  if (!truth.empty()) {
    std::printf("precision:        %.4f (tp %ld, fp %ld)\n", evaluator.precision(),
                evaluator.truePositives(), evaluator.falsePositives());
    std::printf("recall:           %.4f (fn %ld)\n", evaluator.recall(),
                evaluator.falseNegatives());
    std::printf("position error:   mean %.3f m, rms %.3f m\n", evaluator.meanPositionError(),
                evaluator.rmsPositionError());
    std::printf("identity:         %d switches over %.1f m walked (%.2f per 100 m)\n",
                evaluator.identitySwitches(), evaluator.trackedDistance(),
                evaluator.switchesPer100m());
    // The simulator writes its curator as person 0: the one FOLLOW must never lose.
    if (evaluator.trackedDistanceOf(0) > 0.0)
      std::printf("person 0:         %d switches over %.1f m walked (the curator in simulated logs)\n",
                  evaluator.identitySwitchesOf(0), evaluator.trackedDistanceOf(0));
    for (const auto& w : evaluator.switchList())
      if (w.true_id == 0)
        std::printf("  switch:         t %.1f s at (%.2f, %.2f), track %d -> %d, nearest other person %.2f m\n",
                    w.timestamp, w.position.x(), w.position.y(), w.from_track, w.to_track, w.nearest_other);
  }
  return 0;
}

}  // namespace cicerone::cli
