#include "core/io/session_store.h"

#include <gtest/gtest.h>
#include <SQLiteCpp/SQLiteCpp.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/io/journal_writer.h"
#include "core/io/session_schema.h"
#include "io_test_util.h"

namespace cicerone::io {
namespace {

using testing::TempDir;

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::shared_ptr<const sensors::Message> odometryAt(double t) {
  sensors::Odometry o;
  o.timestamp = t;
  o.pose = {t, -t, 0.1};
  return std::make_shared<const sensors::Message>(o);
}

/// A session with `n` odometry records in its journal, its writer closed.
std::string sessionWith(const TempDir& dir, const std::string& name, int n) {
  const std::string path = dir.file(name);
  EXPECT_TRUE(SessionStore::create(path, {{"title", "Museo"}}).ok());
  auto writer = JournalWriter::open(path);
  EXPECT_TRUE(writer.ok());
  for (int i = 0; i < n; ++i) (*writer)->record(odometryAt(i * 0.1));
  (*writer)->flush();
  return path;
}

TEST(SessionStore, ANewSessionHoldsItsMetaLayoutEditsAndResults) {
  TempDir dir;
  const std::string path = dir.file("a.cicerone");
  {
    auto store = SessionStore::create(path, {{"title", "Grotta"}});
    ASSERT_TRUE(store.ok()) << store.error().message;
    EXPECT_EQ((*store)->meta("title").value_or(""), "Grotta");
    EXPECT_TRUE((*store)->setUiState("layout", {1, 2, 3}).ok());
    EXPECT_TRUE((*store)->setEditHistory("topology", {{"{\"a\":1}", "{\"b\":2}", "{\"c\":3}"}, 2}).ok());
    EXPECT_TRUE((*store)->setResult("plan", {17, {9, 8, 7}}).ok());
  }
  auto store = SessionStore::open(path);
  ASSERT_TRUE(store.ok()) << store.error().message;
  EXPECT_EQ((*store)->schemaVersion(), SessionStore::kSchemaVersion);
  EXPECT_EQ((*store)->meta("application").value_or(""), "cicerone");
  EXPECT_EQ(*(*store)->uiState("layout"), (std::vector<std::uint8_t>{1, 2, 3}));
  auto history = (*store)->editHistory("topology");
  ASSERT_TRUE(history.ok());
  EXPECT_EQ(history->edits.size(), 3u);
  EXPECT_EQ(history->edits[1], "{\"b\":2}");
  EXPECT_EQ(history->applied, 2u);
  EXPECT_TRUE((*store)->editHistory("plan")->edits.empty());
  auto plan = (*store)->result("plan");
  ASSERT_TRUE(plan);
  EXPECT_EQ(plan->journal_seq, 17);
  EXPECT_EQ(plan->body, (std::vector<std::uint8_t>{9, 8, 7}));
  EXPECT_FALSE((*store)->result("grid"));
}

TEST(SessionStore, CreateRefusesAnExistingFile) {
  TempDir dir;
  const std::string path = dir.write("old.cicerone", "precious");
  auto store = SessionStore::create(path);
  ASSERT_FALSE(store.ok());
  EXPECT_EQ(bytesOf(path), "precious");
}

TEST(SessionStore, TheJournalComesBackInOrderAndGrowsAfterAReopen) {
  TempDir dir;
  const std::string path = sessionWith(dir, "j.cicerone", 500);
  {
    auto writer = JournalWriter::open(path);
    ASSERT_TRUE(writer.ok());
    (*writer)->record(odometryAt(50.0));
  }  // the destructor writes what is queued
  auto store = SessionStore::open(path, SessionStore::Mode::ReadOnly);
  ASSERT_TRUE(store.ok()) << store.error().message;
  auto summary = (*store)->journalSummary();
  ASSERT_TRUE(summary.ok());
  EXPECT_EQ(summary->records, 501);
  EXPECT_EQ(summary->per_kind[MessageKind::Odometry], 501);
  EXPECT_DOUBLE_EQ(summary->last_stamp, 50.0);
  std::int64_t after = 0;
  int seen = 0;
  for (;;) {
    auto chunk = (*store)->readJournal(after, 64);
    ASSERT_TRUE(chunk.ok());
    if (chunk->empty()) break;
    for (const auto& r : *chunk) {
      EXPECT_GT(r.seq, after);
      after = r.seq;
      auto m = decodeMessage(r.kind, r.payload.data(), r.payload.size(), (*store)->where(r.seq));
      ASSERT_TRUE(m.ok());
      const double expected = seen < 500 ? seen * 0.1 : 50.0;
      EXPECT_DOUBLE_EQ(std::get<sensors::Odometry>(*m).pose.x(), expected);
      ++seen;
    }
  }
  EXPECT_EQ(seen, 501);
}

/// Each bad file gives an error that names it, and its bytes are the same afterwards.
void expectRefused(const std::string& path, const std::string& words) {
  const std::string before = bytesOf(path);
  for (auto mode : {SessionStore::Mode::ReadWrite, SessionStore::Mode::ReadOnly}) {
    auto store = SessionStore::open(path, mode);
    ASSERT_FALSE(store.ok()) << path;
    EXPECT_NE(store.error().message.find(path), std::string::npos) << store.error().message;
    EXPECT_NE(store.error().message.find(words), std::string::npos) << store.error().message;
  }
  EXPECT_EQ(bytesOf(path), before) << "a failed open changed " << path;
}

TEST(SessionStore, ForeignFilesAreRefusedUntouched) {
  TempDir dir;
  expectRefused(dir.write("notes.cicerone", "robot log\n1 2 3\n"), "not an SQLite database");
  expectRefused(dir.write("empty.cicerone", ""), "not an SQLite database");
  const std::string other = dir.file("other.db");
  {
    SQLite::Database db(other, SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    db.exec("CREATE TABLE photos(id INTEGER)");
  }
  expectRefused(other, "no meta table");
  expectRefused(dir.file("missing.cicerone").c_str(), "no such session file");
}

TEST(SessionStore, ATruncatedSessionIsRefusedUntouched) {
  TempDir dir;
  const std::string path = sessionWith(dir, "t.cicerone", 3000);
  {
    // A checkpoint puts every page into the main file, as after a clean close.
    auto store = SessionStore::open(path);
    ASSERT_TRUE(store.ok());
  }
  const auto size = std::filesystem::file_size(path);
  ASSERT_GT(size, 40000u);
  const std::string cut = dir.file("cut.cicerone");
  std::filesystem::copy_file(path, cut);
  std::filesystem::resize_file(cut, size / 2);
  expectRefused(cut, "truncated");
}

TEST(SessionStore, ADamagedPageIsRefused) {
  TempDir dir;
  const std::string path = sessionWith(dir, "d.cicerone", 3000);
  { ASSERT_TRUE(SessionStore::open(path).ok()); }
  // Garble the second page (the first table's root) without changing the size.
  std::string bytes = bytesOf(path);
  const std::size_t page = 4096;
  for (std::size_t i = page; i < 2 * page; ++i) bytes[i] = char(0xA5);
  const std::string bad = dir.write("bad.cicerone", bytes);
  expectRefused(bad, "damaged");
}

TEST(SessionStore, ANewerSchemaIsRefusedAndAnOlderOneMigrated) {
  TempDir dir;
  const std::string newer = dir.file("newer.cicerone");
  ASSERT_TRUE(SessionStore::create(newer).ok());
  {
    SQLite::Database db(newer, SQLite::OPEN_READWRITE);
    db.exec("UPDATE meta SET value = '99' WHERE key = 'schema_version'");
  }
  expectRefused(newer, "newer Cicerone");

  const std::string old = dir.file("old.cicerone");
  {
    SQLite::Database db(old, SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    schema::createVersion1(db);
    db.exec("INSERT INTO journal(stamp, kind, payload) VALUES(1.0, 2, x'00')");
  }
  auto read_only = SessionStore::open(old, SessionStore::Mode::ReadOnly);
  ASSERT_FALSE(read_only.ok());  // reading only cannot migrate
  auto store = SessionStore::open(old);
  ASSERT_TRUE(store.ok()) << store.error().message;
  EXPECT_EQ((*store)->meta("schema_version").value_or(""), "2");
  EXPECT_TRUE((*store)->setUiState("view", {5}).ok());  // the table version 2 added
  EXPECT_EQ((*store)->journalSummary()->records, 1);
  EXPECT_TRUE((*store)->verify().ok());
}

TEST(SessionStore, AnEditHistoryThatContradictsItselfIsAnError) {
  TempDir dir;
  const std::string path = dir.file("e.cicerone");
  auto store = SessionStore::create(path);
  ASSERT_TRUE(store.ok());
  ASSERT_TRUE((*store)->setEditHistory("plan", {{"x"}, 1}).ok());
  {
    SQLite::Database db(path, SQLite::OPEN_READWRITE);
    db.exec("UPDATE edit_state SET applied = 5");
  }
  auto history = (*store)->editHistory("plan");
  ASSERT_FALSE(history.ok());
  EXPECT_NE(history.error().message.find("5 edits"), std::string::npos);
}

}  // namespace
}  // namespace cicerone::io
