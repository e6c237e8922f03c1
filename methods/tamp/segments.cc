#include "methods/tamp/segments.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "methods/planning/joint_planner.h"

namespace methods::tamp {
namespace {

constexpr double kLineStepM = 0.01;     // straight segments: one IK point per this distance, m
constexpr double kLineMaxJump = 0.2;    // largest joint change (inf-norm) between two points of a line, rad
constexpr double kCheckRes = 0.02;      // joint-space resolution of segment checks, rad
constexpr double kIkPosTol = 0.002;     // IK tolerances, m and rad
constexpr double kIkRotTol = 0.02;
constexpr int kIkTries = 3;             // IK calls (each with its own restarts) per key pose
constexpr double kUnreachableM = 0.01;  // an IK call (9 starts) whose best miss is larger: pose out of reach, m

// IK settings: 2 mm / 0.02 rad (a grasp tolerates that; near the reach limit DLS converges slowly to 1 mm);
// restarts uniform over the joint limits (a key pose may need an arm posture far from the seed), orientation
// rows weighted 0.3 m/rad (the solver's default), no position-only fallback (a grasp needs its orientation).
envs::IkOptions IkOptions(int restarts) {
  envs::IkOptions o;
  o.restarts = restarts;
  o.max_iterations = 300;
  o.pos_tolerance = kIkPosTol;
  o.rot_tolerance = kIkRotTol;
  o.restart = envs::IkRestart::kUniform;
  return o;
}

}  // namespace

SegmentBuilder::SegmentBuilder(const TampScene& scene, const TampConfig& config, uint64_t seed, envs::Rng* rng)
    : scene_(scene), config_(config), seed_(seed), rng_(rng), ik_(scene.env()) {}

bool SegmentBuilder::SolvePose(const Eigen::Vector3d& pos, const Eigen::Matrix3d& rot, const Eigen::VectorXd& seed_q,
                               const planning::CollisionChecker& checker, const Qpos& qpos, Eigen::VectorXd* out) {
  scene_.Load(qpos);
  const planning::JointLimits& limits = scene_.limits();
  envs::IkTarget target{pos, Eigen::Quaterniond(rot)};
  Eigen::VectorXd s = seed_q;
  for (int t = 0; t < kIkTries; ++t) {
    const envs::IkResult r = ik_.Solve(target, s, scene_.world(), rng_, IkOptions(8));
    if (r && checker.IsValid(r.q)) {
      *out = r.q;
      return true;
    }
    if (!r && r.pos_error > kUnreachableM) return false;  // every restart missed by far: out of reach
    for (int i = 0; i < s.size(); ++i)
      s[i] = std::uniform_real_distribution<double>(limits.lower[i], limits.upper[i])(*rng_);
  }
  return false;
}

bool SegmentBuilder::StraightPath(const Eigen::VectorXd& q0, const Line& line, const planning::CollisionChecker& checker,
                                  const Qpos& qpos, std::vector<Eigen::VectorXd>* path, Eigen::Vector3d* reached) {
  scene_.Load(qpos);
  const Eigen::Vector3d& from = line.from;
  const Eigen::Vector3d& to = line.to;
  const int n = std::max(1, static_cast<int>(std::ceil((to - from).norm() / kLineStepM)));
  path->assign(1, q0);
  if (reached) *reached = from;
  const envs::IkOptions opt = IkOptions(0);
  for (int i = 1; i <= n; ++i) {
    const Eigen::Vector3d p = from + (to - from) * (static_cast<double>(i) / n);
    const envs::IkResult r =
        ik_.Solve(envs::IkTarget{p, Eigen::Quaterniond(line.rot)}, path->back(), scene_.world(), rng_, opt);
    if (!r || (r.q - path->back()).cwiseAbs().maxCoeff() > kLineMaxJump) return false;
    if ((p - from).norm() >= line.skip_m && (to - p).norm() >= line.skip_end_m - 1e-9 &&
        (!checker.IsValid(r.q) || !planning::SegmentIsValid(checker, path->back(), r.q, kCheckRes)))
      return line.stop_after_m >= 0 && path->size() > 1 && (p - from).norm() - kLineStepM >= line.stop_after_m;
    path->push_back(r.q);
    if (reached) *reached = p;
  }
  return true;
}

bool SegmentBuilder::Motion(const planning::CollisionChecker& checker, const Eigen::VectorXd& start,
                            const Eigen::VectorXd& goal, std::chrono::steady_clock::time_point deadline,
                            std::vector<Eigen::VectorXd>* path) {
  planning::JointPlannerConfig pc;
  pc.planner = config_.planner;
  const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
  pc.time_s = std::max(0.05, std::min(config_.motion_time_s, left));
  pc.seed = seed_;
  const planning::JointPath jp = planning::PlanJointPathFromContact(checker, scene_.limits(), start, goal, pc);
  if (jp.status != planning::PlanStatus::kSolved) return false;
  *path = jp.waypoints;
  return true;
}

}  // namespace methods::tamp
