// Runs one RAPS primitive on an Env, closed loop on the end-effector position and the gripper (Env::Step with the
// library's controller: OSC_POSE deltas from manipulation::PoseAction, or Meta-World's 4-D mocap deltas; no suite
// internals): reward summed and success OR-ed over the low-level steps. The hand keeps the orientation it had at
// the episode's reset (the OSC holds it; the mocap controller keeps its own).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "envs/env.h"
#include "methods/raps/library.h"

namespace methods::raps {

// When a goto ends before its cap (RAPS always runs the cap; README "Departures"): settled on the target, or
// stalled against something away from it. The OSC overshoots a fast arrival by up to ~1 cm and settles over
// ~1 s, creeping the last millimetres: a looser test (4 mm, or "stalled" wherever the hand creeps) stopped
// gotos 2-4 mm short and left grasps off the object's axis (README "Measured").
struct GotoExit {
  bool enabled = true;
  double reached_m = 0.0015;         // position error below this ...
  double still_m = 0.001;            // ... and the last step moved less than this: reached
  double stall_m = 0.0005;           // a step moving less than this counts as stalled ...
  double stall_min_error_m = 0.01;   // ... only while the error is above this (near the target it is settling)
  int stall_steps = 4;               // stalled steps in a row that end the goto
  int grace_steps = 3;               // first steps (accelerating from rest) never count as stalled
};

// What one primitive did.
struct PrimitiveResult {
  double reward = 0;        // env rewards summed over the low-level steps
  bool success = false;     // the task's success test held at some low-level step
  bool terminated = false;  // the env faulted (unstable simulation)
  int env_steps = 0;
  envs::Obs obs;            // after the last low-level step
  std::string error;        // the env's fault message
};

class Executor {
 public:
  Executor(envs::Env& env, const Library& library, GotoExit exit = {});
  // Call after every env.Reset: remembers the hand orientation to hold and the current observation.
  void Reset(const envs::Obs& obs);
  // Runs primitive `index` with its argument slice already scaled (`args`: the whole D-vector, m).
  PrimitiveResult Run(int index, const Eigen::VectorXd& args);
  const envs::Obs& obs() const { return obs_; }

 private:
  // The controller's action that moves the hand toward `target` with gripper command `gripper` (+1 closes).
  Eigen::VectorXd Command(const Eigen::Vector3d& target, double gripper) const;
  void Goto(Eigen::Vector3d target, double gripper, int cap, PrimitiveResult* r);
  void Gripper(double gripper, int steps, PrimitiveResult* r);
  void TopXYGrasp(const Eigen::Vector3d& xyz, PrimitiveResult* r);
  bool StepOnce(const Eigen::VectorXd& action, PrimitiveResult* r);

  envs::Env& env_;
  const Library& library_;
  GotoExit exit_;
  envs::Obs obs_;
  Eigen::Matrix3d hold_rot_ = Eigen::Matrix3d::Identity();
  bool mocap_ = false;        // the library drives mocap_xyz (else osc_pose)
  double gripper_cmd_ = -1;   // the episode's last gripper command (GotoGripper::kKeep); open after a reset
};

}  // namespace methods::raps
