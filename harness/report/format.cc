#include "harness/report/format.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <vector>

#include "harness/api/errors.h"

namespace harness {
namespace {

std::string BudgetLine(const ResultTable& t) {
  const methods::Budget& b = t.budget;
  // table2 gives e2e fewer episodes than psl: one schedule would misstate the others.
  if (t.budget_differs)
    return fmt::format("budget `{}`, whose training episodes and evaluations differ between methods: see the setting",
                       b.name);
  return fmt::format("budget `{}`: {} training episodes, an evaluation of {} episodes every {} training episodes",
                     b.name, b.train_episodes, b.eval_episodes, b.eval_every);
}

// The legend under every table: what each number means, what each method ran with, and what is missing. With
// `setting_lines` false the settings themselves are left to the caller (Markdown shows them as a table).
std::vector<std::string> Legend(const ResultTable& t, const TableOptions& o, bool setting_lines = true) {
  std::vector<std::string> lines = {
      fmt::format("ours: final success rate = the mean of a seed's last {} evaluation points (one for planners), then "
                  "mean ± sample std over n seeds ({}).",
                  kFinalPoints, BudgetLine(t)),
      "paper: the printed number (the paper trains 10K episodes, 7 seeds, 10 evaluation episodes; Sec. 4.3).",
      fmt::format("setting: what each method ran with, from its cells' recorded configs, beside the paper's{}; —: "
                  "the method has no such part.",
                  setting_lines ? "" : " (table below)")};
  if (setting_lines) {
    lines.push_back(SettingLine(PaperSetting()));
    for (const MethodSetting& s : t.settings) lines.push_back(SettingLine(s));
  }
  lines.push_back(
      "not run: the project has no cell for this row and column (method or task not available yet); "
      "pending (k/N): k of N cells finished; failed: cells failed before any evaluation point; done, no evaluation "
      "point: cells marked done that stored no curve (see psl-harness status); —: not printed.");
  if (o.show_max)
    lines.push_back("ours max: the maximum over evaluation points per seed, then mean ± std (optimistic; what the "
                    "official code logs as 'Max overall success rate').");
  for (const std::string& title : t.paper_titles)
    if (!title.empty()) lines.push_back("paper source: " + title);
  for (const std::string& note : t.notes) lines.push_back("note: " + note);
  return lines;
}

bool AnyFailures(const ResultTable& t) {
  for (const auto& row : t.entries)
    for (const TableEntry& e : row)
      if (!e.failures.empty()) return true;
  return false;
}

// Methods that record why episodes failed (fail.* metrics: planners, the Seq module) get a second table.
std::string FailureSection(const ResultTable& t) {
  if (!AnyFailures(t)) return "";
  std::string out = "\n### Why evaluation episodes failed\n\nShare of the evaluation episodes of the finished cells, "
                    "pooled over seeds, per recorded reason (`fail.<reason>` metrics).\n\n";
  std::string header = "| method |", rule = "|---|";
  for (const std::string& c : t.columns) {
    header += fmt::format(" {} |", ColumnTitle(t, c));
    rule += "---|";
  }
  out += header + "\n" + rule + "\n";
  for (size_t r = 0; r < t.rows.size(); ++r) {
    std::string line = fmt::format("| {} |", t.rows[r].label);
    bool any = false;
    for (const TableEntry& e : t.entries[r]) {
      line += fmt::format(" {} |", FailureText(e));
      any = any || !e.failures.empty();
    }
    if (any) out += line + "\n";
  }
  return out;
}

// Per row, the columns where our number lies within, above or below the paper's (VersusPaper).
std::string VersusSection(const ResultTable& t) {
  std::string out = "\n### Beside the paper\n\nWhere our mean lies against the paper's printed mean ± spread (the "
                    "spread read as the std over its seeds); (k/N): k of N seeds finished so far.\n\n"
                    "| method | within | above | below |\n|---|---|---|---|\n";
  bool any = false;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    std::map<std::string, std::vector<std::string>> by;
    for (size_t c = 0; c < t.columns.size(); ++c) {
      const TableEntry& e = t.entries[r][c];
      const std::string v = VersusPaper(e);
      if (v.empty()) continue;
      std::string name = ColumnTitle(t, t.columns[c]);
      if (e.finished < e.expected) name += fmt::format(" ({}/{})", e.finished, e.expected);
      by[v].push_back(name);
    }
    if (by.empty()) continue;
    any = true;
    out += fmt::format("| {} | {} | {} | {} |\n", t.rows[r].label, fmt::join(by["within"], ", "),
                       fmt::join(by["above"], ", "), fmt::join(by["below"], ", "));
  }
  return any ? out : "";
}

std::string MarkdownCell(const std::string& text) {
  std::string out;
  for (char ch : text) out += ch == '|' || ch == '*' ? std::string("\\") + ch : std::string(1, ch);
  return out;
}

// The settings as a table: the paper's first, then one row per method of the grid.
std::string SettingSection(const ResultTable& t) {
  std::string out = "\n### Setting\n\n| method | observation | poses | motion planning | execution | learner | budget "
                    "| exploration | seeds |\n|---|---|---|---|---|---|---|---|---|\n";
  std::vector<MethodSetting> rows = {PaperSetting()};
  rows.insert(rows.end(), t.settings.begin(), t.settings.end());
  for (const MethodSetting& s : rows) {
    const std::string name = s.in_paper ? s.method : s.method + " (not in the paper: a reference row of ours)";
    for (const std::string* field : {&name, &s.observation, &s.poses, &s.motion_planning, &s.execution, &s.learner,
                                     &s.budget, &s.exploration, &s.seeds})
      out += "| " + MarkdownCell(*field) + " ";
    out += "|\n";
  }
  return out;
}

std::string Markdown(const ResultTable& t, const TableOptions& o) {
  std::string out = fmt::format("## {}\n\n", t.grid_name);
  if (!t.description.empty()) out += t.description + "\n\n";
  std::string header = "| method |", rule = "|---|";
  for (const std::string& c : t.columns) {
    std::string title = ColumnTitle(t, c);
    header += fmt::format(" {0} ours |{1} {0} paper |", title, o.show_max ? fmt::format(" {} ours max |", title) : "");
    rule += o.show_max ? "---|---|---|" : "---|---|";
  }
  out += header + "\n" + rule + "\n";
  for (size_t r = 0; r < t.rows.size(); ++r) {
    out += fmt::format("| {} |", t.rows[r].label);
    for (const TableEntry& e : t.entries[r]) {
      out += fmt::format(" {} |", OursText(e, false));
      if (o.show_max) out += fmt::format(" {} |", OursText(e, true));
      out += fmt::format(" {} |", PaperText(e));
    }
    out += "\n";
  }
  out += "\n";
  for (const std::string& line : Legend(t, o, /*setting_lines=*/false)) out += "- " + line + "\n";
  return out + VersusSection(t) + SettingSection(t) + FailureSection(t);
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string quoted = "\"";
  for (char ch : s) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

std::string Number(double v) { return fmt::format("{:.4f}", v); }

std::string Csv(const ResultTable& t, const TableOptions& o) {
  std::string out =
      "row,method,setting,column_key,column,ours_final_mean,ours_final_std,ours_max_mean,ours_max_std,ours_n,"
      "cells_expected,cells_failed,ours_text,paper_mean,paper_spread,paper_spread_kind,budget,eval_episodes,failures,"
      "vs_paper\n";
  for (size_t r = 0; r < t.rows.size(); ++r) {
    std::string setting;
    for (const auto& [k, v] : t.rows[r].setting) {
      if (!setting.empty()) setting += ';';
      setting += fmt::format("{}={}", k, v);
    }
    for (size_t c = 0; c < t.columns.size(); ++c) {
      const TableEntry& e = t.entries[r][c];
      bool has = e.finished > 0;
      std::vector<std::string> f = {
          t.rows[r].label, t.rows[r].method, setting, t.column_key, t.columns[c],
          has ? Number(e.final_success.mean) : "", has ? Number(e.final_success.std) : "",
          has ? Number(e.max_success.mean) : "", has ? Number(e.max_success.std) : "",
          std::to_string(e.finished), std::to_string(e.expected), std::to_string(e.failed), OursText(e, false),
          e.paper ? Number(e.paper->mean) : "", e.paper && e.paper->spread ? Number(*e.paper->spread) : "",
          e.paper ? e.paper->spread_kind : "", t.budget.name, std::to_string(e.eval_episodes), FailureCounts(e),
          VersusPaper(e)};
      for (std::string& field : f) field = CsvField(field);
      out += fmt::format("{}\n", fmt::join(f.begin(), f.end(), ","));
    }
  }
  // The legend after the data, as comment lines (pandas: read_csv(..., comment='#')).
  for (const std::string& line : Legend(t, o)) out += "# " + line + "\n";
  return out;
}

std::string Latex(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    const char ch = s[i];
    if (s.compare(i, std::strlen("—"), "—") == 0) {
      out += "---";
      i += std::strlen("—") - 1;
    } else if (s.compare(i, std::strlen("±"), "±") == 0) {
      out += "$\\pm$";
      i += std::strlen("±") - 1;
    } else if (std::string("&%$#_{}").find(ch) != std::string::npos) {
      out += std::string("\\") + ch;
    } else if (ch == '~') {
      out += "\\textasciitilde{}";
    } else if (ch == '^') {
      out += "\\textasciicircum{}";
    } else if (ch == '\\') {
      out += "\\textbackslash{}";
    } else if (ch == '|' || ch == '<' || ch == '>') {
      out += fmt::format("\\text{}{{}}", ch == '|' ? "bar" : ch == '<' ? "less" : "greater");
    } else {
      out += ch;
    }
  }
  return out;
}

// "0.85 ± 0.21 (n=3)" -> "$0.85 \pm 0.21$ (n=3)"; the em dash becomes "--".
std::string LatexNumber(const std::string& text) {
  if (text == "—") return "--";
  const std::string pm = "±";
  size_t at = text.find(pm);
  if (at == std::string::npos) return Latex(text);
  size_t paren = text.find(" (", at);
  std::string mean = text.substr(0, at);
  std::string spread = text.substr(at + pm.size(), paren == std::string::npos ? paren : paren - at - pm.size());
  std::string rest = paren == std::string::npos ? "" : text.substr(paren);
  return "$" + mean + "\\pm" + spread + "$" + Latex(rest);
}

std::string LatexTable(const ResultTable& t, const TableOptions& o) {
  int per = o.show_max ? 3 : 2;
  std::string spec = "l";
  for (size_t c = 0; c < t.columns.size(); ++c) spec += o.show_max ? "|ccc" : "|cc";
  std::string out = fmt::format("% psl-harness table: {} ({})\n\\begin{{table}}[htbp]\n\\centering\n"
                                "\\begin{{tabular}}{{{}}}\n\\hline\n",
                                Latex(t.grid_name), Latex(BudgetLine(t)), spec);
  std::string top, sub = "method";
  for (size_t c = 0; c < t.columns.size(); ++c) {
    top += fmt::format(" & \\multicolumn{{{}}}{{c{}}}{{{}}}", per, c + 1 < t.columns.size() ? "|" : "",
                       Latex(ColumnTitle(t, t.columns[c])));
    sub += o.show_max ? " & ours & ours max & paper" : " & ours & paper";
  }
  out += top + " \\\\\n" + sub + " \\\\\n\\hline\n";
  for (size_t r = 0; r < t.rows.size(); ++r) {
    out += Latex(t.rows[r].label);
    for (const TableEntry& e : t.entries[r]) {
      out += " & " + LatexNumber(OursText(e, false));
      if (o.show_max) out += " & " + LatexNumber(OursText(e, true));
      out += " & " + LatexNumber(PaperText(e));
    }
    out += " \\\\\n";
  }
  out += "\\hline\n\\end{tabular}\n";
  // The caption holds the legend lines a reader needs to read the numbers (ours, the paper's, the settings);
  // the rest (how to read "not run", notes) follow as comments.
  std::vector<std::string> caption, comments;
  for (const std::string& line : Legend(t, o)) {
    const bool in_caption = line.rfind("ours", 0) == 0 || line.rfind("paper:", 0) == 0 || line.rfind("setting", 0) == 0;
    if (in_caption) caption.push_back(Latex(line));
    else comments.push_back("% " + line + "\n");
  }
  out += fmt::format("\\caption{{{}: {}}}\n\\end{{table}}\n", Latex(t.grid_name), fmt::join(caption, " "));
  for (const std::string& line : comments) out += line;
  return out;
}

}  // namespace

