#include "methods/saycan/saycan_skills.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "methods/manipulation/pose_control.h"

namespace methods::saycan {
namespace {

constexpr int kStallGraceSteps = 2;   // the first descent steps accelerate from rest: no stall counted
constexpr int kHeldSteps = 3;         // pick: both pads on the object this many steps in a row = closed
constexpr double kLiftReached = 0.01; // lift done this close to its height, m
constexpr int kLiftMaxSteps = 20;     // lift done after this many steps at the latest
constexpr double kTouch = 1e-3;       // a contact with penetration distance below this counts as touching, m
constexpr double kMocapStepM = 0.01;  // mocap_xyz: m per action unit (the Sawyer, envs/metaworld/README.md)
constexpr double kPushStrokeM = 0.25; // push: the stroke ends after this far (MW-Hammer needs ~0.2: 11 cm to the
                                      // nail, 9 cm of nail travel)

bool Contains(const std::vector<int>& geoms, int g) {
  for (int x : geoms)
    if (x == g) return true;
  return false;
}

}  // namespace

const harness::ParamTable<SkillConfig>& SkillParamTable() {
  using C = SkillConfig;
  static const auto table =
      harness::ParamTable<C>("saycan.")
          .Float(PSL_FIELD(C, pick_speed), 0.02, 1.0,
                 "pick descent command per step, OSC action units (1 = 5 cm goal offset); slow, so the hand "
                 "does not knock the object over when it lands on it")
          .Float(PSL_FIELD(C, place_speed), 0.02, 1.0,
                 "place descent command per step, OSC action units (1 = 5 cm goal offset)")
          .Float(PSL_FIELD(C, descent_cap_m), 0.01, 0.5, "a descent stops after this far, m")
          .Float(PSL_FIELD(C, backoff_m), 0.0, 0.05,
                 "pick: after the hand touches the object, rise this far before closing the fingers, m")
          .Float(PSL_FIELD(C, stall_m), 0.0, 0.02,
                 "a descent step lower than this counts as stalled, m (App. E.4 contact heuristic)")
          .Int(PSL_FIELD(C, stall_steps), 1, 50, "stalled descent steps in a row that end a descent")
          .Int(PSL_FIELD(C, close_steps), 1, 50,
               "most gripper-closing steps (ends early once both pads hold the object 3 steps)")
          .Int(PSL_FIELD(C, open_steps), 1, 50, "gripper-opening steps at release")
          .Float(PSL_FIELD(C, lift_m), 0.0, 0.5, "rise after grasping and after releasing, m")
          .Int(PSL_FIELD(C, settle_steps), 0, 200, "steps held after the last skill before a failed episode is judged")
          .Float(PSL_FIELD(C, horizon_scale), 0.1, 40.0,
                 "skill steps per episode = task horizon x this (1: PSL's horizon; Sequencer moves not counted)");
  return table;
}

ContactProbe::ContactProbe(const envs::Env& env) {
  const mjModel* m = env.model();
  const int root = m->body_rootid[env.robot().hand_body_id];
  hand_.assign(m->ngeom, 0);
  robot_.assign(m->ngeom, 0);
  for (int g : env.robot().palm_geoms) hand_[g] = 1;
  for (int g = 0; g < m->ngeom; ++g) robot_[g] = m->body_rootid[m->geom_bodyid[g]] == root && root != 0;
}

bool ContactProbe::HandTouches(const envs::Env& env, const std::vector<int>& geoms) const {
  const mjData* d = env.data();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.dist > kTouch) continue;
    if ((hand_[c.geom1] && Contains(geoms, c.geom2)) || (hand_[c.geom2] && Contains(geoms, c.geom1))) return true;
  }
  return false;
}

bool ContactProbe::TouchesSurface(const envs::Env& env, const std::vector<int>& geoms) const {
  const mjData* d = env.data();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (c.dist > kTouch) continue;
    for (auto [mine, other] : {std::pair{c.geom1, c.geom2}, std::pair{c.geom2, c.geom1}}) {
      if (Contains(geoms, mine) && !Contains(geoms, other) && !robot_[other]) return true;
    }
  }
  return false;
}

Eigen::VectorXd ArmAction(const envs::Env& env, const envs::Obs& obs, const Eigen::Vector3d& target_pos,
                          const Eigen::Matrix3d& target_rot, double gripper) {
  const envs::RobotInfo& robot = env.robot();
  if (robot.controller == "osc_pose")
    return manipulation::PoseAction(obs.ee_pos_w, obs.ee_quat_w.toRotationMatrix(), target_pos, target_rot, gripper);
  if (robot.controller != "mocap_xyz" || robot.mocap_body_id < 0)
    throw std::invalid_argument(fmt::format("saycan: robot '{}' steps with '{}'; the primitives drive osc_pose or "
                                            "mocap_xyz", robot.name, robot.controller));
  const mjModel* m = env.model();
  const mjData* d = env.data();
  const Eigen::Vector3d hand(d->xpos + 3 * robot.hand_body_id);
  const Eigen::Vector3d mocap(d->mocap_pos + 3 * m->body_mocapid[robot.mocap_body_id]);
  // The mocap is welded to the hand: send it where the hand is when the grip site is at the target.
  Eigen::Vector3d delta = (target_pos + (hand - obs.ee_pos_w) - mocap) / kMocapStepM;
  const double biggest = delta.cwiseAbs().maxCoeff();
  if (biggest > 1.0) delta /= biggest;  // shrink uniformly: the direction is kept
  Eigen::VectorXd a(4);
  a << delta, gripper;
  return a;
}

