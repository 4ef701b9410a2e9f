#pragma once
// Internal to core/imaging: the few threads its batch jobs (sequences, mosaics) run on.

#include <algorithm>
#include <atomic>
#include <functional>
#include <opencv2/core.hpp>
#include <thread>
#include <vector>

namespace cicerone::imaging {

/// OpenCV's own thread pool off while ours runs OpenCV calls on every core (it would only
/// oversubscribe them); restored on destruction. The setting is process-wide.
class OpenCvThreadsOff {
 public:
  explicit OpenCvThreadsOff(bool off) : saved_(cv::getNumThreads()), off_(off) {
    if (off_) cv::setNumThreads(1);
  }
  ~OpenCvThreadsOff() {
    if (off_) cv::setNumThreads(saved_);
  }
  OpenCvThreadsOff(const OpenCvThreadsOff&) = delete;
  OpenCvThreadsOff& operator=(const OpenCvThreadsOff&) = delete;

 private:
  int saved_;
  bool off_;
};

/// Runs job(k) for k in [0, count) on `threads` threads (the caller's among them), each taking
/// the next k when it is free.
inline void parallelFor(int count, int threads, const std::function<void(int)>& job) {
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int k = next++; k < count; k = next++) job(k);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, count); ++t) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();
}

}  // namespace cicerone::imaging
