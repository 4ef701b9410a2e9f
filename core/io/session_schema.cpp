#include "core/io/session_schema.h"

#include <string>

namespace cicerone::io::schema {
namespace {

// Version 1: the journal, the edits, the cached results.
constexpr const char* kVersion1 = R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE journal(seq INTEGER PRIMARY KEY, stamp REAL NOT NULL, kind INTEGER NOT NULL,
                     payload BLOB NOT NULL);
CREATE TABLE edits(layer TEXT NOT NULL, position INTEGER NOT NULL, body TEXT NOT NULL,
                   PRIMARY KEY(layer, position));
CREATE TABLE edit_state(layer TEXT PRIMARY KEY, applied INTEGER NOT NULL);
CREATE TABLE results(name TEXT PRIMARY KEY, journal_seq INTEGER NOT NULL, body BLOB NOT NULL);
)sql";

// Version 2: the curator's layout and view, so that reopening puts her where she left off.
constexpr const char* kVersion1To2 = R"sql(
CREATE TABLE ui_state(key TEXT PRIMARY KEY, value BLOB NOT NULL);
)sql";

void setVersion(SQLite::Database& db, int version) {
  SQLite::Statement q(db, "INSERT OR REPLACE INTO meta(key, value) VALUES('schema_version', ?)");
  q.bind(1, std::to_string(version));
  q.exec();
}

}  // namespace

void createVersion1(SQLite::Database& db) {
  db.exec(kVersion1);
  db.exec("INSERT INTO meta(key, value) VALUES('application', 'cicerone')");
  setVersion(db, 1);
}

void createLatest(SQLite::Database& db) {
  createVersion1(db);
  migrate(db, 1);
}

void migrate(SQLite::Database& db, int version) {
  if (version < 2) db.exec(kVersion1To2);
  setVersion(db, 2);
}

void configureConnection(SQLite::Database& db, bool writable) {
  db.setBusyTimeout(5000);
  if (!writable) return;
  db.exec("PRAGMA journal_mode=WAL");
  // FULL: in WAL mode each commit syncs the log, so a committed second survives power loss,
  // not just a killed process; commits come a few times a second, so the cost is small.
  db.exec("PRAGMA synchronous=FULL");
}

}  // namespace cicerone::io::schema
