#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/export/session_results.h"
#include "core/io/journal_writer.h"
#include "core/io/session_store.h"

namespace cicerone::pipeline {

/// A session being recorded: the file, the journal the engine feeds (Engine::setJournal) and
/// the cached results, saved now and then so that reopening shows the map at once.
/// The store and saveAs belong to one thread (the GUI's or the CLI's); the journal to any.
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

  /// What the engine records into; it stays the same object across saveAs.
  std::shared_ptr<io::JournalSink> journal() const;
  io::JournalWriterStats journalStats() const;
  io::SessionStore& store() { return *store_; }
  const std::string& path() const { return store_->path(); }

  /// Caches the results, which cover the journal up to record `covered` (read lastSeq() of
  /// store() before taking them).
  Status saveResults(const exporting::SessionResults& results, std::int64_t covered);
  /// Everything journaled so far is on disk when this returns.
  void flush();
  /// Copies the session to a new file (SQLite's online backup) and records into that one from
  /// now on; messages that arrive meanwhile are held and go to the new file. On failure the
  /// session goes on in the old file.
  Status saveAs(const std::string& path);

 private:
  class Sink;
  SessionRecorder(std::unique_ptr<io::SessionStore> store, std::shared_ptr<io::JournalWriter> writer,
                  io::JournalWriterOptions options);
  std::unique_ptr<io::SessionStore> store_;
  std::shared_ptr<Sink> sink_;
  io::JournalWriterOptions options_;
};

}  // namespace cicerone::pipeline
