// The SQLite store: one database file (default results/psl.db) shared by the launcher and every worker process.
// WAL mode (readers never block the single writer), busy_timeout (writers wait instead of failing with
// "database is locked"), and BEGIN IMMEDIATE for every write transaction (the write lock is taken up front, so
// two writers never deadlock upgrading a read). WAL needs all processes on one host and a local filesystem.
// The schema is versioned; the launcher migrates it once before any worker starts (schema.cc).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

struct sqlite3;
struct sqlite3_stmt;

namespace harness {

// One prepared statement. Bind parameters are 1-based, as in SQLite.
class Stmt {
 public:
  Stmt(sqlite3* db, std::string_view sql);
  ~Stmt();
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;

  Stmt& Bind(int i, int64_t v);
  Stmt& Bind(int i, int v) { return Bind(i, static_cast<int64_t>(v)); }
  Stmt& Bind(int i, double v);
  Stmt& Bind(int i, const std::string& v);
  Stmt& Bind(int i, const char* v) { return Bind(i, std::string(v)); }
  Stmt& BindNull(int i);
  // Steps once; true while a row is available.
  bool Step();
  // Runs a statement that returns no rows.
  void Run();
  int64_t Int(int col) const;
  double Double(int col) const;
  std::string Text(int col) const;  // "" for NULL
  bool IsNull(int col) const;
  int ColumnCount() const;
  std::string ColumnName(int col) const;
  void Reset();

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
  std::string sql_;
};

// How a database file keeps its transactions: WAL for the main store (many processes of one host), a rollback
// journal with exclusive locking for a shard (one writing process, on any filesystem; store/shard.h).
enum class Journal { kWal, kRollback };

class Store {
 public:
  // Opens (creating when `create` and missing, with its directory) and sets WAL, busy_timeout and
  // synchronous=NORMAL (durable against process crashes, which is what cells face). Throws naming the path.
  static Store Open(const std::string& path, bool create = true, Journal journal = Journal::kWal);
  // Opens an existing database for reading only; throws UsageError when it does not exist.
  static Store OpenReadOnly(const std::string& path);
  Store(Store&& other) noexcept;
  Store& operator=(Store&& other) noexcept;
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;
  ~Store();

  sqlite3* db() const { return db_; }
  const std::string& path() const { return path_; }
  // Runs one or more statements without results.
  void Exec(const std::string& sql);
  // Rows changed by the last INSERT/UPDATE/DELETE on this connection.
  int64_t Changes() const;

  // The schema version stored in the file (0 for an empty file).
  int SchemaVersion();
  // Brings the schema to `target` (default: current), one migration per transaction. Launcher only.
  void Migrate(int target = -1);
  // Throws a clear error unless the schema is exactly current (workers never migrate).
  void RequireCurrentSchema();

 private:
  Store(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  sqlite3* db_ = nullptr;
  std::string path_;
};

// The current schema version (see schema.cc for the history).
int CurrentSchemaVersion();

// BEGIN IMMEDIATE ... COMMIT; rolls back when destroyed uncommitted (an exception unwound through it).
class WriteTxn {
 public:
  explicit WriteTxn(Store& store);
  ~WriteTxn();
  WriteTxn(const WriteTxn&) = delete;
  WriteTxn& operator=(const WriteTxn&) = delete;
  void Commit();

 private:
  Store& store_;
  bool done_ = false;
};

// Seconds since the Unix epoch, as stored in every *_at / heartbeat column.
double NowSeconds();

}  // namespace harness
