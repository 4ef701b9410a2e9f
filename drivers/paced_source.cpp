#include "drivers/paced_source.h"
#include "core/common/thread_role.h"

#include <variant>

namespace cicerone::drivers {

using Clock = std::chrono::steady_clock;

PacedSource::PacedSource(std::string name, std::unique_ptr<MessageProducer> producer)
    : name_(std::move(name)), producer_(std::move(producer)) {}

PacedSource::~PacedSource() { stop(); }

void PacedSource::start(Sink sink) {
  std::lock_guard lock(mutex_);
  if (thread_.joinable()) return;
  sink_ = std::move(sink);
  stop_requested_ = false;
  status_.running = true;
  status_.speed = speed_;
  thread_ = std::thread([this] { run(); });
}

void PacedSource::stop() {
  {
    std::lock_guard lock(mutex_);
    stop_requested_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(mutex_);
  status_.running = false;
}

void PacedSource::setPaused(bool paused) {
  {
    std::lock_guard lock(mutex_);
    paused_ = paused;
    status_.paused = paused;
    anchored_ = false;  // resume from now, without a burst to catch up
  }
  wake_.notify_all();
}

void PacedSource::stepOnce() {
  {
    std::lock_guard lock(mutex_);
    ++steps_requested_;
  }
  wake_.notify_all();
}

void PacedSource::setSpeed(double factor) {
  {
    std::lock_guard lock(mutex_);
    speed_ = factor < 0.0 ? 0.0 : factor;
    status_.speed = speed_;
    anchored_ = false;
  }
  wake_.notify_all();
}

void PacedSource::waitUntilFinished() {
  std::unique_lock lock(mutex_);
  wake_.wait(lock, [this] { return status_.finished || stop_requested_ || !status_.running; });
}

SourceStatus PacedSource::status() const {
  std::lock_guard lock(mutex_);
  return status_;
}

void PacedSource::sendCommand(const sensors::VelocityCommand& command) {
  std::lock_guard lock(mutex_);
  pending_command_ = command;
}

bool PacedSource::waitForDue(double t, std::unique_lock<std::mutex>& lock) {
  for (;;) {
    if (stop_requested_) return false;
    if (paused_) {
      if (steps_requested_ > 0) return true;
      wake_.wait(lock);
      continue;
    }
    if (speed_ <= 0.0) return true;
    if (!anchored_) {
      anchored_ = true;
      anchor_source_ = t;
      anchor_wall_ = Clock::now();
      return true;
    }
    const auto due = anchor_wall_ + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>((t - anchor_source_) / speed_));
    if (Clock::now() >= due) return true;
    // Woken early by pause, speed change or stop: loop and re-evaluate.
    wake_.wait_until(lock, due);
  }
}

void PacedSource::run() {
  threads::setCurrentThreadRole(threads::Role::Sensor, "cic-source");
  std::vector<sensors::Message> batch;
  for (;;) {
    batch.clear();
    {
      std::lock_guard lock(mutex_);
      if (stop_requested_) break;
      if (pending_command_) {
        producer_->applyCommand(*pending_command_);
        pending_command_.reset();
      }
    }
    if (!producer_->produce(batch)) break;
    bool stopped = false;
    for (auto& message : batch) {
      const double t = sensors::timestampOf(message);
      const bool is_scan = std::holds_alternative<sensors::LaserScan>(message);
      {
        std::unique_lock lock(mutex_);
        if (!waitForDue(t, lock)) {
          stopped = true;
          break;
        }
        if (paused_ && is_scan && steps_requested_ > 0) --steps_requested_;
        if (!has_start_time_) {
          has_start_time_ = true;
          status_.start_time = t;
        }
        status_.source_time = t;
        ++status_.messages;
        status_.errors = producer_->errorCount();
      }
      sink_(std::move(message));
    }
    if (stopped) break;
  }
  {
    std::lock_guard lock(mutex_);
    status_.finished = !stop_requested_;
    status_.errors = producer_->errorCount();
    status_.running = false;
  }
  wake_.notify_all();
}

}  // namespace cicerone::drivers