std::string ColumnTitle(const ResultTable& t, const std::string& column) {
  return t.column_key == "task" ? column : fmt::format("{}={}", t.column_key, column);
}

TableFormat ParseTableFormat(const std::string& name) {
  if (name == "md") return TableFormat::kMarkdown;
  if (name == "csv") return TableFormat::kCsv;
  if (name == "latex") return TableFormat::kLatex;
  throw UsageError(fmt::format("--format: unknown format '{}' (use md, csv or latex)", name));
}

std::string OursText(const TableEntry& e, bool max_over_evals) {
  if (e.expected == 0) return "not run";
  if (e.finished == 0 && e.failed > 0) return fmt::format("failed ({}/{})", e.failed, e.expected);
  if (e.finished == 0 && e.done_empty > 0) return fmt::format("done, no evaluation point ({}/{})", e.done_empty, e.expected);
  if (e.finished == 0) return fmt::format("pending (0/{})", e.expected);
  const SeedSummary& s = max_over_evals ? e.max_success : e.final_success;
  std::string n = e.finished == e.expected ? fmt::format("n={}", s.n) : fmt::format("n={}/{}", s.n, e.expected);
  if (e.failed > 0) n += fmt::format(", {} failed", e.failed);
  return fmt::format("{:.2f} ± {:.2f} ({})", s.mean, s.std, n);
}

