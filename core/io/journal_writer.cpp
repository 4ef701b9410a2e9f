#include "core/io/journal_writer.h"

#include <SQLiteCpp/SQLiteCpp.h>

#include <vector>

#include "core/common/thread_role.h"
#include "core/io/session_schema.h"

namespace cicerone::io {

struct JournalWriter::Impl {
  SQLite::Database db;
  std::string path;
};

Result<std::unique_ptr<JournalWriter>> JournalWriter::open(const std::string& path, JournalWriterOptions options) {
  try {
    auto impl = std::make_unique<Impl>(Impl{SQLite::Database(path, SQLite::OPEN_READWRITE), path});
    schema::configureConnection(impl->db, true);
    if (!impl->db.tableExists("journal")) return Error{path + ": not a session file (no journal)"};
    return std::unique_ptr<JournalWriter>(new JournalWriter(std::move(impl), options));
  } catch (const SQLite::Exception& e) {
    return Error{path + ": cannot open the journal for writing: " + e.what()};
  }
}

JournalWriter::JournalWriter(std::unique_ptr<Impl> impl, JournalWriterOptions options)
    : impl_(std::move(impl)), options_(options) {
  thread_ = std::thread([this] { run(); });
}

JournalWriter::~JournalWriter() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void JournalWriter::record(std::shared_ptr<const sensors::Message> message) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(message));
    ++stats_.queued;
    stats_.backlog = queue_.size() + in_flight_;
    stats_.max_backlog = std::max(stats_.max_backlog, stats_.backlog);
  }
}

void JournalWriter::flush() {
  std::unique_lock lock(mutex_);
  flush_requested_ = true;
  wake_.notify_all();
  const auto failed_before = stats_.failed_transactions;
  done_.wait(lock, [&] { return (queue_.empty() && in_flight_ == 0) || stats_.failed_transactions > failed_before; });
}

JournalWriterStats JournalWriter::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

void JournalWriter::run() {
  threads::setCurrentThreadRole(threads::Role::Sensor, "cic-journal");
  using Clock = std::chrono::steady_clock;
  const auto interval = std::chrono::duration<double>(options_.commit_interval_seconds);
  std::vector<std::shared_ptr<const sensors::Message>> batch;
  SQLite::Statement insert(impl_->db, "INSERT INTO journal(stamp, kind, payload) VALUES(?, ?, ?)");
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait_for(lock, interval, [&] {
        return stop_ || flush_requested_ || !batch.empty() ||
               queue_.size() >= options_.max_records_per_transaction;
      });
      flush_requested_ = false;
      if (queue_.empty() && batch.empty()) {
        done_.notify_all();
        if (stop_) return;
        continue;
      }
      while (!queue_.empty() && batch.size() < options_.max_records_per_transaction) {
        batch.push_back(std::move(queue_.front()));
        queue_.pop_front();
      }
      in_flight_ = batch.size();
    }
    const auto started = Clock::now();
    unsigned long long bytes = 0;
    std::size_t written = 0;
    std::string error;
    try {
      SQLite::Transaction tx(impl_->db);
      for (const auto& m : batch) {
        // A backlog (a disk that was slow) is written in transactions of one interval each,
        // so that a crash while catching up still loses no more than that.
        if (written > 0 && Clock::now() - started > interval) break;
        // Encoded here, not in record(): JPEG takes milliseconds that the engine must not wait.
        const std::vector<std::uint8_t> payload = encodeMessage(*m, options_.images);
        insert.bind(1, sensors::timestampOf(*m));
        insert.bind(2, int(kindOf(*m)));
        insert.bindNoCopy(3, payload.data(), int(payload.size()));
        insert.exec();
        insert.reset();
        bytes += payload.size();
        ++written;
      }
      tx.commit();
    } catch (const SQLite::Exception& e) {
      insert.reset();
      error = impl_->path + ": journal write failed: " + e.what();
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
    std::lock_guard lock(mutex_);
    if (error.empty()) {
      stats_.records += written;
      stats_.bytes += bytes;
      ++stats_.transactions;
      stats_.max_transaction_seconds = std::max(stats_.max_transaction_seconds, seconds);
      batch.erase(batch.begin(), batch.begin() + std::ptrdiff_t(written));
    } else {
      ++stats_.failed_transactions;  // the batch stays and is retried
      stats_.last_error = error;
      if (stop_) batch.clear();      // shutting down: give up rather than loop for ever
    }
    in_flight_ = batch.size();
    stats_.backlog = queue_.size() + in_flight_;
    if (queue_.empty() && in_flight_ == 0) done_.notify_all();
    if (!error.empty()) done_.notify_all();
  }
}

}  // namespace cicerone::io
