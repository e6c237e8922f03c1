// `psl-harness list tasks|methods` and `psl-harness params METHOD`.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <memory>

#include "envs/registry.h"
#include "harness/cli/cli.h"
#include "harness/grid/budgets.h"
#include "methods/method.h"

namespace harness::cli {
namespace {

void ListTasks() {
  for (const std::string& name : envs::TaskNames()) {
    const std::unique_ptr<envs::Env> env = envs::MakeEnv(name);
    const envs::TaskInfo& t = env->task();
    fmt::print("{:<16} {:<10} horizon {:>4}  action_dim {}  {}\n", t.name, t.suite, t.horizon, t.action_dim,
               t.description);
  }
}

void ListMethods() {
  for (const methods::MethodInfo& m : methods::Methods())
    fmt::print("{:<12} {:>3} params  {}\n", m.name, m.params.size(), m.doc);
}

std::string Range(const ParamSpec& p) {
  if (!p.choices.empty()) {
    std::string out;
    for (const std::string& c : p.choices) out += (out.empty() ? "" : "|") + c;
    return out;
  }
  if (!p.min && !p.max) return "-";
  return fmt::format("[{}, {}]", p.min ? fmt::format("{}", *p.min) : "-inf", p.max ? fmt::format("{}", *p.max) : "inf");
}

// Columns as wide as their longest entry, so long choice lists stay aligned.
void PrintParams(const std::vector<ParamSpec>& params) {
  size_t name_w = 4, default_w = 7, range_w = 5;
  for (const ParamSpec& p : params) {
    name_w = std::max(name_w, p.name.size());
    default_w = std::max(default_w, ParamValueToString(p.default_value).size());
    range_w = std::max(range_w, Range(p).size());
  }
  auto row = [&](const std::string& name, const std::string& type, const std::string& def, const std::string& range,
                 const std::string& doc) {
    fmt::print("{:<{}}  {:<6}  {:<{}}  {:<{}}  {}\n", name, name_w, type, def, default_w, range, range_w, doc);
  };
  row("name", "type", "default", "range", "doc");
  for (const ParamSpec& p : params)
    row(p.name, ParamTypeName(p.type), ParamValueToString(p.default_value), Range(p),
        p.added_later ? p.doc + " [added later: at its default, not in cell ids]" : p.doc);
}

void Params(const std::string& name) {
  if (name == "budget") {
    PrintParams(BudgetKeys());
    return;
  }
  const methods::MethodInfo* m = methods::FindMethod(name);
  if (!m) {
    std::string known;
    for (const methods::MethodInfo& x : methods::Methods()) known += (known.empty() ? "" : ", ") + x.name;
    throw UsageError(fmt::format("params: unknown method '{}' (known: {}; or 'budget')", name, known));
  }
  fmt::print("{}: {}\n", m->name, m->doc);
  PrintParams(m->params);
}

}  // namespace

void AddListCommand(CLI::App& app) {
  auto what = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("list", "list registered tasks or methods");
  cmd->add_option("what", *what, "tasks | methods")->required()->check(CLI::IsMember({"tasks", "methods"}));
  cmd->callback([what] { *what == "tasks" ? ListTasks() : ListMethods(); });
}

void AddParamsCommand(CLI::App& app) {
  auto name = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("params", "the parameters a method declares (name, type, default, range, doc); "
                                               "`params budget` lists the budget keys");
  cmd->add_option("method", *name, "method name, or 'budget'")->required();
  cmd->callback([name] { Params(*name); });
}

}  // namespace harness::cli