std::string FailureText(const TableEntry& e) {
  if (e.failures.empty()) return e.finished > 0 && e.eval_episodes > 0 ? "none" : "—";
  std::vector<std::pair<double, std::string>> by_count;
  for (const auto& [reason, count] : e.failures) by_count.push_back({-count, reason});
  std::sort(by_count.begin(), by_count.end());
  std::string out;
  for (const auto& [neg, reason] : by_count) {
    if (!out.empty()) out += ", ";
    out += e.eval_episodes > 0 ? fmt::format("{} {:.2f}", reason, -neg / static_cast<double>(e.eval_episodes))
                               : fmt::format("{} {:g}", reason, -neg);
  }
  return e.eval_episodes > 0 ? fmt::format("{} (of {})", out, e.eval_episodes) : out;
}

std::string FailureCounts(const TableEntry& e) {
  std::string out;
  for (const auto& [reason, count] : e.failures) out += fmt::format("{}{}={:g}", out.empty() ? "" : ";", reason, count);
  return out;
}

std::string VersusPaper(const TableEntry& e) {
  if (!e.paper || e.finished == 0) return "";
  const double gap = e.final_success.mean - e.paper->mean;
  if (std::abs(gap) <= e.paper->spread.value_or(0.0) + 0.005) return "within";
  return gap > 0 ? "above" : "below";
}

std::string PaperText(const TableEntry& e) {
  if (!e.paper) return "—";
  if (!e.paper->spread) return fmt::format("{:.2f}", e.paper->mean);
  return fmt::format("{:.2f} ± {:.2f}", e.paper->mean, *e.paper->spread);
}

std::string RenderTable(const ResultTable& table, TableFormat format, const TableOptions& options) {
  switch (format) {
    case TableFormat::kMarkdown: return Markdown(table, options);
    case TableFormat::kCsv: return Csv(table, options);
    case TableFormat::kLatex: return LatexTable(table, options);
  }
  return "";
}

}  // namespace harness
