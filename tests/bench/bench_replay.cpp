// Replays a CARMEN log (default: the Intel log) through the playback driver and the engine as
// fast as possible, several times, and prints the scans per second.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "core/pipeline/engine.h"
#include "drivers/log_playback_source.h"

using namespace cicerone;

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : CICERONE_DATASETS_DIR "/intel/intel.clf";
  const int runs = argc > 2 ? std::stoi(argv[2]) : 5;
  std::vector<double> total_rates, engine_rates;
  unsigned long long scans = 0;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    auto source = drivers::LogPlaybackSource::open(path);
    if (!source) {
      std::fprintf(stderr, "%s\n", source.error().message.c_str());
      return 1;
    }
    const auto t1 = std::chrono::steady_clock::now();
    pipeline::Engine engine;
    engine.start();
    (*source)->setSpeed(0.0);
    (*source)->start([&engine](sensors::Message&& m) { engine.push(std::move(m)); });
    (*source)->waitUntilFinished();
    engine.flush();
    const auto t2 = std::chrono::steady_clock::now();
    scans = engine.stats().topics[0].count;
    engine.stop();
    const double total = std::chrono::duration<double>(t2 - t0).count();
    const double through_engine = std::chrono::duration<double>(t2 - t1).count();
    total_rates.push_back(double(scans) / total);
    engine_rates.push_back(double(scans) / through_engine);
  }
  std::sort(total_rates.begin(), total_rates.end());
  std::sort(engine_rates.begin(), engine_rates.end());
  std::printf("log: %s\nscans per run: %llu, runs: %d\n", path.c_str(), scans, runs);
  std::printf("read + replay + engine: median %.0f scans/s (best %.0f)\n",
              total_rates[total_rates.size() / 2], total_rates.back());
  std::printf("replay + engine only:   median %.0f scans/s (best %.0f)\n",
              engine_rates[engine_rates.size() / 2], engine_rates.back());
  return 0;
}
