#include "methods/tamp/planner.h"

#include <mujoco/mujoco.h>

#include <utility>

#include "methods/manipulation/arm_state.h"
#include "methods/tamp/refine.h"
#include "methods/tamp/samplers.h"
#include "methods/tamp/scene.h"
#include "methods/tamp/segments.h"

namespace methods::tamp {

const char* AsString(PlanFailure f) {
  switch (f) {
    case PlanFailure::kNone: return "none";
    case PlanFailure::kNoPlan: return "no_plan";
    case PlanFailure::kIk: return "ik";
    case PlanFailure::kMotionPlan: return "motion_plan";
    case PlanFailure::kBudget: return "budget";
  }
  return "?";
}

struct TampPlanner::Impl {
  Impl(const envs::Env& env, TampConfig c, uint64_t seed)
      : config(std::move(c)), rng(seed), scene(env), segments(scene, config, seed, &rng) {}

  TampConfig config;
  envs::Rng rng;             // every sampler and IK restart draws from it, in call order
  TampScene scene;
  SegmentBuilder segments;
};

TampPlanner::TampPlanner(const envs::Env& env, TampConfig config, uint64_t seed)
    : impl_(std::make_unique<Impl>(env, std::move(config), seed)) {}
TampPlanner::~TampPlanner() = default;

// The search: the symbolic layer's shortest skeletons (domain.h), each refined in turn from the resting state
// until one is fully bound or the deadline passes.
TampPlan TampPlanner::Plan(std::chrono::steady_clock::time_point deadline) {
  const envs::Env& env = impl_->scene.env();
  TampPlan plan;
  const Problem problem = TaskProblem(impl_->scene.task(), env.GetState());
  const std::vector<std::vector<Action>> skeletons = FindPlans(problem, impl_->config.skeletons);
  plan.skeletons = static_cast<int>(skeletons.size());
  if (skeletons.empty()) {
    plan.failure = PlanFailure::kNoPlan;
    return plan;
  }
  Refiner refiner(impl_->scene, &impl_->segments, impl_->config, &impl_->rng, deadline);
  Node root;
  root.qpos = impl_->scene.RestingState();
  root.q = manipulation::ArmJoints(env);
  bool refined = false;
  for (const std::vector<Action>& skeleton : skeletons) {
    std::vector<Segment> segments;
    refined = refiner.Refine(skeleton, 0, root, &segments);
    if (refined) {
      plan.skeleton = skeleton;
      plan.segments = std::move(segments);
      break;
    }
    if (std::chrono::steady_clock::now() >= deadline) break;
  }
  if (!refined)
    plan.failure = refiner.deepest_failure() == PlanFailure::kNone ? PlanFailure::kBudget : refiner.deepest_failure();
  plan.samples_tried = refiner.samples_tried();
  plan.rejects = refiner.rejects();
  return plan;
}

std::vector<Grasp> TampPlanner::SampleGrasps(const mjData* world, int object, int n) {
  const Qpos qpos(world->qpos, world->qpos + impl_->scene.env().model()->nq);
  return tamp::SampleGrasps(impl_->scene, qpos, object, n);
}

std::vector<Placement> TampPlanner::SamplePlacements(const Grasp& grasp, int object, int region, int n) {
  return tamp::SamplePlacements(impl_->scene, grasp, object, region, n, &impl_->rng);
}

}  // namespace methods::tamp
