#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/io/message_codec.h"

namespace cicerone::io {

/// One record of the sensor journal as stored: its bytes are decoded on demand.
struct JournalRecord {
  std::int64_t seq = 0;  ///< arrival order, from 1
  double stamp = 0.0;    ///< the message's timestamp
  MessageKind kind = MessageKind::LaserScan;
  std::vector<std::uint8_t> payload;
};

/// What the journal holds, without reading it.
struct JournalSummary {
  std::int64_t records = 0;
  std::int64_t last_seq = 0;
  double first_stamp = 0.0;
  double last_stamp = 0.0;
  std::map<MessageKind, std::int64_t> per_kind;
};

/// The curator's undo history of one layer (topology, plan): every edit she made, in order,
/// as the layer's own codec wrote it, and how many of them are applied (the rest are undone
/// and can be redone).
struct EditHistory {
  std::vector<std::string> edits;
  std::size_t applied = 0;
};

/// A computed result kept in the session so that reopening shows it at once: the bytes and
/// how much of the journal it covers.
struct CachedResult {
  std::int64_t journal_seq = 0;
  std::vector<std::uint8_t> body;
};

/// One session file (`*.cicerone`): SQLite in WAL mode with a schema version and migrations;
/// see docs/sessions.md for the tables. The journal is written by JournalWriter on a
/// connection of its own; this object reads it and keeps meta data, edits, results and the
/// curator's last layout. Not thread-safe: one thread uses one SessionStore.
class SessionStore {
 public:
  enum class Mode { ReadOnly, ReadWrite };
  static constexpr int kSchemaVersion = 2;

  /// Makes a new session file; fails if the file exists.
  static Result<std::unique_ptr<SessionStore>> create(const std::string& path,
                                                      const std::map<std::string, std::string>& meta = {});
  /// Opens a session. Everything is checked before anything is written (a foreign, damaged or
  /// truncated file, a newer schema); only a successful ReadWrite open migrates an older schema,
  /// in one transaction.
  static Result<std::unique_ptr<SessionStore>> open(const std::string& path, Mode mode = Mode::ReadWrite);
  /// Reads every page (SQLite's quick_check): slow for big files, so not part of open().
  Status verify();
  /// A consistent copy of the whole session in a new file (SQLite's online backup).
  Status copyTo(const std::string& path) const;

  ~SessionStore();
  SessionStore(const SessionStore&) = delete;
  SessionStore& operator=(const SessionStore&) = delete;

  const std::string& path() const { return path_; }
  int schemaVersion() const { return schema_version_; }
  std::optional<std::string> meta(const std::string& key) const;
  Status setMeta(const std::string& key, const std::string& value);

  /// Counts every record: reads the whole journal's index (about 0.1 s per 100k records).
  Result<JournalSummary> journalSummary() const;
  /// The newest record's seq (0: none), at once.
  std::int64_t lastSeq() const;
  /// Up to `limit` records with seq > after_seq, in order.
  Result<std::vector<JournalRecord>> readJournal(std::int64_t after_seq, std::size_t limit) const;
  /// Every message of the journal, decoded, in order (for offline SLAM and the floor plan);
  /// records that cannot be decoded are skipped and named in `issues`.
  Result<std::vector<sensors::Message>> readAllMessages(std::vector<std::string>* issues = nullptr) const;
  /// "FILE, journal record SEQ": for messages about one record.
  std::string where(std::int64_t seq) const;

  Result<EditHistory> editHistory(const std::string& layer) const;
  Status setEditHistory(const std::string& layer, const EditHistory& history);

  std::optional<CachedResult> result(const std::string& name) const;
  /// Whether a result is cached, without reading it.
  bool hasResult(const std::string& name) const;
  Status setResult(const std::string& name, const CachedResult& result);

  /// The curator's last layout and view (opaque bytes the GUI writes).
  std::optional<std::vector<std::uint8_t>> uiState(const std::string& key) const;
  Status setUiState(const std::string& key, const std::vector<std::uint8_t>& value);

 private:
  struct Impl;
  SessionStore(std::string path, std::unique_ptr<Impl> impl, int schema_version);
  std::string path_;
  std::unique_ptr<Impl> impl_;
  int schema_version_ = 0;
};

}  // namespace cicerone::io
