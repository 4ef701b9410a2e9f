#pragma once

// Internal to the session store: the tables, by schema version, and the migrations between.

#include <SQLiteCpp/Database.h>

namespace cicerone::io::schema {

/// Creates the newest schema in an empty database (inside the caller's transaction).
void createLatest(SQLite::Database& db);
/// Brings a database from `version` to the newest schema (inside the caller's transaction).
void migrate(SQLite::Database& db, int version);
/// Only version 1's tables: for the migration tests, which need an old file.
void createVersion1(SQLite::Database& db);
/// The connection settings every session connection uses (WAL, full sync at each commit).
void configureConnection(SQLite::Database& db, bool writable);

}  // namespace cicerone::io::schema