Eigen::Vector3d PushDirection(const envs::Env& env, int object, const Eigen::Vector3d& from_w,
                              const Eigen::Vector3d& region_center_w) {
  const mjModel* m = env.model();
  const int body = object >= 0 ? env.task().objects.at(object).body_id : -1;
  for (int j = 0; body >= 0 && j < m->njnt; ++j) {
    if (m->jnt_bodyid[j] != body || m->jnt_type[j] != mjJNT_SLIDE) continue;
    Eigen::Vector3d axis(env.data()->xaxis + 3 * j);
    if (axis.norm() > 0) return axis.normalized();
  }
  Eigen::Vector3d toward = region_center_w - from_w;
  toward.z() = 0;
  if (toward.norm() < 1e-9)
    throw std::logic_error("saycan: push toward a region that lies straight below or above the grip site");
  return toward.normalized();
}

Primitive::Primitive(Kind kind, int object, const envs::Obs& start, const SkillConfig& config,
                     const Eigen::Vector3d& stroke_dir_w, bool closed)
    : kind_(kind), object_(object), config_(config), stroke_dir_(stroke_dir_w), push_closed_(closed) {
  start_z_ = last_z_ = grip_z_ = start.ee_pos_w.z();
  xy_ = start.ee_pos_w.head<2>();
  start_pos_ = start.ee_pos_w;
  rot_ = start.ee_quat_w.toRotationMatrix();
  if (kind == Kind::kPush && std::abs(stroke_dir_.norm() - 1.0) > 1e-6)
    throw std::invalid_argument("saycan: a push primitive needs a unit stroke direction");
}

// The stroke: along the direction from the start, at place_speed, until it stalls or reaches kPushStrokeM.
Eigen::VectorXd Primitive::PushAct(const envs::Env& env, const envs::Obs& obs) {
  const double progress = (obs.ee_pos_w - start_pos_).dot(stroke_dir_);
  if (phase_ == Phase::kDescend && phase_steps_ > 0) {
    stalled_ = phase_steps_ > kStallGraceSteps && progress - last_progress_ < config_.stall_m ? stalled_ + 1 : 0;
    if (stalled_ >= config_.stall_steps) descent_end_ = "stall";
    else if (progress >= kPushStrokeM) descent_end_ = "cap";
    if (!descent_end_.empty()) Enter(Phase::kDone);
  }
  last_progress_ = progress;
  ++phase_steps_;
  const double ahead = phase_ == Phase::kDescend ? config_.place_speed * manipulation::kMaxStepPos : 0.0;
  const Eigen::Vector3d target = start_pos_ + (std::max(progress, 0.0) + ahead) * stroke_dir_;
  return ArmAction(env, obs, target, rot_, push_closed_ ? manipulation::kGripperClose : manipulation::kGripperOpen);
}

void Primitive::Enter(Phase p) {
  phase_ = p;
  phase_steps_ = 0;
}

Eigen::VectorXd Primitive::Act(const envs::Env& env, const envs::Obs& obs, const ContactProbe& probe) {
  if (kind_ == Kind::kPush) return PushAct(env, obs);
  const Eigen::Vector3d& ee = obs.ee_pos_w;
  const bool pick = kind_ == Kind::kPick;
  static const std::vector<int> kNone;
  const std::vector<int>& geoms = object_ >= 0 ? env.task().objects[object_].geom_ids : kNone;
  // Phase changes from what the last step showed.
  if (phase_ == Phase::kDescend && phase_steps_ > 0) {
    stalled_ = phase_steps_ > kStallGraceSteps && last_z_ - ee.z() < config_.stall_m ? stalled_ + 1 : 0;
    const bool contact = pick ? probe.HandTouches(env, geoms) : probe.TouchesSurface(env, geoms);
    if (contact) descent_end_ = "contact";
    else if (stalled_ >= config_.stall_steps) descent_end_ = "stall";
    else if (start_z_ - ee.z() >= config_.descent_cap_m) descent_end_ = "cap";
    if (!descent_end_.empty()) {
      grip_z_ = ee.z() + (pick && descent_end_ == "contact" ? config_.backoff_m : 0.0);
      Enter(Phase::kGrip);
    }
  } else if (phase_ == Phase::kGrip) {
    if (pick) {
      held_steps_ = object_ >= 0 && env.IsGrasped(object_) ? held_steps_ + 1 : 0;
      if (held_steps_ >= kHeldSteps || phase_steps_ >= config_.close_steps) {
        held_after_close_ = held_steps_ > 0;
        Enter(Phase::kLift);
      }
    } else if (phase_steps_ >= config_.open_steps) {
      Enter(Phase::kLift);
    }
  } else if (phase_ == Phase::kLift) {
    if (ee.z() >= grip_z_ + config_.lift_m - kLiftReached || phase_steps_ >= kLiftMaxSteps) Enter(Phase::kDone);
  }
  last_z_ = ee.z();
  ++phase_steps_;
  // This step's command: xy and orientation held at the skill's start pose.
  double z = grip_z_;
  if (phase_ == Phase::kDescend) z = ee.z() - (pick ? config_.pick_speed : config_.place_speed) * manipulation::kMaxStepPos;
  if (phase_ == Phase::kLift || phase_ == Phase::kDone) z = grip_z_ + config_.lift_m;
  const bool closed = pick ? phase_ != Phase::kDescend : phase_ == Phase::kDescend;
  return ArmAction(env, obs, Eigen::Vector3d(xy_.x(), xy_.y(), z), rot_,
                   closed ? manipulation::kGripperClose : manipulation::kGripperOpen);
}

