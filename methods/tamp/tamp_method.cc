#include "methods/tamp/tamp_method.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "envs/core/mujoco_util.h"
#include "methods/manipulation/arm_state.h"
#include "methods/tamp/domain.h"
#include "methods/tamp/scene.h"

namespace methods {
namespace tamp {
namespace {

constexpr int kSettleSteps = 8;           // after the plan: hold still at most this long for success to show
constexpr double kSettledM = 0.003;       // grip site this close to a settling segment's goal ends settling, m
constexpr int kMinOpenSteps = 3;          // opening lasts at least this many steps, then ends once released
constexpr int kMinCloseSteps = 3;         // closing lasts at least this many steps, then ends once grasped
constexpr int kReleaseOnReplanSteps = 3;  // open the gripper this long before re-planning
constexpr double kMocapStepM = 0.01;      // mocap_xyz (the Sawyer): m per action unit (envs/metaworld/README.md)
constexpr int kMocapMaxSteps = 30;        // env steps toward one waypoint at most (the mocap box may clip it)

// Points along the piecewise-linear path, spaced max_step apart in joint-space arc length (inf-norm per piece),
// plus the last waypoint: finely sampled straight lines (one IK point per cm) become a few controller targets,
// and every target lies on the checked path.
std::vector<Eigen::VectorXd> ResampleArc(const std::vector<Eigen::VectorXd>& path, double max_step) {
  std::vector<Eigen::VectorXd> out{path.front()};
  double carried = 0;  // arc length since the last emitted point
  for (size_t i = 1; i < path.size(); ++i) {
    const double len = (path[i] - path[i - 1]).cwiseAbs().maxCoeff();
    double at = max_step - carried;  // position along this piece of the next point
    while (at <= len) {
      out.push_back(path[i - 1] + (path[i] - path[i - 1]) * (at / len));
      at += max_step;
    }
    carried = len - (at - max_step);
  }
  if ((out.back() - path.back()).cwiseAbs().maxCoeff() > 1e-9) out.push_back(path.back());
  return out;
}

// Steps the env and keeps the episode's books; false once the episode must stop (horizon, termination).
// A robot with a joint-target controller tracks q directly; a mocap_xyz robot (the Sawyer, which offers none)
// moves its mocap, at most 1 cm per env step, to where the hand is at q (forward kinematics on a scratch copy).
class Stepper {
 public:
  Stepper(envs::Env& env, int limit, TampEpisode* ep)
      : env_(env), limit_(limit), ep_(ep), joint_target_(env.robot().offers("joint_target")) {
    if (!joint_target_) {
      if (env.robot().controller != "mocap_xyz" || env.robot().mocap_body_id < 0)
        throw std::invalid_argument(fmt::format("tamp: robot '{}' offers neither joint_target nor mocap_xyz",
                                                env.robot().name));
      scratch_.reset(mj_makeData(env.model()));
    }
  }
  bool Step(const Eigen::VectorXd& q, double gripper) {
    if (done()) return false;
    if (joint_target_) return Apply(env_.StepJointTarget(q, gripper));
    const Eigen::Vector3d goal = HandAt(q);
    for (int i = 0; i < kMocapMaxSteps && !done(); ++i) {
      const Eigen::Vector3d mocap = Mocap();
      Eigen::Vector3d delta = (goal - mocap) / kMocapStepM;
      const double biggest = delta.cwiseAbs().maxCoeff();
      if (biggest > 1.0) delta /= biggest;
      Eigen::VectorXd a(4);
      a << delta, gripper;
      if (!Apply(env_.Step(a))) return false;
      // Done once the mocap is there (or the mocap box stopped it short).
      if (biggest <= 1.0 || (Mocap() - mocap).norm() < 1e-6) break;
    }
    return !done();
  }
  bool done() const { return terminated_ || ep_->outcome.length >= limit_; }
  bool terminated() const { return terminated_; }

 private:
  Eigen::Vector3d Mocap() const {
    return Eigen::Vector3d(env_.data()->mocap_pos + 3 * env_.model()->body_mocapid[env_.robot().mocap_body_id]);
  }
  Eigen::Vector3d HandAt(const Eigen::VectorXd& q) {
    const mjModel* m = env_.model();
    std::copy(env_.data()->qpos, env_.data()->qpos + m->nq, scratch_->qpos);
    const std::vector<int>& adr = env_.arm_qpos_adr();
    for (size_t i = 0; i < adr.size(); ++i) scratch_->qpos[adr[i]] = q[i];
    mj_kinematics(m, scratch_.get());
    return Eigen::Vector3d(scratch_->xpos + 3 * env_.robot().hand_body_id);
  }
  // Books one env step; false once the episode must stop.
  bool Apply(const envs::StepResult& r) {
    ep_->outcome.ret += r.reward;
    ep_->outcome.length += 1;
    ep_->outcome.success = ep_->outcome.success || r.success;
    if (r.terminated) {
      terminated_ = true;
      error_ = r.error;
    }
    return !done();
  }

