#include "methods/seq/motion.h"

#include <cmath>
#include <mujoco/mujoco.h>
#include <stdexcept>

#include "methods/manipulation/arm_state.h"
#include "methods/planning/pointcloud_checker.h"
#include "methods/planning/sim_checker.h"
#include "methods/seq/seq_times.h"

namespace methods::seq {
namespace {

using manipulation::ArmJoints;

constexpr double kTrackStepRad = 0.12;     // joint-space spacing of tracked waypoints (inf-norm), rad per env step
constexpr int kTrackSettleSteps = 8;       // at most this many extra steps at the goal
constexpr double kTrackSettledRad = 0.01;  // |q - goal|_inf below this ends settling
constexpr double kFillStepM = 0.005;       // spacing of the points filled under seen surfaces (the voxel size), m

// Resamples so that consecutive waypoints differ by at most max_step in every joint.
std::vector<Eigen::VectorXd> ResampleInf(const std::vector<Eigen::VectorXd>& path, double max_step) {
  std::vector<Eigen::VectorXd> out{path.front()};
  for (size_t i = 1; i < path.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil((path[i] - path[i - 1]).cwiseAbs().maxCoeff() / max_step)));
    for (int k = 1; k <= n; ++k) out.push_back(path[i - 1] + (path[i] - path[i - 1]) * (static_cast<double>(k) / n));
  }
  return out;
}

// The support (table top) the scene stands on, from the cloud's scene points.
std::optional<double> SupportHeight(const vision::LabelledCloud& cloud) {
  return vision::EstimateSupportHeight(cloud.PointsWithLabel(vision::kLabelScene));
}

// What stands on the support is solid down to it (the cameras see tops and near faces only), at the voxel size.
std::vector<Eigen::Vector3d> SolidDownToSupport(const std::vector<Eigen::Vector3d>& points, double support_z) {
  return vision::VoxelDownsample(vision::FillBelow(points, support_z, kFillStepM), kFillStepM);
}

void Accumulate(const envs::StepResult& r, MotionOutcome* out) {
  out->last = r;
  out->reward += r.reward;
  out->success = out->success || r.success;
  ++out->env_steps;
}

}  // namespace

ArmMotion::ArmMotion(envs::Env* env, SeqConfig config, uint64_t seed)
    : env_(env),
      config_(std::move(config)),
      seed_(seed),
      robot_(std::make_unique<planning::RobotSpheres>(env->model(), env->arm_qpos_adr())),
      limits_(manipulation::ArmLimits(*env)) {}

std::unique_ptr<planning::CollisionChecker> ArmMotion::MakeChecker(const MotionContext& c) const {
  const envs::TaskInfo& task = env_->task();
  if (config_.collision == Collision::kSim) {
    planning::SimCheckerConfig sim;
    sim.margin_m = planning::kMotionMarginM;
    if (c.held_object >= 0) sim.held_body = task.objects.at(c.held_object).body_id;
    if (c.target_object >= 0) sim.ignored_bodies.push_back(task.objects.at(c.target_object).body_id);
    return std::make_unique<planning::SimChecker>(*robot_, env_->data(), sim);
  }
  if (!c.cloud) throw std::logic_error("seq.collision = pointcloud needs a scene cloud (vision snapshot)");
  // The held and the target object leave the scene; the held one travels with the hand. (-1 means "none" there
  // and is also kLabelScene: compare only real object indices, or the whole scene would be dropped.)
  const auto leaves = [&](int label) {
    return label >= 0 && (label == c.held_object || label == c.target_object);
  };
  std::vector<Eigen::Vector3d> scene;
  scene.reserve(c.cloud->points.size());
  for (size_t i = 0; i < c.cloud->points.size(); ++i)
    if (!leaves(c.cloud->labels[i])) scene.push_back(c.cloud->points[i]);
  // The support the scene stands on is an obstacle beyond its visible edges too, and what stands on it is solid
  // down to it (the cameras see tops and near faces only: bin walls' inner faces, a can's far side).
  planning::PointCloudCheckerConfig pc;
  if (const std::optional<double> support = SupportHeight(*c.cloud)) {
    pc.support_z = *support;
    scene = SolidDownToSupport(scene, *support);
  }
  auto checker = std::make_unique<planning::PointCloudChecker>(*robot_, env_->data(), scene, pc);
  if (c.held_object >= 0) checker->AttachPoints(c.cloud->PointsWithLabel(c.held_object));
  return checker;
}

