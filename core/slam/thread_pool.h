#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace cicerone::slam {

/// A fixed set of worker threads running jobs in FIFO order. With zero threads, schedule() runs
/// the job at once in the caller's thread, which gives the same results, only later.
class ThreadPool {
 public:
  explicit ThreadPool(int num_threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  void schedule(std::function<void()> job);
  /// Blocks until every job scheduled so far has finished.
  void waitIdle();
  /// No job waiting or running (at the moment of asking); never blocks.
  bool idle();
  int numThreads() const { return int(threads_.size()); }

 private:
  void run();

  std::mutex mutex_;
  std::condition_variable work_available_;
  std::condition_variable idle_;
  std::deque<std::function<void()>> jobs_;
  int running_ = 0;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace cicerone::slam