  envs::Env& env_;
  int limit_;
  TampEpisode* ep_;
  bool joint_target_;
  envs::DataPtr scratch_;  // forward kinematics for mocap targets
  bool terminated_ = false;
  std::string error_;
};

// Executes one segment; returns false when the episode ran out of steps during it.
// `hold` is the joint target of the previous segment's end (gripper segments keep the arm there); updated.
bool ExecuteSegment(envs::Env& env, const Segment& s, double track_step, Stepper* stepper, Eigen::VectorXd* hold_q) {
  if (s.kind == Segment::Kind::kGripper) {
    const Eigen::VectorXd hold = *hold_q;
    for (int i = 0; i < s.steps; ++i) {
      if (!stepper->Step(hold, s.gripper)) return false;
      if (s.check == Segment::Check::kGrasped && i + 1 >= kMinCloseSteps && env.IsGrasped(s.object)) break;
      if (s.gripper < 0 && s.object >= 0 && i + 1 >= kMinOpenSteps && !env.IsGrasped(s.object)) break;
    }
    return true;
  }
  *hold_q = s.path.back();
  const std::vector<Eigen::VectorXd> waypoints = ResampleArc(s.path, track_step);
  for (size_t i = 1; i < waypoints.size(); ++i)
    if (!stepper->Step(waypoints[i], s.gripper)) return false;
  for (int i = 0; i < s.settle_steps; ++i) {
    const Eigen::Vector3d site = Eigen::Map<const Eigen::Vector3d>(env.data()->site_xpos + 3 * env.ee_site_id());
    if ((site - s.settle_site).norm() < kSettledM) break;
    if (!stepper->Step(s.path.back(), s.gripper)) return false;
  }
  return true;
}

// The failure name of a segment check that did not hold.
std::string CheckFailure(const Segment& s) {
  switch (s.check) {
    case Segment::Check::kGrasped: return "grasp_failed";
    case Segment::Check::kHeld: return "grasp_slipped";
    case Segment::Check::kPlaced: return "placement_missed";
    default: return "";
  }
}

bool CheckHolds(const envs::Env& env, const envs::TaskInfo& task, const Segment& s) {
  switch (s.check) {
    case Segment::Check::kGrasped: return env.IsGrasped(s.object);
    case Segment::Check::kHeld:
      return env.IsGrasped(s.object) || (s.region >= 0 && InRegion(task, env.GetState(), s.object, s.region));
    case Segment::Check::kPlaced: {
      // Over the region in xy: right after the retreat a released object may still be falling into the bin or
      // sliding down the peg, so the height part of the region test is left to the task's success test.
      const envs::RegionInfo& r = task.regions.at(s.region);
      const Eigen::Vector3d p = env.GetState().objects.at(s.object).pos_w;
      return ((p - r.center_w).head<2>().cwiseAbs().array() < r.half_extent.head<2>().array()).all();
    }
    default: return true;
  }
}

std::string SkeletonString(const std::vector<Action>& skeleton) {
  std::vector<std::string> names;
  for (const Action& a : skeleton) names.push_back(a.Name());
  return fmt::format("{}", fmt::join(names, " "));
}

// Executes the plan's segments in order, appending "label:steps" to the episode trace; true when a segment's
// outcome differed from its effect (*first_problem gets that failure if it is still empty), false when the plan
// ran to its end or the episode ran out of steps.
bool ExecutePlan(envs::Env& env, const TampPlan& plan, double track_step, Stepper* stepper, TampEpisode* ep,
                 Eigen::VectorXd* hold_q, std::string* first_problem) {
  const envs::TaskInfo task = LiveTask(env);  // this episode's region centres (MW-Assembly's peg)
  for (const Segment& s : plan.segments) {
    const int before = ep->outcome.length;
    const bool in_time = ExecuteSegment(env, s, track_step, stepper, hold_q);
    ep->trace += fmt::format("{}{}:{}", ep->trace.empty() ? "" : " ", s.label, ep->outcome.length - before);
    if (!in_time) return false;
    if (!CheckHolds(env, task, s)) {
      if (first_problem->empty()) *first_problem = CheckFailure(s);
      return true;
    }
  }
  return false;
}

// The failure name of an episode that did not succeed.
std::string EpisodeFailure(const Stepper& stepper, const std::string& first_problem) {
  if (stepper.terminated()) return first_problem.empty() ? "sim_error" : first_problem;
  if (!first_problem.empty()) return first_problem;
  if (stepper.done()) return "timeout";
  return "placement_missed";
}

}  // namespace

// Plan, execute, and re-plan (after opening the gripper) while an outcome differs from the plan, within one
// planning budget and the episode's step limit; then hold still until success shows.
TampEpisode RunTampEpisode(envs::Env& env, uint64_t seed, const TampConfig& config) {
  env.Reset(seed);
  TampEpisode ep;
  const int limit = static_cast<int>(std::ceil(env.task().horizon * config.horizon_scale));
  Stepper stepper(env, limit, &ep);
  TampPlanner planner(env, config, seed);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                               std::chrono::duration<double>(config.plan_budget_s));
  std::string first_problem;  // first outcome that differed from the plan
  Eigen::VectorXd hold_q = manipulation::ArmJoints(env);  // the last joint target commanded
  for (int attempt = 0;; ++attempt) {
    const auto t0 = std::chrono::steady_clock::now();
    const TampPlan plan = planner.Plan(deadline);
    ep.plan_time_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ep.samples += plan.samples_tried;
    for (const auto& [where, n] : plan.rejects) ep.rejects[where] += n;
    if (attempt == 0) ep.skeleton = SkeletonString(plan.skeleton);
    if (plan.failure != PlanFailure::kNone) {
      if (!ep.outcome.success && first_problem.empty())
        first_problem = plan.failure == PlanFailure::kBudget ? "timeout" : AsString(plan.failure);
      break;
    }
    hold_q = manipulation::ArmJoints(env);
    const bool deviated = ExecutePlan(env, plan, config.track_step_rad, &stepper, &ep, &hold_q, &first_problem);
    if (stepper.done() || !deviated || attempt >= config.max_replans) break;
    ++ep.replans;
    const Eigen::VectorXd hold = manipulation::ArmJoints(env);
    for (int i = 0; i < kReleaseOnReplanSteps && stepper.Step(hold, -1.0); ++i) {
    }
    if (stepper.done()) break;
  }
  // The plan is over (or abandoned): hold still until success shows or a few steps pass (objects settle).
  if (!stepper.done() && !ep.outcome.success) {
    const double gripper = env.task().name == "RS-Lift" ? 1.0 : -1.0;
    for (int i = 0; i < kSettleSteps && !ep.outcome.success && stepper.Step(hold_q, gripper); ++i) {
    }
  }
  if (!ep.outcome.success) ep.failure = EpisodeFailure(stepper, first_problem);
  ep.outcome.stages_completed = 0;
  return ep;
}

namespace {

class TampMethodImpl final : public Method {
 public:
  void Run(const CellContext& ctx, harness::Recorder& recorder) override {
    const TampConfig config = TampParamTable().Read(ctx.params);
    const auto start = std::chrono::steady_clock::now();
    std::unique_ptr<envs::Env> env = ctx.make_env();
    int64_t index = 0;
    double plan_time_sum = 0;
    // A task without a problem (methods/tamp/README.md, "Problems": RS-Door, MW-Hammer, MW-Disassemble) is a
    // recorded failure, not a crash: every episode fails with fail.no_problem, and tamp.no_problem is 1.
    const bool has_problem = HasTaskProblem(env->task().name);
    recorder.Metric("tamp.no_problem", 0, has_problem ? 0.0 : 1.0);
    const EpisodeRunner run = [&](envs::Env& e, uint64_t seed) {
      if (!has_problem) {
        e.Reset(seed);
        recorder.Metric("fail.no_problem", index++, 1.0);
        return EpisodeOutcome{};
      }
      const TampEpisode ep = RunTampEpisode(e, seed, config);
      recorder.Metric("tamp.plan_time_s", index, ep.plan_time_s);
      recorder.Metric("tamp.replans", index, ep.replans);
      recorder.Metric("tamp.samples", index, ep.samples);
      if (!ep.outcome.success) recorder.Metric("fail." + ep.failure, index, 1.0);
      plan_time_sum += ep.plan_time_s;
      ++index;
      return ep.outcome;
    };
    Evaluate(ctx, *env, run, 0, 0, 0.0, recorder);
    recorder.Metric("tamp.mean_plan_time_s", 0, index > 0 ? plan_time_sum / static_cast<double>(index) : 0.0);
    recorder.Metric("tamp.episode_steps", 0, std::ceil(env->task().horizon * config.horizon_scale));
    recorder.Metric("time.cell_s", 0, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
};

}  // namespace
}  // namespace tamp

MethodInfo TampMethod() {
  MethodInfo info;
  info.name = "tamp";
  info.learns = false;
  info.doc = "TAMP-style planner with privileged state: symbolic search, grasp/placement samplers with backtracking, "
             "IK, sim-checked motion plans, joint-target execution";
  info.params = tamp::TampParamTable().Specs();
  info.make = [] { return std::make_unique<tamp::TampMethodImpl>(); };
  return info;
}

}  // namespace methods
