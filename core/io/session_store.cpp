#include "core/io/session_store.h"

#include <SQLiteCpp/SQLiteCpp.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/io/session_schema.h"

namespace cicerone::io {

struct SessionStore::Impl {
  SQLite::Database db;
};

namespace {

namespace fs = std::filesystem;

std::uint32_t bigEndian(const unsigned char* p, int bytes) {
  std::uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

/// Looks at the file before SQLite does: SQLite would take a truncated file for a shorter
/// database and a foreign one only fails at the first query.
Status checkFile(const std::string& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return Error{path + ": no such session file"};
  const auto size = fs::file_size(path, ec);
  std::array<unsigned char, 100> header{};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot be read (permissions?)"};
  in.read(reinterpret_cast<char*>(header.data()), header.size());
  if (size < header.size() || std::memcmp(header.data(), "SQLite format 3", 16) != 0) {
    return Error{path + ": not a Cicerone session (not an SQLite database)"};
  }
  std::uint32_t page_size = bigEndian(&header[16], 2);
  if (page_size == 1) page_size = 65536;
  const std::uint32_t pages = bigEndian(&header[28], 4);
  // The page count in the header is valid when the "version valid for" number matches the
  // change counter; pages added since the last checkpoint live in the -wal file instead.
  const bool count_valid = bigEndian(&header[24], 4) == bigEndian(&header[92], 4);
  // A crash in the middle of a checkpoint leaves page 1 (with the new count) written and the
  // file not yet grown; the -wal file still holds every page, and SQLite finishes the
  // checkpoint when it opens the file. Only without a WAL is a short file truncated.
  const auto wal_size = fs::file_size(path + "-wal", ec);
  const bool wal_holds_pages = !ec && wal_size > 32;  // more than the WAL header
  if (count_valid && !wal_holds_pages && std::uint64_t(pages) * page_size > size) {
    return Error{path + ": truncated: " + std::to_string(size) + " bytes of " +
                 std::to_string(std::uint64_t(pages) * page_size) + " (" + std::to_string(pages) +
                 " pages of " + std::to_string(page_size) + ")"};
  }
  return Ok{};
}

std::optional<std::string> readMeta(SQLite::Database& db, const std::string& key) {
  SQLite::Statement q(db, "SELECT value FROM meta WHERE key = ?");
  q.bind(1, key);
  if (!q.executeStep()) return std::nullopt;
  return q.getColumn(0).getString();
}

/// Reads the table roots and the journal's last page, so that a damaged file fails here and
/// not in the middle of a replay. Throws SQLite::Exception.
void touchTables(SQLite::Database& db) {
  for (const char* sql : {"SELECT count(*) FROM results", "SELECT count(*) FROM edits",
                          // One min or max per query: SQLite answers it from the b-tree's
                          // edge; both in one query would scan the whole journal.
                          "SELECT max(seq) FROM journal", "SELECT min(seq) FROM journal",
                          "SELECT length(payload) FROM journal ORDER BY seq DESC LIMIT 1"}) {
    SQLite::Statement q(db, sql);
    while (q.executeStep()) {
    }
  }
}

std::vector<std::uint8_t> blobOf(const SQLite::Column& c) {
  const auto* p = static_cast<const std::uint8_t*>(c.getBlob());
  return {p, p + c.getBytes()};
}

}  // namespace

SessionStore::SessionStore(std::string path, std::unique_ptr<Impl> impl, int schema_version)
    : path_(std::move(path)), impl_(std::move(impl)), schema_version_(schema_version) {}

SessionStore::~SessionStore() = default;

Result<std::unique_ptr<SessionStore>> SessionStore::create(const std::string& path,
                                                           const std::map<std::string, std::string>& meta) {
  std::error_code ec;
  if (fs::exists(path, ec)) return Error{path + ": exists already (a new session needs a new file)"};
  try {
    auto impl = std::make_unique<Impl>(Impl{SQLite::Database(path, SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE)});
    schema::configureConnection(impl->db, true);
    SQLite::Transaction tx(impl->db);
    schema::createLatest(impl->db);
    SQLite::Statement q(impl->db, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)");
    auto put = [&](const std::string& k, const std::string& v) {
      q.bind(1, k);
      q.bind(2, v);
      q.exec();
      q.reset();
    };
    put("byte_order", "little-endian");
    for (const auto& [k, v] : meta) put(k, v);
    tx.commit();
    return std::unique_ptr<SessionStore>(new SessionStore(path, std::move(impl), kSchemaVersion));
  } catch (const SQLite::Exception& e) {
    fs::remove(path, ec);
    return Error{path + ": cannot create the session: " + e.what()};
  }
}

Result<std::unique_ptr<SessionStore>> SessionStore::open(const std::string& path, Mode mode) {
  if (auto ok = checkFile(path); !ok) return ok.error();
  int version = 0;
  try {
    // Every check on a read-only connection: a file that fails them is never written to.
    SQLite::Database ro(path, SQLite::OPEN_READONLY);
    ro.setBusyTimeout(5000);
    if (!ro.tableExists("meta")) return Error{path + ": an SQLite file but not a Cicerone session (no meta table)"};
    if (readMeta(ro, "application").value_or("") != "cicerone") {
      return Error{path + ": an SQLite file but not a Cicerone session (meta.application is not cicerone)"};
    }
    const std::string v = readMeta(ro, "schema_version").value_or("");
    try {
      version = std::stoi(v);
    } catch (...) {
      return Error{path + ": the session's schema version '" + v + "' is unreadable"};
    }
    if (version < 1) return Error{path + ": schema version " + v + " is not one Cicerone ever wrote"};
    if (version > kSchemaVersion) {
      return Error{path + ": made by a newer Cicerone (schema " + v + "; this one reads up to " +
                   std::to_string(kSchemaVersion) + ")"};
    }
    if (mode == Mode::ReadOnly && version < kSchemaVersion) {
      return Error{path + ": schema " + v + " must be migrated; open it for writing once"};
    }
    touchTables(ro);
  } catch (const SQLite::Exception& e) {
    return Error{path + ": damaged session: " + e.what()};
  }
  try {
    const int flags = mode == Mode::ReadOnly ? SQLite::OPEN_READONLY : SQLite::OPEN_READWRITE;
    auto impl = std::make_unique<Impl>(Impl{SQLite::Database(path, flags)});
    schema::configureConnection(impl->db, mode == Mode::ReadWrite);
    if (version < kSchemaVersion) {
      SQLite::Transaction tx(impl->db);
      schema::migrate(impl->db, version);
      tx.commit();
    }
    return std::unique_ptr<SessionStore>(new SessionStore(path, std::move(impl), kSchemaVersion));
  } catch (const SQLite::Exception& e) {
    return Error{path + ": cannot open the session for writing: " + e.what()};
  }
}

Status SessionStore::verify() {
  try {
    SQLite::Statement q(impl_->db, "PRAGMA quick_check");
    std::string problems;
    while (q.executeStep()) {
      const std::string line = q.getColumn(0).getString();
      if (line != "ok") problems += (problems.empty() ? "" : "; ") + line;
    }
    if (!problems.empty()) return Error{path_ + ": damaged session: " + problems};
    return Ok{};
  } catch (const SQLite::Exception& e) {
    return Error{path_ + ": damaged session: " + e.what()};
  }
}

Status SessionStore::copyTo(const std::string& path) const {
  std::error_code ec;
  if (fs::exists(path, ec)) return Error{path + ": exists already"};
  try {
    // VACUUM INTO writes a compact, consistent copy in one statement, WAL content included.
    SQLite::Statement q(impl_->db, "VACUUM INTO ?");
    q.bind(1, path);
    q.exec();
    return Ok{};
  } catch (const SQLite::Exception& e) {
    fs::remove(path, ec);
    return Error{path + ": cannot copy the session there: " + e.what()};
  }
}

std::optional<std::string> SessionStore::meta(const std::string& key) const {
  try {
    return readMeta(impl_->db, key);
  } catch (const SQLite::Exception&) {
    return std::nullopt;
  }
}

Status SessionStore::setMeta(const std::string& key, const std::string& value) {
  try {
    SQLite::Statement q(impl_->db, "INSERT OR REPLACE INTO meta(key, value) VALUES(?, ?)");
    q.bind(1, key);
    q.bind(2, value);
    q.exec();
    return Ok{};
  } catch (const SQLite::Exception& e) {
    return Error{path_ + ": cannot write meta " + key + ": " + e.what()};
  }
}

std::string SessionStore::where(std::int64_t seq) const {
  return path_ + ", journal record " + std::to_string(seq);
}

std::int64_t SessionStore::lastSeq() const {
  try {
    SQLite::Statement q(impl_->db, "SELECT max(seq) FROM journal");
    return q.executeStep() && !q.getColumn(0).isNull() ? q.getColumn(0).getInt64() : 0;
  } catch (const SQLite::Exception&) {
    return 0;
  }
}

Result<JournalSummary> SessionStore::journalSummary() const {
  try {
    JournalSummary s;
    SQLite::Statement q(impl_->db, "SELECT kind, count(*), min(stamp), max(stamp), max(seq) FROM journal GROUP BY kind");
    bool first = true;
    while (q.executeStep()) {
      const auto n = q.getColumn(1).getInt64();
      s.per_kind[MessageKind(q.getColumn(0).getInt())] = n;
      s.records += n;
      const double lo = q.getColumn(2).getDouble(), hi = q.getColumn(3).getDouble();
      s.first_stamp = first ? lo : std::min(s.first_stamp, lo);
      s.last_stamp = first ? hi : std::max(s.last_stamp, hi);
      s.last_seq = std::max<std::int64_t>(s.last_seq, q.getColumn(4).getInt64());
      first = false;
    }
    return s;
  } catch (const SQLite::Exception& e) {
    return Error{path_ + ": cannot read the journal: " + e.what()};
  }
}

Result<std::vector<JournalRecord>> SessionStore::readJournal(std::int64_t after_seq, std::size_t limit) const {
  try {
    std::vector<JournalRecord> out;
    out.reserve(limit);
    SQLite::Statement q(impl_->db, "SELECT seq, stamp, kind, payload FROM journal WHERE seq > ? ORDER BY seq LIMIT ?");
    q.bind(1, static_cast<std::int64_t>(after_seq));
    q.bind(2, static_cast<std::int64_t>(limit));
    while (q.executeStep()) {
      JournalRecord r;
      r.seq = q.getColumn(0).getInt64();
      r.stamp = q.getColumn(1).getDouble();
      r.kind = MessageKind(q.getColumn(2).getInt());
      r.payload = blobOf(q.getColumn(3));
      out.push_back(std::move(r));
    }
    return out;
  } catch (const SQLite::Exception& e) {
    return Error{where(after_seq + 1) + ": " + e.what()};
  }
}

Result<std::vector<sensors::Message>> SessionStore::readAllMessages(std::vector<std::string>* issues) const {
  std::vector<sensors::Message> out;
  std::int64_t after = 0;
  for (;;) {
    auto chunk = readJournal(after, 1024);
    if (!chunk.ok()) return chunk.error();
    if (chunk->empty()) return out;
    for (const auto& r : *chunk) {
      auto m = decodeMessage(r.kind, r.payload.data(), r.payload.size(), where(r.seq));
      if (m.ok()) {
        out.push_back(std::move(*m));
      } else if (issues) {
        issues->push_back(m.error().message);
      }
    }
    after = chunk->back().seq;
  }
}

Result<EditHistory> SessionStore::editHistory(const std::string& layer) const {
  try {
    EditHistory h;
    SQLite::Statement q(impl_->db, "SELECT body FROM edits WHERE layer = ? ORDER BY position");
    q.bind(1, layer);
    while (q.executeStep()) h.edits.push_back(q.getColumn(0).getString());
    SQLite::Statement a(impl_->db, "SELECT applied FROM edit_state WHERE layer = ?");
    a.bind(1, layer);
    h.applied = a.executeStep() ? std::size_t(std::max<long long>(0, a.getColumn(0).getInt64())) : h.edits.size();
    if (h.applied > h.edits.size()) {
      return Error{path_ + ": the " + layer + " edit history says " + std::to_string(h.applied) +
                   " edits are applied but holds " + std::to_string(h.edits.size())};
    }
    return h;
  } catch (const SQLite::Exception& e) {
    return Error{path_ + ": cannot read the " + layer + " edits: " + e.what()};
  }
}

Status SessionStore::setEditHistory(const std::string& layer, const EditHistory& history) {
  try {
    SQLite::Transaction tx(impl_->db);
    SQLite::Statement del(impl_->db, "DELETE FROM edits WHERE layer = ?");
    del.bind(1, layer);
    del.exec();
    SQLite::Statement ins(impl_->db, "INSERT INTO edits(layer, position, body) VALUES(?, ?, ?)");
    for (std::size_t i = 0; i < history.edits.size(); ++i) {
      ins.bind(1, layer);
      ins.bind(2, static_cast<std::int64_t>(i));
      ins.bind(3, history.edits[i]);
      ins.exec();
      ins.reset();
    }
    SQLite::Statement st(impl_->db, "INSERT OR REPLACE INTO edit_state(layer, applied) VALUES(?, ?)");
    st.bind(1, layer);
    st.bind(2, static_cast<std::int64_t>(history.applied));
    st.exec();
    tx.commit();
    return Ok{};
  } catch (const SQLite::Exception& e) {
    return Error{path_ + ": cannot write the " + layer + " edits: " + e.what()};
  }
}

std::optional<CachedResult> SessionStore::result(const std::string& name) const {
  try {
    SQLite::Statement q(impl_->db, "SELECT journal_seq, body FROM results WHERE name = ?");
    q.bind(1, name);
    if (!q.executeStep()) return std::nullopt;
    return CachedResult{q.getColumn(0).getInt64(), blobOf(q.getColumn(1))};
  } catch (const SQLite::Exception&) {
    return std::nullopt;
  }
}

bool SessionStore::hasResult(const std::string& name) const {
  try {
    SQLite::Statement q(impl_->db, "SELECT 1 FROM results WHERE name = ?");
    q.bind(1, name);
    return q.executeStep();
  } catch (const SQLite::Exception&) {
    return false;
  }
}

Status SessionStore::setResult(const std::string& name, const CachedResult& result) {
  try {
    SQLite::Statement q(impl_->db, "INSERT OR REPLACE INTO results(name, journal_seq, body) VALUES(?, ?, ?)");
    q.bind(1, name);
    q.bind(2, static_cast<std::int64_t>(result.journal_seq));
    q.bind(3, result.body.data(), int(result.body.size()));
    q.exec();
    return Ok{};
  } catch (const SQLite::Exception& e) {
    return Error{path_ + ": cannot write the result " + name + ": " + e.what()};
  }
}

std::optional<std::vector<std::uint8_t>> SessionStore::uiState(const std::string& key) const {
  try {
    SQLite::Statement q(impl_->db, "SELECT value FROM ui_state WHERE key = ?");
    q.bind(1, key);
    if (!q.executeStep()) return std::nullopt;
    return blobOf(q.getColumn(0));
  } catch (const SQLite::Exception&) {
    return std::nullopt;
  }
}

Status SessionStore::setUiState(const std::string& key, const std::vector<std::uint8_t>& value) {
  try {
    SQLite::Statement q(impl_->db, "INSERT OR REPLACE INTO ui_state(key, value) VALUES(?, ?)");
    q.bind(1, key);
    q.bind(2, value.data(), int(value.size()));
    q.exec();
    return Ok{};
  } catch (const SQLite::Exception& e) {
    return Error{path_ + ": cannot write the layout: " + e.what()};
  }
}

}  // namespace cicerone::io
