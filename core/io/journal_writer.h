#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "core/common/result.h"
#include "core/io/journal_sink.h"
#include "core/io/message_codec.h"

namespace cicerone::io {

struct JournalWriterOptions {
  /// Longest wait before what has arrived is committed: a crash loses at most this much plus
  /// one commit's time (the issue asks for at least one transaction a second).
  double commit_interval_seconds = 0.25;
  std::size_t max_records_per_transaction = 4000;
  ImageCoding images;
};

struct JournalWriterStats {
  unsigned long long queued = 0;       ///< handed to record() so far
  unsigned long long records = 0;      ///< committed
  unsigned long long bytes = 0;        ///< payload bytes committed
  unsigned long long transactions = 0;
  std::size_t backlog = 0;             ///< waiting to be written now
  std::size_t max_backlog = 0;
  double max_transaction_seconds = 0.0;
  unsigned long long failed_transactions = 0;  ///< retried with the next commit
  std::string last_error;
};

/// Appends the engine's messages to a session file's journal from a thread of its own, so the
/// engine never waits for the disk: record() only queues. Commits at least every
/// commit_interval_seconds; a failed commit (disk full) keeps its records and retries.
class JournalWriter : public JournalSink {
 public:
  /// Opens its own connection to an existing session (made by SessionStore::create or open).
  static Result<std::unique_ptr<JournalWriter>> open(const std::string& path, JournalWriterOptions options = {});
  ~JournalWriter() override;  ///< writes what is queued, then stops

  void record(std::shared_ptr<const sensors::Message> message) override;
  /// Blocks until everything recorded so far is committed (or has failed).
  void flush();
  JournalWriterStats stats() const;

 private:
  struct Impl;
  explicit JournalWriter(std::unique_ptr<Impl> impl, JournalWriterOptions options);
  void run();

  std::unique_ptr<Impl> impl_;
  const JournalWriterOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::deque<std::shared_ptr<const sensors::Message>> queue_;
  std::size_t in_flight_ = 0;
  bool stop_ = false;
  bool flush_requested_ = false;
  JournalWriterStats stats_;
  std::thread thread_;
};

}  // namespace cicerone::io
