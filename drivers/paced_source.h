#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "drivers/data_source.h"
#include "drivers/message_producer.h"

namespace cicerone::drivers {

/// Runs a MessageProducer in its own thread and delivers its messages at the pace of their
/// timestamps times a speed factor (or as fast as possible), with pause and single-step.
class PacedSource : public DataSource {
 public:
  PacedSource(std::string name, std::unique_ptr<MessageProducer> producer);
  ~PacedSource() override;

  std::string name() const override { return name_; }
  void start(Sink sink) override;
  void stop() override;
  void setPaused(bool paused) override;
  void stepOnce() override;
  void setSpeed(double factor) override;
  void waitUntilFinished() override;
  SourceStatus status() const override;
  void sendCommand(const sensors::VelocityCommand& command) override;

 protected:
  /// For subclasses that need to look at the producer (e.g. the simulator's world).
  MessageProducer& producer() { return *producer_; }

 private:
  void run();
  /// Sleeps until the wall time at which a message stamped `t` is due; false if stopped.
  bool waitForDue(double t, std::unique_lock<std::mutex>& lock);

  const std::string name_;
  std::unique_ptr<MessageProducer> producer_;
  Sink sink_;
  std::thread thread_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_requested_ = false;
  bool paused_ = false;
  int steps_requested_ = 0;
  double speed_ = 1.0;
  std::optional<sensors::VelocityCommand> pending_command_;
  // Time anchor: the source time `anchor_source_` was due at wall time `anchor_wall_`.
  bool anchored_ = false;
  double anchor_source_ = 0.0;
  std::chrono::steady_clock::time_point anchor_wall_;
  SourceStatus status_;
  bool has_start_time_ = false;
};

}  // namespace cicerone::drivers
