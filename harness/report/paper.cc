#include "harness/report/paper.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/api/errors.h"

namespace harness {
namespace {

const std::vector<std::string> kHeader = {"paper_label", "method", "task", "setting", "mean", "spread",
                                          "spread_kind"};

std::string Trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r");
  size_t e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// Splits on commas into exactly kHeader.size() fields; the last field takes the rest of the line, so the
// free-text spread_kind may contain commas. Quotes are not interpreted.
std::vector<std::string> SplitRow(const std::string& line) {
  std::vector<std::string> fields;
  size_t start = 0;
  while (fields.size() + 1 < kHeader.size()) {
    size_t comma = line.find(',', start);
    if (comma == std::string::npos) break;
    fields.push_back(Trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
  fields.push_back(Trim(line.substr(start)));
  return fields;
}

double ParseNumber(const std::string& text, const std::string& where, const std::string& column) {
  size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    throw UsageError(fmt::format("{}: {}: '{}' is not a number", where, column, text));
  return value;
}

std::map<std::string, std::string> ParseSetting(const std::string& text, const std::string& where) {
  std::map<std::string, std::string> setting;
  std::stringstream parts(text);
  std::string pair;
  while (std::getline(parts, pair, ';')) {
    if (Trim(pair).empty()) continue;
    size_t eq = pair.find('=');
    if (eq == std::string::npos)
      throw UsageError(fmt::format("{}: setting: '{}' is not key=value", where, Trim(pair)));
    setting[Trim(pair.substr(0, eq))] = Trim(pair.substr(eq + 1));
  }
  return setting;
}

void ReadComment(const std::string& line, PaperTable* table) {
  std::string body = Trim(line.substr(1));
  if (table->title.empty()) table->title = body;
  if (body.rfind("grids:", 0) != 0) return;
  std::stringstream names(body.substr(6));
  std::string name;
  while (std::getline(names, name, ',')) {
    name = Trim(name);
    if (!name.empty() && name.front() != '(') table->grids.push_back(name);
  }
}

PaperNumber ParseNumberRow(const std::vector<std::string>& f, const std::string& where) {
  if (f.size() != kHeader.size())
    throw UsageError(fmt::format("{}: expected {} columns, found {}", where, kHeader.size(), f.size()));
  PaperNumber n;
  n.label = f[0];
  n.method = f[1];
  n.task = f[2];
  n.setting = ParseSetting(f[3], where);
  n.mean = ParseNumber(f[4], where, "mean");
  if (!f[5].empty()) n.spread = ParseNumber(f[5], where, "spread");
  n.spread_kind = f[6];
  if (n.method.empty() || n.task.empty()) throw UsageError(fmt::format("{}: method and task must be set", where));
  return n;
}

}  // namespace

PaperTable ParsePaperTable(const std::string& text, const std::string& path) {
  PaperTable table;
  table.path = path;
  std::stringstream lines(text);
  std::string line;
  bool header_seen = false;
  for (int number = 1; std::getline(lines, line); ++number) {
    std::string where = fmt::format("{}:{}", path, number);
    if (Trim(line).empty()) continue;
    if (line[0] == '#') {
      ReadComment(line, &table);
    } else if (!header_seen) {
      if (SplitRow(line) != kHeader)
        throw UsageError(fmt::format("{}: header must be '{}'", where, fmt::join(kHeader, ",")));
      header_seen = true;
    } else {
      table.numbers.push_back(ParseNumberRow(SplitRow(line), where));
    }
  }
  if (!header_seen) throw UsageError(fmt::format("{}: no header line '{}'", path, fmt::join(kHeader, ",")));
  return table;
}

PaperTable LoadPaperTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UsageError(fmt::format("{}: cannot read the paper table", path));
  std::stringstream text;
  text << in.rdbuf();
  return ParsePaperTable(text.str(), path);
}

namespace {

// Every *.csv in `dir`, sorted by file name; empty if `dir` is missing.
std::vector<PaperTable> AllPaperTables(const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<std::string> paths;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return {};
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".csv") paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  std::vector<PaperTable> tables;
  for (const std::string& path : paths) tables.push_back(LoadPaperTable(path));
  return tables;
}

}  // namespace

std::vector<PaperTable> PaperTablesForGrid(const std::string& dir, const std::string& grid_name) {
  std::vector<PaperTable> tables;
  for (PaperTable& table : AllPaperTables(dir))
    if (std::find(table.grids.begin(), table.grids.end(), grid_name) != table.grids.end())
      tables.push_back(std::move(table));
  return tables;
}

std::set<std::string> PaperMethods(const std::string& dir) {
  std::set<std::string> methods;
  for (const PaperTable& table : AllPaperTables(dir))
    for (const PaperNumber& n : table.numbers) methods.insert(n.method);
  return methods;
}

std::string DefaultPaperDir() { return std::string(PSL_SOURCE_DIR) + "/results/paper"; }

}  // namespace harness
