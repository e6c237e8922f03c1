// The grasp-and-place script for RS-Lift, the PickPlace family and the NutAssembly family. It walks the
// task's App. G plan: each ("object", "grasp") step is hover -> descend -> close -> lift, each following
// ("region", "place") step is carry -> lower -> release -> retreat. Positions are closed-loop on the object's
// privileged pose, so what matters is where the object is, not where the hand thinks it is.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "methods/manipulation/grasp_spec.h"
#include "methods/scripted/oracle_policy.h"

namespace methods::scripted {

using manipulation::GraspSpec;

class PickPlaceScript final : public OraclePolicy {
 public:
  PickPlaceScript(const envs::Env& env, const envs::Obs& reset_obs);
  Eigen::VectorXd Act(const envs::Env& env, const envs::Obs& obs) override;
  int stages_completed() const override;
  // The current phase and pick, e.g. "carry1" (diagnostics: tools/oracle_trace).
  std::string phase_name() const;

 private:
  // A pick's phases in order; Retreat ends in the next pick's Hover, a lost grasp goes back to Hover.
  enum class Phase { kHover, kDescend, kClose, kLift, kCarry, kLower, kRelease, kRetreat };
  // One grasp step and its optional place step.
  struct Pick {
    int object = -1;             // TaskInfo object index
    int handle_site = -1;        // MuJoCo site id of the grasp reference when at_handle
    bool place = false;          // followed by a place step
    Eigen::Vector2d place_xy = Eigen::Vector2d::Zero();  // where the object origin goes, world, m
    double peg_top_z = 0;        // top of the target peg, world, m (0: the target is no peg)
  };

  Eigen::Vector3d GraspPoint(const envs::Env& env, const Pick& pick) const;
  Eigen::Matrix3d GraspRotation(const envs::Env& env, const Pick& pick);  // latches the goal yaw per approach
  // The closing-axis goal yaw (relative to reset, unwrapped) of a new approach: `nearest` (the faces' yaw, mod
  // `period`) or an equivalent turn that keeps joint 7 inside its range now and during the later carry.
  double ChooseGraspGoal(const GraspSpec& spec, const Pick& pick, const Eigen::Quaterniond& q, double nearest,
                         double period) const;
  // What the phases read at one step (Observe fills it once per step).
  struct Now {
    const GraspSpec* spec = nullptr;                     // the picked object's grasp spec
    Eigen::Vector3d ee = Eigen::Vector3d::Zero();        // grip-site position, world, m
    Eigen::Matrix3d ee_rot = Eigen::Matrix3d::Identity();  // grip-site orientation, world
    Eigen::Vector3d obj = Eigen::Vector3d::Zero();       // picked object's origin, world, m
    bool grasped = false;                                // Env::IsGrasped(pick.object)
    bool timeout = false;                                // the phase has run longer than kPhaseTimeout steps
    double elbow_q = 0;                                  // joint 4, rad
    double wrist_q = 0;                                  // joint 7, rad
  };
  // The action for the current pick: Observe, the lost-grasp check, then the phase's own step.
  Eigen::VectorXd Step(const envs::Env& env, const envs::Obs& obs, const Pick& pick);
  Now Observe(const envs::Env& env, const envs::Obs& obs, const Pick& pick) const;
  // Lift, carry and lower: counts the steps without a grasp; true once the object has slipped out.
  bool LostGrasp(bool grasped);
  // One function per phase: the action for this step, entering the next phase once its test holds.
  Eigen::VectorXd Hover(const envs::Env& env, const Pick& pick, const Now& now);
  Eigen::VectorXd Descend(const envs::Env& env, const Pick& pick, const Now& now);
  Eigen::VectorXd Close(const Now& now);
  Eigen::VectorXd Lift(const envs::Env& env, const Pick& pick, const Now& now);
  Eigen::VectorXd Carry(const envs::Env& env, const Pick& pick, const Now& now);
  Eigen::VectorXd Lower(const Pick& pick, const Now& now);
  Eigen::VectorXd Release(const Now& now);
  Eigen::VectorXd Retreat(const Now& now);
  // Object-origin height to carry at: the spec's, raised so the carried object (held level) clears the tops
  // of the other objects by kObjectClearance (a cereal box carried over the milk knocked it over).
  double CarryHeight(const envs::Env& env, const Pick& pick) const;
  // Yaw from the place point toward the robot base, rad.
  double Toward(const Pick& pick) const;
  // Picks the object yaw to carry at (set once when the carry starts) within the wrist's range (wrist_q: joint 7 now).
  double ChooseCarryYaw(const envs::Env& env, const Pick& pick, double wrist_q) const;
  // Carry orientation: level, turning the hand (at most kMaxTurn a step) toward carry_yaw_.
  Eigen::Matrix3d CarryRotation(const envs::Env& env, const Pick& pick, const Eigen::Vector3d& ee, double* yaw_error);
  // The hand turned to `yaw_rel` (relative to reset) about world z at grip-site position `ee`.
  Eigen::Matrix3d HandRotation(const GraspSpec& spec, double yaw_rel, const Eigen::Vector3d& ee) const;
  void Enter(Phase phase);

  std::vector<Pick> picks_;
  Eigen::Matrix3d reset_rot_ = Eigen::Matrix3d::Identity();  // grip-site orientation at reset (points down)
  Eigen::Matrix3d vertical_rot_ = Eigen::Matrix3d::Identity();  // reset_rot_ turned to point straight down
  double reset_tilt_ = 0;                                    // reset hand's lean off vertical, + = fingertips away from the base, rad
  double reset_closing_yaw_ = 0;                             // closing-axis yaw at reset, rad
  size_t current_ = 0;                                       // index into picks_
  Phase phase_ = Phase::kHover;
  int phase_steps_ = 0;                                      // steps spent in phase_
  int lost_grasp_steps_ = 0;                                 // consecutive carried steps without a grasp
  double lift_start_z_ = 0;                                  // object z when the lift began, m
  bool lift_counted_ = false;
  Eigen::Matrix3d held_rot_ = Eigen::Matrix3d::Identity();   // commanded orientation while holding
  Eigen::Vector3d hold_pos_ = Eigen::Vector3d::Zero();       // commanded position for release/hold phases
  Eigen::Vector3d prev_ee_ = Eigen::Vector3d::Zero();        // grip-site position at the previous step
  int stages_completed_ = 0;
  int plan_steps_ = 0;                                       // length of the plan (caps stages_completed)
  double closing_yaw_prev_ = 0;                              // closing-axis yaw at the previous step, rad
  double ee_yaw_rel_ = 0;                                    // hand yaw relative to reset, unwrapped, rad
  double wrist_q_ = 0;                                       // joint 7 at the latest step, rad
  bool grasp_goal_set_ = false;                              // grasp_goal_ chosen for this approach
  double grasp_goal_ = 0;                                    // closing-axis goal yaw relative to reset, unwrapped, rad
  Eigen::Vector2d base_xy_ = Eigen::Vector2d::Zero();         // robot base position, world, m
  double carry_z_ = 0;                                       // object-origin carry height of this pick, m
  double carry_obj_yaw_ = 0;                                 // carried object's handle yaw, unwrapped since the carry began, rad
  double carry_yaw_ = 0;                                     // object yaw to carry at (handle_to_robot), rad
};

}  // namespace methods::scripted
