// psl-llm: look at and record the LLM side of the Plan module without running a cell.
//   psl-llm list                               App. G tasks and whether their PSL prompt is recorded
//   psl-llm prompt --task RS-Can [--saycan]    the prompt MakePlan (or SayCan) sends
//   psl-llm ask --task RS-Can [--saycan] [--backend openai --record ...]
//                                              ask the backend, print key, answer and parsed steps
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <stdexcept>

#include "methods/llm/llm_config.h"
#include "methods/llm/prompt_library.h"
#include "methods/llm/recorded_backend.h"
#include "methods/llm/response_store.h"
#include "methods/plan/make.h"
#include "methods/plan/parse.h"

namespace {

struct Options {
  std::string task;
  bool saycan = false;
  llm::LlmConfig llm;
  std::string backend{harness::NameOf(llm::kBackendNames, llm::LlmConfig{}.backend)};  // --backend, parsed in main
};

llm::CompletionRequest BuildRequest(const llm::PromptLibrary& library, const Options& o) {
  const llm::PaperTask* task = library.FindTask(o.task);
  if (task == nullptr) throw std::invalid_argument(fmt::format("task '{}' is not in prompts/tasks.yaml", o.task));
  llm::CompletionRequest r;
  r.model = o.llm.model;
  r.temperature = o.llm.temperature;
  r.system = methods::plan::PlanConfig().system;
  r.prompt = o.saycan ? library.SayCanPrompt(task->suite, task->description) : library.PslPrompt(task->description);
  return r;
}

int List(const llm::PromptLibrary& library, const Options& o) {
  const llm::ResponseStore store(o.llm.store.empty() ? llm::DefaultStoreDir() : std::filesystem::path(o.llm.store));
  for (const auto& task : library.tasks()) {
    Options one = o;
    one.task = task.name;
    const auto request = BuildRequest(library, one);
    std::printf("%-16s %-10s %-8s %s\n", task.name.c_str(), task.suite.c_str(),
                store.Find(request) ? "recorded" : "missing", llm::ResponseStore::Key(request).substr(0, 16).c_str());
  }
  return 0;
}

int Ask(const llm::PromptLibrary& library, const Options& o) {
  const auto request = BuildRequest(library, o);
  auto backend = llm::MakeBackend(o.llm);
  const llm::Completion c = backend->Complete(request);
  std::printf("key: %s\nstatus: %s (attempts %d)\n", llm::ResponseStore::Key(request).c_str(),
              llm::AsString(c.status).c_str(), c.attempts);
  if (!c) {
    std::fprintf(stderr, "%s\n", c.error.c_str());
    return 1;
  }
  std::printf("answer: %s\n", c.text.c_str());
  if (!o.saycan) {
    const auto parsed = methods::plan::ParsePlan(c.text);
    std::printf("parsed (%s):\n", methods::plan::AsString(parsed.status).c_str());
    for (const auto& s : parsed.steps) std::printf("  (%s, %s)\n", s.region.c_str(), s.condition.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"psl-llm: prompts, recorded answers and live LLM calls of the Plan module"};
  app.require_subcommand(1);
  Options o;
  auto* list = app.add_subcommand("list", "App. G tasks and whether their prompt is recorded");
  auto* prompt = app.add_subcommand("prompt", "print the prompt for a task");
  auto* ask = app.add_subcommand("ask", "ask the configured backend for a task's plan");
  for (auto* sub : {list, prompt, ask}) {
    sub->add_flag("--saycan", o.saycan, "the SayCan prompt (App. E.4) instead of PSL's");
    sub->add_option("--model", o.llm.model, "llm.model")->capture_default_str();
    sub->add_option("--temperature", o.llm.temperature, "llm.temperature")->capture_default_str();
    sub->add_option("--store", o.llm.store, "llm.store (default prompts/recorded)");
  }
  for (auto* sub : {prompt, ask}) sub->add_option("--task", o.task, "task name, e.g. RS-Can")->required();
  ask->add_option("--backend", o.backend, "llm.backend: recorded | openai")->capture_default_str();
  ask->add_option("--base-url", o.llm.base_url, "llm.base_url")->capture_default_str();
  ask->add_option("--api-key-env", o.llm.api_key_env, "llm.api_key_env")->capture_default_str();
  ask->add_option("--timeout", o.llm.timeout_s, "llm.timeout_s")->capture_default_str();
  ask->add_option("--retries", o.llm.retries, "llm.retries")->capture_default_str();
  ask->add_flag("--record", o.llm.record, "llm.record: store the live answer");
  CLI11_PARSE(app, argc, argv);
  try {
    o.llm.backend = harness::ParseByName(llm::kBackendNames, o.backend, "--backend");
    const llm::PromptLibrary library;
    if (list->parsed()) return List(library, o);
    if (prompt->parsed()) {
      std::printf("%s\n", BuildRequest(library, o).prompt.c_str());
      return 0;
    }
    return Ask(library, o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "psl-llm: %s\n", e.what());
    return 2;
  }
}
