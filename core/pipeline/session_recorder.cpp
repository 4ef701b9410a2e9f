#include "core/pipeline/session_recorder.h"

#include <filesystem>

#include "core/export/session_cache.h"

namespace cicerone::pipeline {

/// Forwards to the current writer; while a Save As copies the file, holds what arrives.
class SessionRecorder::Sink : public io::JournalSink {
 public:
  explicit Sink(std::shared_ptr<io::JournalWriter> writer) : writer_(std::move(writer)) {}
  void record(std::shared_ptr<const sensors::Message> message) override {
    std::lock_guard lock(mutex_);
    if (holding_) {
      held_.push_back(std::move(message));
    } else {
      writer_->record(std::move(message));
    }
  }
  std::shared_ptr<io::JournalWriter> writer() const {
    std::lock_guard lock(mutex_);
    return writer_;
  }
  void hold() {
    std::lock_guard lock(mutex_);
    holding_ = true;
  }
  /// Ends holding: the held messages go to `writer` (the new file's, or the old one's).
  void release(std::shared_ptr<io::JournalWriter> writer) {
    std::lock_guard lock(mutex_);
    writer_ = std::move(writer);
    for (auto& m : held_) writer_->record(std::move(m));
    held_.clear();
    holding_ = false;
  }

 private:
  mutable std::mutex mutex_;
  std::shared_ptr<io::JournalWriter> writer_;
  bool holding_ = false;
  std::vector<std::shared_ptr<const sensors::Message>> held_;
};

SessionRecorder::SessionRecorder(std::unique_ptr<io::SessionStore> store, std::shared_ptr<io::JournalWriter> writer,
                                 io::JournalWriterOptions options)
    : store_(std::move(store)), sink_(std::make_shared<Sink>(std::move(writer))), options_(options) {}

SessionRecorder::~SessionRecorder() { flush(); }

Result<std::unique_ptr<SessionRecorder>> SessionRecorder::create(const std::string& path,
                                                                 const std::map<std::string, std::string>& meta,
                                                                 io::JournalWriterOptions options) {
  auto store = io::SessionStore::create(path, meta);
  if (!store.ok()) return store.error();
  auto writer = io::JournalWriter::open(path, options);
  if (!writer.ok()) return writer.error();
  return std::unique_ptr<SessionRecorder>(new SessionRecorder(
      std::move(*store), std::shared_ptr<io::JournalWriter>(std::move(*writer)), options));
}

Result<std::unique_ptr<SessionRecorder>> SessionRecorder::resume(const std::string& path,
                                                                 io::JournalWriterOptions options) {
  auto store = io::SessionStore::open(path, io::SessionStore::Mode::ReadWrite);
  if (!store.ok()) return store.error();
  auto writer = io::JournalWriter::open(path, options);
  if (!writer.ok()) return writer.error();
  return std::unique_ptr<SessionRecorder>(new SessionRecorder(
      std::move(*store), std::shared_ptr<io::JournalWriter>(std::move(*writer)), options));
}

std::shared_ptr<io::JournalSink> SessionRecorder::journal() const { return sink_; }

io::JournalWriterStats SessionRecorder::journalStats() const { return sink_->writer()->stats(); }

void SessionRecorder::flush() { sink_->writer()->flush(); }

Status SessionRecorder::saveResults(const exporting::SessionResults& results, std::int64_t covered) {
  return exporting::saveResults(*store_, results, covered);
}

Status SessionRecorder::saveAs(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) return Error{path + ": exists already; choose a new name"};
  auto old_writer = sink_->writer();
  sink_->hold();
  old_writer->flush();
  if (auto s = store_->copyTo(path); !s) {
    sink_->release(old_writer);
    return s;
  }
  auto store = io::SessionStore::open(path, io::SessionStore::Mode::ReadWrite);
  auto writer = store.ok() ? io::JournalWriter::open(path, options_) : Result<std::unique_ptr<io::JournalWriter>>(store.error());
  if (!store.ok() || !writer.ok()) {
    sink_->release(old_writer);
    return store.ok() ? writer.error() : store.error();
  }
  sink_->release(std::shared_ptr<io::JournalWriter>(std::move(*writer)));
  store_ = std::move(*store);
  return Ok{};
}

}  // namespace cicerone::pipeline