std::unique_ptr<planning::CollisionChecker> ArmMotion::MakeObjectChecker(const MotionContext& c, int object) const {
  if (config_.collision == Collision::kSim) {
    MotionContext whole = c;
    whole.target_object = -1;
    return MakeChecker(whole);
  }
  if (!c.cloud) throw std::logic_error("seq.collision = pointcloud needs a scene cloud (vision snapshot)");
  std::vector<Eigen::Vector3d> points = c.cloud->PointsWithLabel(object);
  planning::PointCloudCheckerConfig pc;
  pc.self_collision = false;  // the checker it joins tests those
  if (const std::optional<double> support = SupportHeight(*c.cloud)) points = SolidDownToSupport(points, *support);
  return std::make_unique<planning::PointCloudChecker>(*robot_, env_->data(), points, pc);
}

MotionOutcome ArmMotion::MoveTo(const Eigen::VectorXd& q_goal, const MotionContext& context,
                                const planning::CollisionChecker* checker) {
  if (!config_.motion_plan) return Execute({ArmJoints(*env_), q_goal}, context.held_object);
  std::unique_ptr<planning::CollisionChecker> own;
  if (!checker) {
    own = MakeChecker(context);
    checker = own.get();
  }
  return PlanAndExecute(q_goal, {}, context.held_object, *checker);
}

MotionOutcome ArmMotion::MoveVia(const Eigen::VectorXd& q_above, const Eigen::VectorXd& q_goal, int held_object,
                                 const planning::CollisionChecker& checker) {
  return PlanAndExecute(q_above, ResampleInf({q_above, q_goal}, kDescentStepRad), held_object, checker);
}

MotionOutcome ArmMotion::PlanAndExecute(const Eigen::VectorXd& q_planned, const std::vector<Eigen::VectorXd>& tail,
                                        int held_object, const planning::CollisionChecker& checker) {
  planning::JointPlannerConfig pc;
  pc.planner = config_.planner;
  pc.time_s = config_.plan_time;
  pc.seed = seed_;
  bool start_escaped = false;
  planning::JointPath path =
      planning::PlanJointPathFromContact(checker, limits_, ArmJoints(*env_), q_planned, pc, &start_escaped);
  if (path.status != planning::PlanStatus::kSolved) {
    MotionOutcome failed;
    failed.status = path.status;
    failed.plan_time_s = path.plan_time_s;
    return failed;
  }
  if (!tail.empty()) path.waypoints.insert(path.waypoints.end(), tail.begin() + 1, tail.end());  // tail[0] = q_planned
  MotionOutcome out = Execute(path.waypoints, held_object);
  out.plan_time_s = path.plan_time_s;
  out.start_escaped = start_escaped;
  return out;
}

MotionOutcome ArmMotion::Execute(const std::vector<Eigen::VectorXd>& path, int held_object) {
  const double t0 = CpuSeconds();
  MotionOutcome out;
  out.status = planning::PlanStatus::kSolved;
  const double gripper = held_object >= 0 ? 1.0 : -1.0;  // keep holding, or keep the fingers open
  const Eigen::VectorXd& goal = path.back();
  if (config_.exec == Exec::kTeleport) {
    for (const Eigen::VectorXd& q : planning::Densify(path, 0.05)) env_->TeleportArm(q, held_object);
    // One settling step produces the observation (the official code also steps to let objects settle).
    Eigen::VectorXd hold = Eigen::VectorXd::Zero(env_->task().action_dim);
    hold[hold.size() - 1] = gripper;
    Accumulate(env_->Step(hold), &out);
  } else {
    const std::vector<Eigen::VectorXd> waypoints = ResampleInf(path, kTrackStepRad);
    for (size_t i = 1; i < waypoints.size() && !out.last.terminated; ++i)
      Accumulate(env_->StepJointTarget(waypoints[i], gripper), &out);
    for (int i = 0; i < kTrackSettleSteps && !out.last.terminated; ++i) {
      if (out.env_steps > 0 && (ArmJoints(*env_) - goal).cwiseAbs().maxCoeff() < kTrackSettledRad) break;
      Accumulate(env_->StepJointTarget(goal, gripper), &out);
    }
  }
  out.goal_error_rad = (ArmJoints(*env_) - goal).cwiseAbs().maxCoeff();
  out.exec_cpu_s = CpuSeconds() - t0;
  return out;
}

}  // namespace methods::seq
