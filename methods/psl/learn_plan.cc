#include "methods/psl/learn_plan.h"

#include <fmt/format.h>

#include <stdexcept>

#include "methods/llm/llm_config.h"
#include "methods/plan/make.h"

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

}  // namespace

LearnPlan PlanForLearning(const envs::TaskInfo& task, PlanSource source, const harness::ParamSet& params) {
  LearnPlan out;
  if (source == PlanSource::kTask) {
    out.steps = seq::GroundPlanExact(task);
    return out;
  }
  const std::unique_ptr<llm::Backend> backend = llm::MakeBackend(llm::LlmConfigFromParams(params));
  const plan::PlanResult plan = plan::MakePlan(task, plan::PlanConfigFromParams(params), *backend);
  out.metrics = plan.Metrics();
  if (!plan)
    throw std::runtime_error(fmt::format("psl: task {}: the Plan module returned no plan ({}: {})", task.name,
                                         AsString(plan.status), plan.error));
  for (const plan::GroundedStep& g : plan.grounded) out.steps.push_back(ToSeqStep(task, g));
  return out;
}

}  // namespace methods::psl
