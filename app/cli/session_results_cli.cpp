#include "app/cli/session_results_cli.h"

#include <chrono>
#include <cstdio>

#include "core/export/session_cache.h"
#include "core/io/session_store.h"
#include "core/pipeline/session_rebuild.h"

namespace cicerone::cli {

Result<exporting::SessionResults> sessionResults(const std::string& path, bool rebuild, const char* command) {
  auto store = io::SessionStore::open(path, io::SessionStore::Mode::ReadOnly);
  if (!store) return store.error();
  std::int64_t covered = 0;
  auto cached = exporting::loadResults(**store, &covered);
  const bool stale = covered < (*store)->lastSeq();
  if (!cached || (stale && rebuild) || (cached->trajectory.empty() && (*store)->lastSeq() > 0)) {
    if (!cached) std::fprintf(stderr, "%s: %s; rebuilding\n", command, cached.error().message.c_str());
    const auto t0 = std::chrono::steady_clock::now();
    auto rebuilt = pipeline::rebuildFromJournal(**store);
    if (!rebuilt) return rebuilt.error();
    for (const auto& issue : rebuilt->issues) std::fprintf(stderr, "%s\n", issue.c_str());
    std::printf("rebuilt:          %lld records in %.1f s\n", (long long)rebuilt->records,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (cached) {
      rebuilt->results.plan = cached->plan;
      rebuilt->results.refined_trajectory = cached->refined_trajectory;
    }
    cached = std::move(rebuilt->results);
  } else if (stale) {
    std::printf("note:             the cache covers %lld of %lld journal records (--rebuild to redo it)\n",
                (long long)covered, (long long)(*store)->lastSeq());
  }
  if (auto s = exporting::applyCuratorEdits(**store, *cached); !s) return s.error();
  if (cached->title.empty()) cached->title = path;
  return cached;
}

}  // namespace cicerone::cli
