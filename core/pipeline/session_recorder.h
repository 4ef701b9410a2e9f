#pragma once

#include <map>
#include <memory>
#include <string>

#include "core/common/result.h"
#include "core/export/session_results.h"
#include "core/io/journal_writer.h"
#include "core/io/session_store.h"

namespace cicerone::pipeline {

/// A session being recorded: the file, the journal writer the engine feeds (Engine::setJournal)
/// and the cached results, saved now and then so that reopening shows the map at once.
/// Used from one thread (the GUI's or the CLI's main thread); the journal from any.
class SessionRecorder {
 public:
  /// A new session file (fails if it exists).
  static Result<std::unique_ptr<SessionRecorder>> create(const std::string& path,
                                                         const std::map<std::string, std::string>& meta = {},
                                                         io::JournalWriterOptions options = {});
  /// Goes on recording into an existing session: the journal grows after what is there.
  static Result<std::unique_ptr<SessionRecorder>> resume(const std::string& path,
                                                         io::JournalWriterOptions options = {});
  ~SessionRecorder();

  std::shared_ptr<io::JournalWriter> journal() const { return journal_; }
  io::SessionStore& store() { return *store_; }
  const std::string& path() const { return store_->path(); }

  /// Caches the results, covering the journal so far.
  Status saveResults(const exporting::SessionResults& results);
  /// Everything journaled so far is on disk when this returns.
  void flush() { journal_->flush(); }

 private:
  SessionRecorder(std::unique_ptr<io::SessionStore> store, std::shared_ptr<io::JournalWriter> journal);
  std::unique_ptr<io::SessionStore> store_;
  std::shared_ptr<io::JournalWriter> journal_;
};

}  // namespace cicerone::pipeline
