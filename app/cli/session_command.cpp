#include <QCommandLineParser>
#include <chrono>
#include <cstdio>

#include "app/cli/commands.h"
#include "core/export/session_cache.h"
#include "core/io/session_store.h"
#include "core/pipeline/session_rebuild.h"

namespace cicerone::cli {
namespace {

const char* kindName(io::MessageKind kind) {
  switch (kind) {
    case io::MessageKind::LaserScan: return "laser scans";
    case io::MessageKind::Odometry: return "odometry";
    case io::MessageKind::CameraFrame: return "camera images";
    case io::MessageKind::Inclination: return "inclination";
    case io::MessageKind::SonarRing: return "sonar";
    case io::MessageKind::GroundTruth: return "ground truth";
    case io::MessageKind::CuratorEvent: return "curator commands";
  }
  return "unknown";
}

}  // namespace

int runSession(const QStringList& args) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Tells what a session file holds; --verify reads every page; --rebuild replays the journal "
      "through the engine (SLAM, the guided session) and caches the rebuilt map in the file.");
  parser.addHelpOption();
  parser.addPositionalArgument("session", "The session file (*.cicerone).");
  parser.addOption({"verify", "Check every page of the file (SQLite quick_check)."});
  parser.addOption({"rebuild", "Rebuild the map from the journal and cache it in the session."});
  parser.process(args);
  if (parser.positionalArguments().size() != 1) {
    std::fprintf(stderr, "session: give one session file\n");
    return 2;
  }
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const std::string path = parser.positionalArguments()[0].toStdString();
  const bool writes = parser.isSet("rebuild");
  auto store = io::SessionStore::open(path, writes ? io::SessionStore::Mode::ReadWrite : io::SessionStore::Mode::ReadOnly);
  if (!store.ok()) {
    std::fprintf(stderr, "session: %s\n", store.error().message.c_str());
    return 1;
  }
  const double open_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  auto summary = (*store)->journalSummary();
  if (!summary.ok()) {
    std::fprintf(stderr, "session: %s\n", summary.error().message.c_str());
    return 1;
  }
  std::printf("session:          %s (schema %d, opened in %.3f s)\n", path.c_str(), (*store)->schemaVersion(),
              open_seconds);
  std::printf("title:            %s\n", (*store)->meta("title").value_or("(none)").c_str());
  std::printf("journal:          %lld records, %.3f s of data (%.6f to %.6f)\n", (long long)summary->records,
              summary->last_stamp - summary->first_stamp, summary->first_stamp, summary->last_stamp);
  for (const auto& [kind, n] : summary->per_kind) std::printf("  %-16s %lld\n", kindName(kind), (long long)n);
  std::int64_t covered = 0;
  auto cached = exporting::loadResults(**store, &covered);
  if (!cached.ok()) {
    std::printf("cached results:   %s\n", cached.error().message.c_str());
  } else {
    std::printf("cached results:   trajectory %zu poses, occupancy %s, plan %zu walls; up to record %lld of %lld\n",
                cached->trajectory.size(),
                cached->occupancy ? (std::to_string(cached->occupancy->width) + "x" +
                                     std::to_string(cached->occupancy->height)).c_str()
                                  : "none",
                cached->plan.walls.size(), (long long)covered, (long long)summary->last_seq);
  }
  int status = 0;
  if (parser.isSet("verify")) {
    const auto t = Clock::now();
    const auto ok = (*store)->verify();
    std::printf("verify:           %s (%.2f s)\n", ok ? "every page is sound" : ok.error().message.c_str(),
                std::chrono::duration<double>(Clock::now() - t).count());
    if (!ok) status = 1;
  }
  if (writes) {
    const auto t = Clock::now();
    auto rebuilt = pipeline::rebuildFromJournal(**store);
    if (!rebuilt.ok()) {
      std::fprintf(stderr, "session: %s\n", rebuilt.error().message.c_str());
      return 1;
    }
    for (const auto& issue : rebuilt->issues) std::fprintf(stderr, "%s\n", issue.c_str());
    for (const auto& said : rebuilt->guidance) std::printf("guidance:         %s\n", said.c_str());
    const double seconds = std::chrono::duration<double>(Clock::now() - t).count();
    if (cached.ok()) rebuilt->results.plan = cached->plan;  // the plan is the curator's: kept
    if (auto s = exporting::saveResults(**store, rebuilt->results, (*store)->lastSeq()); !s) {
      std::fprintf(stderr, "session: %s\n", s.error().message.c_str());
      return 1;
    }
    std::printf("rebuilt:          %lld records played in %.2f s; trajectory %zu poses, %zu nodes; %zu records skipped\n",
                (long long)rebuilt->records, seconds, rebuilt->results.trajectory.size(),
                rebuilt->results.topology.nodes().size(), rebuilt->issues.size());
  }
  return status;
}

}  // namespace cicerone::cli
