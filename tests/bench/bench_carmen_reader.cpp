// Times readCarmenLog on the public CARMEN logs and prints throughput. Run by hand:
//   build/default/tests/bench/bench_carmen_reader [repetitions] [extra.clf ...]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/carmen_reader.h"

namespace {

int benchOne(const std::string& path, int repetitions) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec) {
    std::fprintf(stderr, "%s: %s\n", path.c_str(), ec.message().c_str());
    return 1;
  }
  double best = 1e30, total = 0.0;
  std::size_t lines = 0, messages = 0, issues = 0;
  for (int i = 0; i < repetitions; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    auto log = cicerone::io::readCarmenLog(path);
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!log.ok()) {
      std::fprintf(stderr, "%s\n", log.error().message.c_str());
      return 1;
    }
    lines = log->lines;
    messages = log->messages.size();
    issues = log->issues.size();
    best = std::min(best, s);
    total += s;
  }
  std::printf("%-14s %9.1f MB %8zu lines %8zu msgs %3zu issues  best %.3f s  mean %.3f s  "
              "%.2f Mlines/s  %.1f MB/s\n",
              std::filesystem::path(path).filename().c_str(), double(bytes) / 1e6, lines,
              messages, issues, best, total / repetitions, double(lines) / best / 1e6,
              double(bytes) / best / 1e6);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const int repetitions = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  std::vector<std::string> paths = {CICERONE_DATASETS_DIR "/intel/intel.clf",
                                    CICERONE_DATASETS_DIR "/aces/aces.clf"};
  for (int i = 2; i < argc; ++i) paths.emplace_back(argv[i]);
  int rc = 0;
  for (const auto& p : paths) rc |= benchOne(p, repetitions);
  return rc;
}
