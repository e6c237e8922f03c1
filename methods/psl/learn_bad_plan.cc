#include "methods/psl/learn_bad_plan.h"

#include <fmt/format.h>

#include <utility>

namespace methods::psl {
namespace {

// The object a wrong_object stage aims at instead of `planned`: the first other movable object in TaskInfo order,
// else the first other object; -1 when the scene has no other object.
int OtherObject(const envs::TaskInfo& task, int planned) {
  int fallback = -1;
  for (int o = 0; o < static_cast<int>(task.objects.size()); ++o) {
    if (o == planned) continue;
    if (task.objects[o].movable) return o;
    if (fallback < 0) fallback = o;
  }
  return fallback;
}

std::string NeedsStages(const envs::TaskInfo& task, const std::vector<seq::SeqStep>& plan, const char* what) {
  return fmt::format("psl.plan={} needs a plan of at least 2 stages; the plan of task {} has {} ({})", what,
                     task.name, plan.size(), DescribePlan(task, plan));
}

CorruptedPlan WrongObject(const envs::TaskInfo& task, std::vector<seq::SeqStep> plan) {
  CorruptedPlan out;
  for (seq::SeqStep& s : plan) {
    if (s.condition == seq::Condition::kPlace) continue;
    const int other = OtherObject(task, s.object);
    if (other < 0) {
      out.error = fmt::format("psl.plan=wrong_object needs a second object in the scene; task {} has only {}",
                              task.name, task.objects.empty() ? std::string("none") : task.objects[0].name);
      return out;
    }
    const envs::ObjectInfo& o = task.objects[other];
    s.object = other;
    s.region = -1;
    s.label = o.labels.empty() ? o.name : o.labels.front();
    out.steps = std::move(plan);
    return out;
  }
  out.error = fmt::format("psl.plan=wrong_object needs a stage that aims at an object (any condition but place); "
                          "the plan of task {} has none ({})", task.name, DescribePlan(task, plan));
  return out;
}

// A place stage that no grasp precedes has nothing to place. The Sequencer measures a place stage's condition on
// the last grasped object, else on the stage's own object, which for a region is the object it belongs to (a peg
// inside its own region would count as placed at once); -1 makes the stage end by its timeout instead.
// Place targets keep the reset orientation, so the object's yaw is not needed.
void NothingToPlace(std::vector<seq::SeqStep>* plan) {
  for (seq::SeqStep& s : *plan) {
    if (s.condition == seq::Condition::kGrasp) return;
    if (s.condition == seq::Condition::kPlace && s.region >= 0) s.object = -1;
  }
}

}  // namespace

PlanCorruption CorruptionOf(PlanChoice choice) {
  switch (choice) {
    case PlanChoice::kLlm:
    case PlanChoice::kTask: return PlanCorruption::kNone;
    case PlanChoice::kSwapStages: return PlanCorruption::kSwapStages;
    case PlanChoice::kWrongObject: return PlanCorruption::kWrongObject;
    case PlanChoice::kDropStage: return PlanCorruption::kDropStage;
  }
  throw std::logic_error("CorruptionOf: a PlanChoice value without a case");
}

CorruptedPlan CorruptPlan(const envs::TaskInfo& task, std::vector<seq::SeqStep> plan, PlanCorruption corruption) {
  CorruptedPlan out;
  switch (corruption) {
    case PlanCorruption::kNone:
      out.steps = std::move(plan);
      return out;
    case PlanCorruption::kSwapStages:
      if (plan.size() < 2) {
        out.error = NeedsStages(task, plan, "swap_stages");
        return out;
      }
      std::swap(plan[0], plan[1]);
      NothingToPlace(&plan);
      out.steps = std::move(plan);
      return out;
    case PlanCorruption::kDropStage:
      if (plan.size() < 2) {
        out.error = NeedsStages(task, plan, "drop_stage");
        return out;
      }
      plan.erase(plan.begin());
      NothingToPlace(&plan);
      out.steps = std::move(plan);
      return out;
    case PlanCorruption::kWrongObject: return WrongObject(task, std::move(plan));
  }
  throw std::logic_error("CorruptPlan: a PlanCorruption value without a case");
}

std::string DescribePlan(const envs::TaskInfo& task, const std::vector<seq::SeqStep>& plan) {
  std::string out;
  for (const seq::SeqStep& s : plan) {
    std::string target;
    if (s.region >= 0)
      target = task.regions[s.region].name + " region";
    else if (s.object >= 0)
      target = task.objects[s.object].name;
    else
      target = "nothing";
    out += fmt::format("{}{} '{}' ({})", out.empty() ? "" : ", ", seq::AsString(s.condition), s.label, target);
  }
  return out.empty() ? "no stages" : out;
}

}  // namespace methods::psl
