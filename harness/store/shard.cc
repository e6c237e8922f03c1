#include "harness/store/shard.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <stdexcept>

namespace harness {
namespace fs = std::filesystem;
namespace {

std::string AttemptStem(int64_t attempt) { return fmt::format("attempt-{:04d}", attempt); }

// Writes `text` next to `path` and renames it over `path` (atomic on POSIX filesystems, NFS included).
void WriteAtomically(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  const std::string tmp = fmt::format("{}.tmp.{}", path, getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", tmp));
  }
  fs::rename(tmp, path);
}

nlohmann::json LiveJson(const LiveState& l) {
  return {{"status", l.status},         {"host", l.host},           {"pid", l.pid},
          {"slurm_job", l.slurm_job},   {"started_at", l.started_at}, {"heartbeat", l.heartbeat},
          {"ended_at", l.ended_at},     {"fresh_start", l.fresh_start}};
}

}  // namespace

std::string ShardCellFile(const std::string& dir, const std::string& id) {
  return (fs::path(dir) / "cells" / (id + ".json")).string();
}
std::string ShardDirOf(const std::string& dir, const std::string& id) { return (fs::path(dir) / "shards" / id).string(); }
std::string ShardDbPath(const std::string& dir, const std::string& id, int64_t attempt) {
  return (fs::path(ShardDirOf(dir, id)) / (AttemptStem(attempt) + ".db")).string();
}
std::string ShardLivePath(const std::string& dir, const std::string& id, int64_t attempt) {
  return (fs::path(ShardDirOf(dir, id)) / (AttemptStem(attempt) + ".live")).string();
}
std::string ShardCheckpointDir(const std::string& dir, const std::string& id) {
  return (fs::path(dir) / "checkpoints" / id).string();
}
std::string ShardLogPath(const std::string& dir, const std::string& id) {
  return (fs::path(dir) / "logs" / (id + ".log")).string();
}

void WriteCellFile(const std::string& dir, const Cell& cell, const std::string& experiment, int64_t attempts_before) {
  const nlohmann::json j = {{"id", cell.id}, {"experiment", experiment}, {"config", cell.config},
                            {"attempts_before", attempts_before}};
  WriteAtomically(ShardCellFile(dir, cell.id), j.dump(1) + "\n");
}

CellFile ReadCellFile(const std::string& dir, const std::string& id) {
  const std::string path = ShardCellFile(dir, id);
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("no cell file {} (was the cell submitted from this directory?)", path));
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    if (j.at("id").get<std::string>() != id) throw std::runtime_error("its id is " + j.at("id").get<std::string>());
    return CellFile{j.at("experiment").get<std::string>(), j.at("config"), j.at("attempts_before").get<int64_t>()};
  } catch (const std::exception& e) {
    throw std::runtime_error(fmt::format("{} is not a cell file of {}: {}", path, id, e.what()));
  }
}

void WriteLive(const std::string& path, const LiveState& live) { WriteAtomically(path, LiveJson(live).dump() + "\n"); }

std::optional<LiveState> ReadLive(const std::string& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    LiveState l;
    l.status = j.at("status");
    l.host = j.at("host");
    l.pid = j.at("pid");
    l.slurm_job = j.at("slurm_job");
    l.started_at = j.at("started_at");
    l.heartbeat = j.at("heartbeat");
    l.ended_at = j.at("ended_at");
    l.fresh_start = j.value("fresh_start", false);
    return l;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

bool LiveHolderAlive(const LiveState& live, double now, double stale_after_s) {
  CellRow row;
  row.status = live.status;
  row.host = live.host;
  row.pid = live.pid;
  row.heartbeat = live.heartbeat;
  row.started_at = live.started_at;
  return HolderAlive(row, now, stale_after_s);
}

std::vector<int64_t> ShardAttempts(const std::string& dir, const std::string& id) {
  std::set<int64_t> attempts;
  std::error_code ec;
  static const std::regex kName(R"(attempt-(\d+)\.(db|live))");
  for (const auto& entry : fs::directory_iterator(ShardDirOf(dir, id), ec)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, m, kName)) attempts.insert(std::stoll(m[1]));
  }
  return {attempts.begin(), attempts.end()};
}

int64_t ClaimShardAttempt(const std::string& dir, const std::string& id, int64_t attempts_before,
                          const LiveState& live) {
  fs::create_directories(ShardDirOf(dir, id));
  for (int tries = 0; tries < 1000; ++tries) {
    const std::vector<int64_t> existing = ShardAttempts(dir, id);
    const int64_t attempt = std::max(existing.empty() ? 0 : existing.back(), attempts_before) + 1;
    const std::string path = ShardLivePath(dir, id, attempt);
    const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0 && errno == EEXIST) continue;  // another task took this number first
    if (fd < 0) throw std::runtime_error(fmt::format("cannot create {}: {}", path, std::strerror(errno)));
    close(fd);
    WriteLive(path, live);
    return attempt;
  }
  throw std::runtime_error(fmt::format("cannot claim an attempt number in {}", ShardDirOf(dir, id)));
}

Store OpenShard(const std::string& path, bool create) {
  if (create) {
    fs::remove(path);
    fs::remove(path + "-journal");
  }
  Store shard = Store::Open(path, create, Journal::kRollback);
  if (create) shard.Migrate();
  return shard;
}

std::optional<CellRow> ReadShardRow(const std::string& path, const std::string& id, std::string* problem) {
  try {
    if (!fs::exists(path)) throw std::runtime_error("no shard file (its worker died before creating it?)");
    Store shard = OpenShard(path, false);
    Stmt check(shard.db(), "PRAGMA quick_check");
    if (!check.Step() || check.Text(0) != "ok")
      throw std::runtime_error(fmt::format("SQLite quick_check: {}", check.Text(0)));
    shard.RequireCurrentSchema();
    std::optional<CellRow> row = LoadCell(shard, id);
    if (!row) throw std::runtime_error(fmt::format("it has no cells row for {}", id));
    return row;
  } catch (const std::exception& e) {
    *problem = e.what();
    return std::nullopt;
  }
}

void RemoveShards(const std::string& dir, const std::string& id) {
  fs::remove_all(ShardDirOf(dir, id));
  fs::remove_all(ShardCheckpointDir(dir, id));
}

}  // namespace harness
