#pragma once

#include <deque>

namespace cicerone::pipeline {

/// Message rate over a sliding window of source time (what the sensor delivers, in Hz),
/// independent of how fast a log is replayed.
class RateMeter {
 public:
  explicit RateMeter(double window_seconds = 2.0) : window_(window_seconds) {}

  void tick(double t) {
    ++count_;
    if (!times_.empty() && t < times_.back()) times_.clear();  // time went backwards: restart
    times_.push_back(t);
    while (times_.size() > 2 && times_.back() - times_.front() > window_) times_.pop_front();
  }
  double rateHz() const {
    if (times_.size() < 2) return 0.0;
    const double span = times_.back() - times_.front();
    return span > 0.0 ? double(times_.size() - 1) / span : 0.0;
  }
  unsigned long long count() const { return count_; }

 private:
  double window_;
  std::deque<double> times_;
  unsigned long long count_ = 0;
};

}  // namespace cicerone::pipeline
