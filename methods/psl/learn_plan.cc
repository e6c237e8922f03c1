#include "methods/psl/learn_plan.h"

#include <fmt/format.h>

#include <mutex>
#include <stdexcept>

#include "envs/registry.h"
#include "methods/llm/llm_config.h"
#include "methods/plan/make.h"
#include "methods/psl/learn_bad_plan.h"

namespace methods::psl {
namespace {

seq::SeqStep ToSeqStep(const envs::TaskInfo& task, const plan::GroundedStep& g) {
  seq::SeqStep s;
  s.condition = seq::ConditionFromString(g.step.condition);
  s.object = g.grounding.target.object_index;
  s.region = g.grounding.target.region_index;
  s.label = g.step.region;
  if (s.object < 0 && s.region >= 0) s.object = task.regions[s.region].object_index;
  return s;
}

// The task's stored paper plan, grounded by exact label.
LearnPlan StoredPlan(const envs::TaskInfo& task) {
  LearnPlan out;
  out.source = fmt::format("the stored plan of task {} (psl.plan=task)", task.name);
  out.error_key = "psl.plan";
  try {
    out.steps = seq::GroundPlanExact(task);
  } catch (const std::invalid_argument& e) {
    out.error = fmt::format("{}: {}; the scene has {}", out.source, e.what(), plan::SceneTargets(task));
  }
  return out;
}

// A recorded answer's step that names nothing in the scene: an error in the file, not a hallucination to drop.
std::string RecordedNoMatch(const envs::TaskInfo& task, const plan::PlanResult& plan, const std::string& source) {
  for (const plan::DroppedStep& d : plan.dropped) {
    if (d.reason != plan::DropReason::kNoMatch) continue;
    return fmt::format("{}: stage {} of {} ('{}', {}) names no object or region of task {}; the scene has {}", source,
                       d.index + 1, plan.parsed.steps.size(), d.step.region, d.step.condition, task.name,
                       plan::SceneTargets(task));
  }
  return "";
}

// The Plan module's plan (llm.* backend).
LearnPlan ModulePlan(const envs::TaskInfo& task, const harness::ParamSet& params) {
  LearnPlan out;
  const llm::LlmConfig llm_config = llm::LlmConfigFromParams(params);
  const std::unique_ptr<llm::Backend> backend = llm::MakeBackend(llm_config);
  const plan::PlanResult plan = plan::MakePlan(task, plan::PlanConfigFromParams(params), *backend);
  out.metrics = plan.Metrics();
  const bool recorded = llm_config.backend == llm::BackendKind::kRecorded;
  out.source = plan.completion.origin.empty()
                   ? fmt::format("the {} answer of model {}", NameOf(llm::kBackendNames, llm_config.backend),
                                 llm_config.model)
                   : fmt::format("the {} answer {}", recorded ? "recorded" : "live (recorded to)",
                                 plan.completion.origin);
  out.error_key = recorded ? "llm.store" : "psl.plan";
  if (!plan) {
    out.error = fmt::format("psl: task {}: the Plan module returned no plan ({}: {})", task.name, AsString(plan.status),
                            plan.error);
    return out;
  }
  if (recorded) out.error = RecordedNoMatch(task, plan, out.source);
  for (const plan::GroundedStep& g : plan.grounded) out.steps.push_back(ToSeqStep(task, g));
  return out;
}

// TaskInfo of a registered task, built once per process.
const envs::TaskInfo& CachedTaskInfo(const std::string& task) {
  static std::mutex mutex;
  static std::map<std::string, envs::TaskInfo> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(task);
  if (it == cache.end()) it = cache.emplace(task, envs::MakeEnv(task)->task()).first;
  return it->second;
}

}  // namespace

LearnPlan ResolvePlan(const envs::TaskInfo& task, PlanChoice choice, const harness::ParamSet& params) {
  LearnPlan out = choice == PlanChoice::kTask ? StoredPlan(task) : ModulePlan(task, params);
  if (!out.ok()) return out;
  CorruptedPlan bad = CorruptPlan(task, std::move(out.steps), CorruptionOf(choice));
  if (!bad.ok()) {
    out.error = fmt::format("{} (plan from {})", bad.error, out.source);
    out.error_key = "psl.plan";
    return out;
  }
  out.steps = std::move(bad.steps);
  out.metrics["psl.plan_stages"] = static_cast<double>(out.steps.size());
  out.metrics["psl.plan_corrupted"] = CorruptionOf(choice) == PlanCorruption::kNone ? 0.0 : 1.0;
  return out;
}

LearnPlan PlanForLearning(const envs::TaskInfo& task, PlanChoice choice, const harness::ParamSet& params) {
  LearnPlan out = ResolvePlan(task, choice, params);
  if (!out.ok()) throw std::runtime_error(out.error);
  return out;
}

std::optional<ParamProblem> CheckPslCell(const std::string& task, const harness::ParamSet& params) {
  const PslConfig config = PslParamTable().Read(params);
  const bool live = config.plan != PlanChoice::kTask &&
                    llm::LlmConfigFromParams(params).backend != llm::BackendKind::kRecorded;
  if (live || !envs::HasTask(task)) return std::nullopt;  // known when the cell runs; an unknown task is the grid's
  try {
    const LearnPlan plan = ResolvePlan(CachedTaskInfo(task), config.plan, params);
    if (plan.ok()) return std::nullopt;
    return ParamProblem{plan.error_key, plan.error};
  } catch (const std::logic_error& e) {  // a broken llm.* setting or prompts folder, say where it showed
    return ParamProblem{"psl.plan", fmt::format("the plan of this cell cannot be made: {}", e.what())};
  }
}

}  // namespace methods::psl
