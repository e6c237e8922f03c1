// `--filter method=psl,task=RS-*`: select cells of a grid by glob on method, task, seed, a parameter or a
// budget key.
#include <fmt/format.h>
#include <fnmatch.h>

#include <map>
#include <set>
#include <sstream>

#include "harness/api/errors.h"
#include "harness/grid/grid.h"
#include "harness/grid/yaml.h"

namespace harness {

namespace {

// The text a filter pattern is matched against; nullopt when the cell has no such key.
std::optional<std::string> CellValue(const Cell& cell, const std::string& key) {
  if (key == "method") return cell.method;
  if (key == "task") return cell.task;
  if (key == "seed") return std::to_string(cell.seed);
  if (cell.params.Has(key)) return ParamValueToString(cell.params.values().at(key));
  if (FindBudgetKey(key)) return ParamValueToString(GetBudgetValue(cell.budget, key));
  if (key == "budget") return cell.budget.name;
  return std::nullopt;
}

bool GlobMatches(const std::string& pattern, const std::string& text) {
  std::stringstream alternatives(pattern);
  std::string alternative;
  while (std::getline(alternatives, alternative, '|'))
    if (fnmatch(alternative.c_str(), text.c_str(), 0) == 0) return true;
  return false;
}

std::string Trim(const std::string& s) {
  size_t begin = s.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  size_t end = s.find_last_not_of(" \t");
  return s.substr(begin, end - begin + 1);
}

}  // namespace

CellFilter ParseCellFilter(const std::string& text) {
  CellFilter filter;
  if (Trim(text).empty()) return filter;
  std::stringstream terms(text);
  std::string term;
  while (std::getline(terms, term, ',')) {
    term = Trim(term);
    size_t eq = term.find('=');
    if (term.empty()) throw UsageError(fmt::format("--filter '{}': empty term (terms are KEY=GLOB, separated by ',')", text));
    if (eq == std::string::npos)
      throw UsageError(fmt::format("--filter '{}': term '{}' has no '=' (expected KEY=GLOB, e.g. task=RS-*)", text, term));
    std::string key = Trim(term.substr(0, eq));
    std::string pattern = Trim(term.substr(eq + 1));
    if (key.empty()) throw UsageError(fmt::format("--filter '{}': term '{}' has no key", text, term));
    if (pattern.empty()) throw UsageError(fmt::format("--filter '{}': term '{}' has no pattern", text, term));
    filter.terms.emplace_back(key, pattern);
  }
  return filter;
}

bool Matches(const CellFilter& filter, const Cell& cell) {
  std::map<std::string, bool> any_by_key;  // same key: OR; different keys: AND
  for (const auto& [key, pattern] : filter.terms) {
    std::optional<std::string> value = CellValue(cell, key);
    any_by_key[key] = any_by_key[key] || (value && GlobMatches(pattern, *value));
  }
  for (const auto& [key, any] : any_by_key)
    if (!any) return false;
  return true;
}

void CheckFilterKeys(const CellFilter& filter, const Grid& grid) {
  std::set<std::string> known = {"method", "task", "seed", "budget"};
  for (const std::string& k : BudgetKeyNames()) known.insert(k);
  for (const Cell& cell : grid.cells)
    for (const auto& [k, v] : cell.params.values()) known.insert(k);
  for (const auto& [key, pattern] : filter.terms)
    if (!known.count(key)) {
      std::vector<std::string> names(known.begin(), known.end());
      throw UsageError(fmt::format("--filter: '{}' is not a key of any cell of {}{}", key, grid.name,
                                   grid_yaml::DidYouMean(key, names)));
    }
}

}  // namespace harness