SayCanEpisode RunSayCanEpisode(seq::Sequencer& seq, uint64_t seed, const SkillConfig& config) {
  SayCanEpisode ep;
  envs::Env& env = seq.env();
  const ContactProbe probe(env);
  envs::Obs obs = seq.Reset(seed);
  const int max_steps = static_cast<int>(std::ceil(env.task().horizon * config.horizon_scale));
  auto note = [&ep](const std::string& reason) {
    if (ep.failure.empty()) ep.failure = reason;
  };
  std::unique_ptr<Primitive> prim;
  int stage = -1, held = -1, settle = 0, steps = 0;
  bool ended = false;  // the skills ended before the horizon (finished or failed)
  auto finish_primitive = [&] {
    if (prim && !prim->descent_end().empty()) ep.descent_ends.push_back(prim->descent_end());
  };
  while (steps < max_steps) {
    if (seq.stage() != stage) {
      finish_primitive();
      stage = seq.stage();
      const seq::StageStats& st = seq.stats()[stage];
      if (st.ik_failures > 0) note("ik");
      else if (st.mp_failures > 0) note("motion_plan");
      const seq::SeqStep& step = seq.plan()[stage];
      if (step.condition == seq::Condition::kGrasp) {
        held = step.object;
        prim = std::make_unique<Primitive>(Primitive::Kind::kPick, step.object, obs, config);
      } else if (step.condition == seq::Condition::kPush) {
        // Push the stage's object (the nail) with the held tool, if any.
        const bool holding = held >= 0 && env.IsGrasped(held);
        if (held >= 0 && !holding) note("grasp_slipped");
        const Eigen::Vector3d center = step.region >= 0 ? env.task().regions[step.region].center_w : obs.ee_pos_w;
        prim = std::make_unique<Primitive>(Primitive::Kind::kPush, step.object, obs, config,
                                           PushDirection(env, step.object, obs.ee_pos_w, center), holding);
      } else {
        if (held < 0 || !env.IsGrasped(held)) note("grasp_slipped");
        prim = std::make_unique<Primitive>(Primitive::Kind::kPlace, held, obs, config);
      }
    }
    const Primitive::Phase before = prim->phase();
    const Eigen::VectorXd action = prim->Act(env, obs, probe);
    // Problems the primitive's phase change just showed.
    if (prim->kind() == Primitive::Kind::kPick && before == Primitive::Phase::kGrip &&
        prim->phase() == Primitive::Phase::kLift && !prim->held_after_close())
      note("grasp_failed");
    if (prim->kind() == Primitive::Kind::kPlace && prim->phase() == Primitive::Phase::kDescend && held >= 0 &&
        !env.IsGrasped(held))
      note("grasp_slipped");
    const envs::StepResult r = seq.Step(action);
    ++steps;
    obs = r.obs;
    ep.outcome.ret += r.reward;
    ep.outcome.success = ep.outcome.success || r.success;
    if (ep.outcome.success || r.terminated) break;
    if (prim->phase() == Primitive::Phase::kDone && seq.stage() == stage) {
      // The skill is over and its stage's condition did not hold (the last stage's is only recorded).
      const bool last = stage + 1 >= seq.num_stages();
      const Primitive::Kind kind = prim->kind();
      const std::string reason = kind == Primitive::Kind::kPick
                                     ? (prim->held_after_close() ? "grasp_slipped" : "grasp_failed")
                                     : (kind == Primitive::Kind::kPush ? "push_missed" : "placement_missed");
      if (!last || ++settle > config.settle_steps) {
        note(reason);
        ended = true;
        break;
      }
    }
  }
  finish_primitive();
  if (ep.outcome.success) {
    ep.failure.clear();
  } else if (!ended) {
    note("timeout");
  }
  ep.outcome.length = env.steps();
  ep.outcome.stages_completed = seq.stages_completed();
  ep.seq_metrics = seq.Metrics();
  return ep;
}

}  // namespace methods::saycan
