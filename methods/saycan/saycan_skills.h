// SayCan's engineered skills (paper App. E.4) after the Sequencer has moved the robot to a stage's target:
//   pick  = top grasp: lower the arm (OSC delta -z, orientation and xy held) until the hand body (not the fingers)
//           touches the object, or the descent stalls, or it reaches a cap; close the gripper; lift.
//   place = lower the held object until it touches a surface (any non-robot geom but itself), or stalls / cap;
//           open the gripper; lift.
//   push  = (Meta-World's "hit nail with hammer") stroke the held tool along the pushed object's slide axis
//           (else toward the stage's region) until the object stops or a 25 cm cap; gripper kept as it was.
// Actions: OSC delta poses on a robot whose Step() is osc_pose (the Panda), mocap deltas on a mocap_xyz robot
// (the Sawyer: 4-D, 1 cm per action unit, orientation fixed; envs/metaworld/README.md).
// Contacts come from MuJoCo (env.model()/env.data()); the primitives are open loop otherwise. RunSayCanEpisode
// drives a Sequencer with them and names the first thing that went wrong in a failed episode.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "envs/env.h"
#include "harness/api/param_table.h"
#include "methods/evaluation.h"
#include "methods/seq/sequencer.h"

namespace methods::saycan {

// The saycan.* parameters (key = "saycan." + field), described once by SkillParamTable().
struct SkillConfig {
  double pick_speed = 0.35;     // pick descent command per step, OSC action units (x 0.05 m)
  double place_speed = 0.75;    // place descent command per step, OSC action units
  double descent_cap_m = 0.15;  // the descent stops after this far, m
  double backoff_m = 0.01;      // pick: rise this far off a hand contact before closing, m
  double stall_m = 0.001;       // a step that descends less than this counts as stalled, m
  int stall_steps = 3;          // this many stalled steps in a row end the descent
  int close_steps = 10;         // most steps closing (ends early once both pads hold 3 steps)
  int open_steps = 4;           // steps opening at release
  double lift_m = 0.10;         // rise after grasping / releasing, m
  int settle_steps = 5;         // steps held after the last skill before the episode is judged
  double horizon_scale = 2.0;   // skill steps per episode = task horizon x this

  bool operator==(const SkillConfig&) const = default;
};
const harness::ParamTable<SkillConfig>& SkillParamTable();

// Contact tests on the env's MuJoCo state.
class ContactProbe {
 public:
  explicit ContactProbe(const envs::Env& env);
  // A palm geom (RobotInfo::palm_geoms: the hand, not the fingers) touches one of `geoms`.
  bool HandTouches(const envs::Env& env, const std::vector<int>& geoms) const;
  // One of `geoms` touches a geom that is neither the robot's nor in `geoms` (table, bin, peg, other objects).
  bool TouchesSurface(const envs::Env& env, const std::vector<int>& geoms) const;

 private:
  std::vector<char> hand_;   // per geom: belongs to the hand
  std::vector<char> robot_;  // per geom: belongs to the robot (arm, hand, fingers)
};

// One skill's scripted motion, stepped by the caller once per env step.
class Primitive {
 public:
  enum class Kind { kPick, kPlace, kPush };
  // kDescend is the push's stroke (a push has no grip or lift phase).
  enum class Phase { kDescend, kGrip, kLift, kDone };
  // `stroke_dir_w`: the push's unit direction, world (unused by pick and place); `closed`: a push keeps the
  // gripper closed (a held tool) or open.
  Primitive(Kind kind, int object, const envs::Obs& start, const SkillConfig& config,
            const Eigen::Vector3d& stroke_dir_w = Eigen::Vector3d::Zero(), bool closed = true);
  // The action for this step; advances the phase from what the last step showed.
  Eigen::VectorXd Act(const envs::Env& env, const envs::Obs& obs, const ContactProbe& probe);
  Phase phase() const { return phase_; }
  Kind kind() const { return kind_; }
  // How the descent ended: "contact", "stall" or "cap" (empty while descending).
  const std::string& descent_end() const { return descent_end_; }
  // Pick: both pads held the object when the gripper phase ended.
  bool held_after_close() const { return held_after_close_; }

 private:
  void Enter(Phase p);
  Eigen::VectorXd PushAct(const envs::Env& env, const envs::Obs& obs);
  Kind kind_;
  int object_;
  SkillConfig config_;
  Phase phase_ = Phase::kDescend;
  int phase_steps_ = 0;
  int stalled_ = 0;
  int held_steps_ = 0;
  double start_z_ = 0, last_z_ = 0, grip_z_ = 0;
  Eigen::Vector2d xy_ = Eigen::Vector2d::Zero();
  Eigen::Vector3d start_pos_ = Eigen::Vector3d::Zero();   // grip site at the skill's start, world
  Eigen::Vector3d stroke_dir_ = Eigen::Vector3d::Zero();  // push direction, world unit vector
  bool push_closed_ = true;
  double last_progress_ = 0;                              // push: stroke length reached at the last step, m
  Eigen::Matrix3d rot_ = Eigen::Matrix3d::Identity();
  std::string descent_end_;
  bool held_after_close_ = false;
};

// The action that moves the grip site toward (target_pos, target_rot) from `obs` with the gripper command
// `gripper`, in the env's Step() action space: osc_pose (7-D, PoseAction) or mocap_xyz (4-D: the mocap body is
// sent to the target plus the hand-to-grip-site offset, at most 1 cm per step per axis; orientation fixed).
Eigen::VectorXd ArmAction(const envs::Env& env, const envs::Obs& obs, const Eigen::Vector3d& target_pos,
                          const Eigen::Matrix3d& target_rot, double gripper);

// The unit direction, world, in which a push stage moves `object` (the pushed object, e.g. the nail): its first
// slide joint's axis, else from the grip site toward `region_center_w`, horizontal.
Eigen::Vector3d PushDirection(const envs::Env& env, int object, const Eigen::Vector3d& from_w,
                              const Eigen::Vector3d& region_center_w);

// What one episode did.
struct SayCanEpisode {
  EpisodeOutcome outcome;
  std::string failure;                   // "" on success, else ik | motion_plan | grasp_failed | grasp_slipped |
                                         // placement_missed | push_missed | timeout
  std::vector<std::string> descent_ends; // per primitive run: contact | stall | cap
  std::map<std::string, double> seq_metrics;  // the Sequencer's episode numbers
};

// Reset(seed), then per stage the primitive its condition names, until success, the last skill has finished
// (+ settle steps), a skill ended without its stage's condition (failed), or the skill-step horizon.
SayCanEpisode RunSayCanEpisode(seq::Sequencer& seq, uint64_t seed, const SkillConfig& config);

}  // namespace methods::saycan
