#include "core/pipeline/session_rebuild.h"

#include "core/export/curator_edits.h"
#include "core/export/session_cache.h"
#include "core/slam/slam_map_view.h"

namespace cicerone::pipeline {

Result<RebuiltSession> rebuildFromJournal(const io::SessionStore& store, const RebuildOptions& options) {
  EngineOptions engine_options = options.engine;
  engine_options.slam_enabled = true;
  engine_options.mapping_overflow = OverflowPolicy::Block;  // nothing of the journal is dropped
  engine_options.slam.repeatable_live = true;                // the same journal, the same map
  engine_options.watchdog_seconds = 0.0;                     // a journal has no silences
  Engine engine(engine_options);
  engine.start();
  RebuiltSession out;
  const std::int64_t last = std::max<std::int64_t>(store.lastSeq(), 1);
  std::int64_t after = 0;
  for (;;) {
    auto chunk = store.readJournal(after, 512);
    if (!chunk.ok()) {
      out.issues.push_back(chunk.error().message);
      break;
    }
    if (chunk->empty()) break;
    for (const auto& r : *chunk) {
      auto message = io::decodeMessage(r.kind, r.payload.data(), r.payload.size(), store.where(r.seq));
      if (!message.ok()) {
        out.issues.push_back(message.error().message);
        continue;
      }
      const bool scan = r.kind == io::MessageKind::LaserScan;
      engine.push(std::move(*message));
      // Lock-step, as the session ran live: the tracker sees every scan (it drops old scans
      // when it falls behind), so the curator is in sight when her command comes.
      if (scan) engine.flush();
      ++out.records;
      for (auto& said : engine.takeGuidanceMessages())
        out.guidance.push_back("t=" + std::to_string(r.stamp) + ": " + said);
    }
    after = chunk->back().seq;
    if (options.progress && !options.progress(double(after) / double(last))) {
      out.cancelled = true;
      break;
    }
  }
  // The nodes she moved hold the SLAM nodes they hang on where she put them, as they did live,
  // so that the rebuilt map bends to her corrections too.
  if (auto stored = store.editHistory(exporting::kUndoLayer); !stored.ok()) {
    out.issues.push_back(stored.error().message);
  } else if (auto history = exporting::decodeHistory(*stored, store.path()); !history.ok()) {
    out.issues.push_back(history.error().message);
  } else {
    engine.setTopologyEdits(exporting::topologyEditsInForce(*history));
  }
  engine.flush();
  const SnapshotPtr snapshot = engine.latestSnapshot();
  out.computed_topology = engine.topology();
  engine.stop();
  if (snapshot && snapshot->slam) {
    out.slam = snapshot->slam;
    out.results = exporting::resultsFromSlam(*snapshot->slam);
  }
  if (out.computed_topology) out.results.topology = *out.computed_topology;
  out.results.title = store.meta("title").value_or("");
  return out;
}

}  // namespace cicerone::pipeline
