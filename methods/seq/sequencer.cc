#include "methods/seq/sequencer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "methods/vision/pose_noise.h"

namespace methods::seq {
namespace {

// Where a held object ends up relative to the hand after a move that turns the hand from `hand_now` to `hand_goal`:
// the object keeps its pose in the hand (TeleportArm pins it there; a tracked carry holds it by friction). A robosuite
// place turns the hand from the grasp's yaw back to the reset orientation, which swings a nut's ring, 5-6 cm from
// the handle the fingers hold, around the hand (methods/seq/README.md, "Place targets"). Meta-World's hand never
// turns; below a milliradian the vector is kept as it is, so those cells repeat bit for bit.
Eigen::Vector3d HeldAfterTurn(const Eigen::Vector3d& object_from_hand_w, const Eigen::Quaterniond& hand_now,
                              const Eigen::Quaterniond& hand_goal) {
  const Eigen::Quaterniond turn = hand_goal.normalized() * hand_now.normalized().conjugate();
  if (turn.angularDistance(Eigen::Quaterniond::Identity()) < 1e-3) return object_from_hand_w;
  return turn * object_from_hand_w;
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool HasLabel(const std::vector<std::string>& labels, const std::string& name, const std::string& label) {
  if (Lower(name) == label) return true;
  for (const std::string& l : labels)
    if (Lower(l) == label) return true;
  return false;
}

// The first articulated reading (door hinge, ...), 0 when the task has none.
double FirstJointReading(const envs::Env& env) {
  const envs::State state = env.GetState();
  return state.joints.empty() ? 0.0 : state.joints.begin()->second;
}

// The IK's restarts of stage `stage`, raise step `raise_step`: a pure function of the episode seed, so that a cell
// stays a pure function of its config and seed.
envs::Rng IkRng(uint64_t episode_seed, int stage, int raise_step) {
  std::seed_seq seq{static_cast<uint32_t>(episode_seed), static_cast<uint32_t>(episode_seed >> 32),
                    static_cast<uint32_t>(stage), static_cast<uint32_t>(raise_step), 0x5e91cu};
  return envs::Rng(seq);
}

}  // namespace

envs::IkOptions SeqIkOptions() {
  envs::IkOptions o;
  o.max_iterations = 150;
  // 24 restarts: with restarts drawn per episode and stage, 8 left RS-Can without a collision-free goal in 7 of
  // 100 stages, 16 in 1, 24 in none (bench plan --sequencer, 50 seeds, oracle, teleport, pointcloud;
  // 2026-12-18). They cost only when the seed fails: the slowest RS-Can stage took 16 ms with 8, 40 ms with 24.
  o.restarts = 24;
  // 2 mm / 0.03 rad: a pre-pose for the learned policy to start from; tighter only costs restarts.
  o.pos_tolerance = 0.002;
  o.rot_tolerance = 0.03;
  // Orientation rows unweighted (1 m per rad), as the DLS the official code runs for Kitchen and Meta-World.
  o.rot_weight = 1.0;
  // Restarts near the seed (the reset configuration, where the official IK always starts): solutions keep the
  // reset posture's elbow and wrist, which the planner and the learned stages expect.
  o.restart = envs::IkRestart::kGaussian;
  o.restart_sigma = 0.5;
  // A pose out of reach gets its position (the official PyBullet IK returns its best effort, with no test).
  o.position_fallback = true;
  return o;
}

std::vector<SeqStep> GroundPlanExact(const envs::TaskInfo& task) {
  std::vector<SeqStep> steps;
  for (const envs::PlanStep& p : task.plan) {
    SeqStep s;
    s.condition = ConditionFromString(Lower(p.condition));
    const size_t stage = steps.size() + 1;
    s.label = p.region;
    const std::string label = Lower(p.region);
    for (size_t r = 0; r < task.regions.size() && s.region < 0; ++r)
      if (HasLabel(task.regions[r].labels, task.regions[r].name, label)) s.region = static_cast<int>(r);
    for (size_t o = 0; o < task.objects.size() && s.object < 0; ++o)
      if (HasLabel(task.objects[o].labels, task.objects[o].name, label)) s.object = static_cast<int>(o);
    if (s.object < 0 && s.region >= 0) s.object = task.regions[s.region].object_index;
    if (s.object < 0 && s.region < 0)
      throw std::invalid_argument(fmt::format("task {}: plan stage {} of {} ('{}', {}): the label matches no object or "
                                              "region label", task.name, stage, task.plan.size(), p.region,
                                              p.condition));
    steps.push_back(s);
  }
  return steps;
}

Sequencer::Sequencer(envs::Env* env, std::vector<SeqStep> plan, SeqConfig config, StageEndMode mode,
                     StageThresholds thresholds)
    : env_(env), plan_(std::move(plan)), config_(std::move(config)), mode_(mode), thresholds_(thresholds) {
  if (plan_.empty())
    throw std::invalid_argument(fmt::format("task {}: the Sequencer needs a non-empty plan", env_->task().name));
  motion_ = std::make_unique<ArmMotion>(env_, config_, 1);
  ik_ = std::make_unique<envs::IkSolver>(*env_);
  condition_views_.width = condition_views_.height = 128;
}

Sequencer::~Sequencer() = default;

envs::Obs Sequencer::Reset(uint64_t seed) {
  envs::StepResult fold;
  fold.obs = env_->Reset(seed);
  rng_.seed(seed ^ 0x5e9a11ce5eedULL);
  episode_seed_ = seed;
  stage_ = 0;
  last_stage_ended_ = false;
  last_grasped_ = -1;
  reset_q_ = fold.obs.joint_pos;
  reset_ee_quat_ = fold.obs.ee_quat_w;
  cached_pos_.assign(env_->task().objects.size(), std::nullopt);
  stats_.assign(plan_.size(), StageStats{});
  static_cloud_.reset();
  BeginStage(&fold);
  return fold.obs;
}

envs::StepResult Sequencer::Step(const Eigen::VectorXd& action) {
  envs::StepResult r = env_->Step(action);
  ++stage_steps_;
  StageStats& st = stats_[stage_];
  ++st.steps;
  const double t = CpuSeconds();
  const StageView view = MakeView(r.obs);
  times_.condition_s += (CpuSeconds() - t);
  ++times_.steps;
  const bool condition = mode_ == StageEndMode::kConditionOrTimeout &&
                         ConditionEnd(plan_[stage_].condition, thresholds_)(view);
  const bool timeout = Timeout(config_.stage_timeout)(view);
  if (condition && !st.condition_met) st.condition_met = true;
  const bool last = stage_ + 1 >= num_stages();
  if (!last && !r.terminated && (condition || timeout)) {
    st.timed_out = !condition;
    if (plan_[stage_].condition == Condition::kGrasp) last_grasped_ = plan_[stage_].object;
    ++stage_;
    BeginStage(&r);
  }
  const int horizon = env_->task().horizon;
  r.truncated = horizon > 0 && horizon_steps() >= horizon;  // the env's own flag counts every motion step
  return r;
}

int Sequencer::horizon_steps() const {
  int excused = 0;  // each move's env steps beyond the one it counts
  for (const StageStats& s : stats_) excused += std::max(0, s.motion_steps - 1);
  return env_->steps() - excused;
}

int Sequencer::stages_completed() const {
  return static_cast<int>(std::count_if(stats_.begin(), stats_.end(), [](const StageStats& s) { return s.condition_met; }));
}

int Sequencer::StageObject() const {
  const SeqStep& step = plan_[stage_];
  if (step.condition == Condition::kPlace && last_grasped_ >= 0) return last_grasped_;
  return step.object;
}

std::optional<Eigen::Vector3d> Sequencer::ObjectPosition(const SceneSnapshot& snap, int object) {
  if (object < 0) return std::nullopt;
  if (snap.object_pos_w[object]) cached_pos_[object] = snap.object_pos_w[object];
  return cached_pos_[object];
}

Eigen::Vector3d Sequencer::StageTargetPosition(const SeqStep& step, const SceneSnapshot& snap) {
  const envs::TaskInfo& task = env_->task();
  if (step.condition == Condition::kPlace && step.region >= 0) {
    const envs::RegionInfo& region = task.regions[step.region];
    Eigen::Vector3d p = RegionCenter(*env_, step.region);
    // Vision: the region's object (compartment floor, peg) gives x, y; the height stays the region box's
    // (the official code hard-codes bin centres).
    if (config_.pose == PoseSource::kVision && region.object_index >= 0)
      if (auto est = ObjectPosition(snap, region.object_index)) p.head<2>() = est->head<2>();
    return p;
  }
  const ApproachRule rule = RuleFor(task.name, step.condition);
  const int object = step.object;
  Eigen::Vector3d body = BodyPosition(*env_, object);
  Eigen::Vector3d p = body;
  if (config_.pose == PoseSource::kVision)
    if (auto est = ObjectPosition(snap, object)) p = *est;
  if (!rule.site_suffix.empty())
    if (auto site = SitePosition(*env_, task.objects[object].name + rule.site_suffix)) p += *site - body;
  return p;
}

SceneSnapshot Sequencer::TimedSnapshot(const VisionViews& views, bool vision, bool moving_only) {
  if (!vision) return OracleSnapshot(*env_);
  double t = CpuSeconds();
  const std::vector<envs::Frame> frames = RenderViews(*env_, views);
  times_.render_s += (CpuSeconds() - t);
  t = CpuSeconds();
  SceneSnapshot snap = moving_only ? MovingObjectsFromFrames(*env_, frames, views) : SnapshotFromFrames(*env_, frames, views);
  times_.estimate_s += (CpuSeconds() - t);
  return snap;
}

void Sequencer::BeginStage(envs::StepResult* fold) {
  const double t_stage = CpuSeconds();
  const double parts_before = times_.StageTotal();
  const SeqStep& step = plan_[stage_];
  StageStats& st = stats_[stage_];
  stage_steps_ = 0;
  view_object_ = -1;  // the motion moved the arm (and maybe the object): the condition views start afresh
  const bool need_cloud =
      config_.pose == PoseSource::kVision || (config_.motion_plan && config_.collision == Collision::kPointcloud);
  // The table, bins and pegs don't move: the reset's full estimate keeps them (and the fixed objects'
  // positions); later moves look again only at what moves, then add them back (methods/seq/README.md, "Cost").
  SceneSnapshot snap = TimedSnapshot(views_, need_cloud, /*moving_only=*/static_cloud_.has_value());
  if (need_cloud && !static_cloud_) {
    const int n = static_cast<int>(env_->task().objects.size());
    std::vector<bool> moves(n);
    for (int i = 0; i < n; ++i) moves[i] = ObjectMoves(*env_, i);
    static_cloud_.emplace();
    for (size_t k = 0; k < snap.cloud.points.size(); ++k) {
      const int label = snap.cloud.labels[k];
      if (label != vision::kLabelScene && moves[label]) continue;
      static_cloud_->points.push_back(snap.cloud.points[k]);
      static_cloud_->labels.push_back(label);
    }
    for (int i = 0; i < n; ++i)
      if (!moves[i] && snap.object_pos_w[i]) cached_pos_[i] = snap.object_pos_w[i];
  } else if (need_cloud) {
    snap.cloud.points.insert(snap.cloud.points.end(), static_cloud_->points.begin(), static_cloud_->points.end());
    snap.cloud.labels.insert(snap.cloud.labels.end(), static_cloud_->labels.begin(), static_cloud_->labels.end());
  }
  // Target: position (+ noise layer) -> approach rule -> IK from the reset configuration.
  const Eigen::Vector3d clean = StageTargetPosition(step, snap);
  const Eigen::Vector3d noisy = vision::PositionNoise(config_.pose_noise_sigma).Apply(clean, &rng_);
  const int yaw_object = step.object >= 0 ? step.object : StageObject();
  const double yaw = yaw_object >= 0 && env_->task().objects[yaw_object].body_id >= 0 ? BodyYaw(*env_, yaw_object) : 0.0;
  MotionContext context;
  // A place or a push after a grasp carries the grasped object (MW-Hammer pushes with the held hammer).
  const bool carries = step.condition == Condition::kPlace || step.condition == Condition::kPush;
  context.held_object = carries && last_grasped_ >= 0 && env_->IsGrasped(last_grasped_) ? last_grasped_ : -1;
  ApproachRule rule = RuleFor(env_->task().name, step.condition);
  if (config_.place == PlaceTarget::kHeld && step.condition == Condition::kPlace && context.held_object >= 0) {
    // The rule's xy offset is the scripted grasp's hand-to-object vector; take the actual one instead (from the
    // pose source, as the region's target), so the held object's origin comes over the target. Unseen: the rule.
    if (auto held = ObjectPosition(snap, context.held_object))
      rule.offset_w.head<2>() = -HeldAfterTurn(*held - fold->obs.ee_pos_w, fold->obs.ee_quat_w,
                                               ApplyRule(rule, noisy, yaw, reset_ee_quat_).quat_w)
                                     .head<2>();
  }
  if (step.condition == Condition::kPlace) rule.offset_w.z() += config_.place_dz;
  target_ = ApplyRule(rule, noisy, yaw, reset_ee_quat_);
  context.target_object = step.condition == Condition::kGrasp ? step.object : -1;
  context.cloud = &snap.cloud;
  double t = CpuSeconds();
  const std::unique_ptr<planning::CollisionChecker> checker =
      config_.motion_plan ? motion_->MakeChecker(context) : nullptr;
  times_.checker_s += (CpuSeconds() - t);
  const bool grasp_object = step.condition == Condition::kGrasp && step.object >= 0;
  const Eigen::Vector3d object_before = grasp_object ? BodyPosition(*env_, step.object) : Eigen::Vector3d::Zero();
  t = CpuSeconds();
  const envs::IkResult ik = SolveStageIk(checker.get(), context.held_object >= 0, &st);
  times_.ik_s += (CpuSeconds() - t);
  if (!ik) {
    st.ik_failures = 1;
    st.failure = planning::AsString(planning::PlanStatus::kNoIk);
  } else {
    // Move (with the checker the IK used: same context, same state), and fold the motion's env steps into the
    // caller's result.
    t = CpuSeconds();
    // Tracked grasps come down from above; teleport never simulates the path, so only its goal matters there.
    std::optional<MotionOutcome> approach;
    if (grasp_object && config_.motion_plan && config_.exec == Exec::kTrack)
      approach = ApproachFromAbove(ik, context, *checker, &st);
    const MotionOutcome m = approach ? *approach : motion_->MoveTo(ik.q, context, checker.get());
    times_.exec_s += m.exec_cpu_s;
    times_.plan_s += (CpuSeconds() - t) - m.exec_cpu_s;
    st.plan_time_s = m.plan_time_s;
    st.motion_steps = m.env_steps;
    if (m.status != planning::PlanStatus::kSolved) {
      st.mp_failures = 1;
      st.failure = planning::AsString(m.status);
    } else if (m.env_steps > 0) {
      const double reward = fold->reward + m.reward;
      const bool success = fold->success || m.success;
      *fold = m.last;
      fold->reward = reward;
      fold->success = success;
    }
  }
  // Sideways only: robosuite drops some objects from a few cm at reset (the nuts: 6 cm), which is not the move's doing.
  if (grasp_object) st.object_moved_m = (BodyPosition(*env_, step.object) - object_before).head<2>().norm();
  if (context.held_object >= 0) st.held_offset_m = (BodyPosition(*env_, context.held_object) - clean).head<2>().norm();
  st.reach_error_m = (fold->obs.ee_pos_w - target_.pos_w).norm();
  st.reached = st.failure.empty() && st.reach_error_m < kReachTolerance;
  // The stage's reference state for its condition: the object's position where the condition compares with it
  // (grasp: risen, push: moved), from the same views as the per-step checks.
  const int object = StageObject();
  const bool reads_start = step.condition == Condition::kGrasp || step.condition == Condition::kPush;
  if (object >= 0 && reads_start && mode_ == StageEndMode::kConditionOrTimeout) {
    t = CpuSeconds();
    if (auto p = ConditionPosition(object)) object_start_w_ = *p;
    times_.reference_s += CpuSeconds() - t;
  }
  joint_start_ = FirstJointReading(*env_);
  ++times_.transitions;
  times_.stage_other_s += (CpuSeconds() - t_stage) - (times_.StageTotal() - parts_before);
}

envs::IkResult Sequencer::SolveStageIk(const planning::CollisionChecker* checker, bool holding, StageStats* st) {
  const auto collision_free = [&](const Eigen::VectorXd& q) { return !checker || checker->IsValid(q); };
  const envs::IkOptions ik_options = SeqIkOptions();
  envs::Rng ik_rng = IkRng(episode_seed_, stage_, 0);
  envs::IkResult ik = ik_->Solve({target_.pos_w, target_.quat_w}, reset_q_, env_->data(), &ik_rng, ik_options,
                                 collision_free);
  // A held object that hangs far below the hand (a tall box grasped by its top) can put the fixed place pre-pose
  // into the bin floor: raise the pre-pose until a collision-free goal exists (the official pose is kept
  // whenever it is collision-free, so learners that grasp near the centre see no change).
  int raise_step = 0;
  for (double raise = kPlaceRaiseStep; !ik && holding && raise <= kPlaceRaiseMax + 1e-9; raise += kPlaceRaiseStep) {
    const Eigen::Vector3d raised = target_.pos_w + Eigen::Vector3d(0, 0, raise);
    ik_rng = IkRng(episode_seed_, stage_, ++raise_step);
    envs::IkResult again = ik_->Solve({raised, target_.quat_w}, reset_q_, env_->data(), &ik_rng, ik_options,
                                      collision_free);
    if (!again) continue;
    ik = std::move(again);
    target_.pos_w = raised;  // only a raise that worked moves the target (a failure reports the planned pose)
    st->target_raise_m = raise;
  }
  return ik;
}

std::optional<MotionOutcome> Sequencer::ApproachFromAbove(const envs::IkResult& grasp_ik, const MotionContext& context,
                                                           const planning::CollisionChecker& touching,
                                                           StageStats* st) {
  // The object to grasp is an obstacle until the descent: the stage's checker and the object's own.
  const std::unique_ptr<planning::CollisionChecker> object = motion_->MakeObjectChecker(context, context.target_object);
  const planning::FunctionChecker checker(
      [&](const Eigen::VectorXd& q) { return touching.IsValid(q) && object->IsValid(q); }, &touching);
  const Eigen::Vector3d above = target_.pos_w + Eigen::Vector3d(0, 0, kApproachHeightM);
  envs::Rng rng = IkRng(episode_seed_, stage_, 100);
  // Seeded at the grasp's solution, so that the descent is a short joint segment.
  const envs::IkResult ik = ik_->Solve({above, target_.quat_w}, grasp_ik.q, env_->data(), &rng, SeqIkOptions(),
                                       [&](const Eigen::VectorXd& q) { return checker.IsValid(q); });
  if (!ik) return std::nullopt;
  st->approached = true;
  return motion_->MoveVia(ik.q, grasp_ik.q, context.held_object, checker);
}

std::optional<Eigen::Vector3d> Sequencer::ConditionPosition(int object) {
  if (config_.pose != PoseSource::kVision) return ObjectPosition(OracleSnapshot(*env_), object);
  // The views are rendered again only once the object has moved: until then they would show the same object
  // (only the arm's occlusion changes, and the estimate's own spread is a few mm).
  const Eigen::Vector3d body = BodyPosition(*env_, object);
  if (view_object_ == object && (body - view_body_w_).norm() < kViewStillM) return view_pos_;
  // Only this object's points (vision::EstimateObject); unseen: its last estimate (occlusion).
  if (auto p = ObjectFromFrames(*env_, RenderViews(*env_, condition_views_), condition_views_, object))
    cached_pos_[object] = p;
  view_pos_ = cached_pos_[object];
  view_object_ = object;
  view_body_w_ = body;
  return view_pos_;
}

StageView Sequencer::MakeView(const envs::Obs& obs) {
  StageView v;
  v.stage_steps = stage_steps_;
  v.grip_pos_w = obs.ee_pos_w;
  const int object = StageObject();
  if (object >= 0) {
    v.object_caged = env_->IsGrasped(object);
    // The views are rendered only when the condition needs the position (timeout-only stages never do): a grasp
    // not yet caged for its reference, since its lift counts from where the object was when the fingers caged it
    // (an object still settling when the stage began, MW-Hammer's hammer rising out of the table, does not count
    // as lifted); a caged grasp, a released place and a push for their test.
    const Condition c = plan_[stage_].condition;
    if (mode_ == StageEndMode::kConditionOrTimeout) {
      if (c == Condition::kGrasp && !v.object_caged) {
        if (auto p = ConditionPosition(object)) object_start_w_ = *p;
      } else if (ConditionReadsObjectPosition(c, v.object_caged)) {
        if (auto p = ConditionPosition(object)) v.object_pos_w = *p;
      }
    }
  }
  const SeqStep& step = plan_[stage_];
  v.object_start_w = object_start_w_;
  if (step.region >= 0) {
    const envs::RegionInfo& region = env_->task().regions[step.region];
    v.region_center_w = RegionCenter(*env_, step.region);
    v.region_half_extent = region.half_extent;
  }
  v.joint_angle = FirstJointReading(*env_);
  v.joint_start = joint_start_;
  return v;
}

std::map<std::string, double> Sequencer::Metrics() const {
  std::map<std::string, double> m;
  int ik = 0, mp = 0;
  for (size_t k = 0; k < stats_.size(); ++k) {
    const StageStats& s = stats_[k];
    const std::string p = fmt::format("seq.stage{}.", k);
    m[p + "steps"] = s.steps;
    m[p + "motion_steps"] = s.motion_steps;
    m[p + "reached"] = s.reached;
    m[p + "condition"] = s.condition_met;
    m[p + "timed_out"] = s.timed_out;
    m[p + "plan_time_s"] = s.plan_time_s;
    if (std::isfinite(s.reach_error_m)) m[p + "reach_error_m"] = s.reach_error_m;
    if (s.target_raise_m > 0) m[p + "target_raise_m"] = s.target_raise_m;
    if (std::isfinite(s.object_moved_m)) {
      m[p + "object_moved_m"] = s.object_moved_m;
      m[p + "approached"] = s.approached;
    }
    if (std::isfinite(s.held_offset_m)) m[p + "held_offset_m"] = s.held_offset_m;
    ik += s.ik_failures;
    mp += s.mp_failures;
    if (!s.failure.empty()) m["seq.fail." + s.failure] += 1;
  }
  m["seq.ik_failures"] = ik;
  m["seq.mp_failures"] = mp;
  return m;
}

}  // namespace methods::seq
