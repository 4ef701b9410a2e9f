#include "core/pipeline/session_recorder.h"

#include "core/export/session_cache.h"

namespace cicerone::pipeline {

SessionRecorder::SessionRecorder(std::unique_ptr<io::SessionStore> store, std::shared_ptr<io::JournalWriter> journal)
    : store_(std::move(store)), journal_(std::move(journal)) {}

SessionRecorder::~SessionRecorder() = default;

Result<std::unique_ptr<SessionRecorder>> SessionRecorder::create(const std::string& path,
                                                                 const std::map<std::string, std::string>& meta,
                                                                 io::JournalWriterOptions options) {
  auto store = io::SessionStore::create(path, meta);
  if (!store.ok()) return store.error();
  auto journal = io::JournalWriter::open(path, options);
  if (!journal.ok()) return journal.error();
  return std::unique_ptr<SessionRecorder>(
      new SessionRecorder(std::move(*store), std::shared_ptr<io::JournalWriter>(std::move(*journal))));
}

Result<std::unique_ptr<SessionRecorder>> SessionRecorder::resume(const std::string& path,
                                                                 io::JournalWriterOptions options) {
  auto store = io::SessionStore::open(path, io::SessionStore::Mode::ReadWrite);
  if (!store.ok()) return store.error();
  auto journal = io::JournalWriter::open(path, options);
  if (!journal.ok()) return journal.error();
  return std::unique_ptr<SessionRecorder>(
      new SessionRecorder(std::move(*store), std::shared_ptr<io::JournalWriter>(std::move(*journal))));
}

Status SessionRecorder::saveResults(const exporting::SessionResults& results) {
  return exporting::saveResults(*store_, results, store_->lastSeq());
}

}  // namespace cicerone::pipeline
