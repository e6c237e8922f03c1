#include "methods/raps/executor.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "methods/manipulation/pose_control.h"

namespace methods::raps {

namespace mp = methods::manipulation;

Executor::Executor(envs::Env& env, const Library& library, GotoExit exit)
    : env_(env), library_(library), exit_(exit) {
  if (env.robot().controller != library.controller)
    throw std::invalid_argument(fmt::format("raps: the {} library drives a {} controller; {}'s robot {} has {}",
                                            library.suite, library.controller, env.task().name, env.robot().name,
                                            env.robot().controller));
  if (library.controller != "osc_pose" && library.controller != "mocap_xyz")
    throw std::logic_error("raps: no goto command for controller " + library.controller);
  mocap_ = library.controller == "mocap_xyz";
}

void Executor::Reset(const envs::Obs& obs) {
  obs_ = obs;
  hold_rot_ = obs.ee_quat_w.toRotationMatrix();
  gripper_cmd_ = mp::kGripperOpen;  // both suites' resets leave the fingers open
}

Eigen::VectorXd Executor::Command(const Eigen::Vector3d& target, double gripper) const {
  if (!mocap_) return mp::PoseAction(obs_.ee_pos_w, obs_.ee_quat_w.toRotationMatrix(), target, hold_rot_, gripper);
  // The mocap keeps its own pose between steps, so the hand settles where the summed moves put it.
  Eigen::Vector3d a = library_.command.gain * (target - obs_.ee_pos_w) / library_.command.step_m;
  if (a.cwiseAbs().maxCoeff() > 1) a /= a.cwiseAbs().maxCoeff();
  Eigen::VectorXd action(4);
  action << a, std::clamp(gripper, -1.0, 1.0);
  return action;
}

bool Executor::StepOnce(const Eigen::VectorXd& action, PrimitiveResult* r) {
  envs::StepResult s = env_.Step(action);
  r->reward += s.reward;
  r->success = r->success || s.success;
  ++r->env_steps;
  obs_ = std::move(s.obs);
  if (s.terminated) {
    r->terminated = true;
    r->error = s.error;
  }
  return !s.terminated;
}

void Executor::Goto(Eigen::Vector3d target, double gripper, int cap, PrimitiveResult* r) {
  const Workspace& ws = library_.workspace;
  target = target.cwiseMax(ws.low).cwiseMin(ws.high);
  int stalled = 0;
  gripper_cmd_ = gripper;
  for (int k = 0; k < cap; ++k) {
    const Eigen::Vector3d before = obs_.ee_pos_w;
    if (!StepOnce(Command(target, gripper), r)) return;
    if (!exit_.enabled) continue;
    const double moved = (obs_.ee_pos_w - before).norm();
    const double error = (target - obs_.ee_pos_w).norm();
    if (error < exit_.reached_m && moved < exit_.still_m) return;
    const bool stalled_now = k >= exit_.grace_steps && moved < exit_.stall_m && error > exit_.stall_min_error_m;
    stalled = stalled_now ? stalled + 1 : 0;
    if (stalled >= exit_.stall_steps) return;
  }
}

void Executor::Gripper(double gripper, int steps, PrimitiveResult* r) {
  const Eigen::Vector3d hold = obs_.ee_pos_w;
  gripper_cmd_ = gripper;
  for (int k = 0; k < steps; ++k)
    if (!StepOnce(Command(hold, gripper), r)) return;
}

void Executor::TopXYGrasp(const Eigen::Vector3d& xyz, PrimitiveResult* r) {
  // RAPS's order: open, move along y, then x, then z (signed: a negative z descends), close.
  const StepCaps& caps = library_.caps;
  Gripper(mp::kGripperOpen, caps.open_steps, r);
  for (int axis : {1, 0, 2}) {
    if (r->terminated) return;
    Goto(obs_.ee_pos_w + xyz[axis] * Eigen::Vector3d::Unit(axis), gripper_cmd_, caps.goto_steps, r);
  }
  if (!r->terminated) Gripper(mp::kGripperClose, caps.close_steps, r);
}

PrimitiveResult Executor::Run(int index, const Eigen::VectorXd& args) {
  if (index < 0 || index >= library_.num_primitives())
    throw std::invalid_argument(fmt::format("raps: primitive index {} outside [0, {})", index, library_.num_primitives()));
  if (args.size() != library_.arg_dim)
    throw std::invalid_argument(fmt::format("raps: {} args, the {} library has {}", args.size(), library_.suite,
                                            library_.arg_dim));
  const PrimitiveSpec& p = library_.primitives[index];
  const StepCaps& caps = library_.caps;
  PrimitiveResult r;
  const Eigen::Vector3d ee = obs_.ee_pos_w;
  const double goto_gripper = p.gripper == GotoGripper::kKeep ? gripper_cmd_ : mp::kGripperClose;
  switch (p.routine) {
    case Routine::kMoveDelta:
      Goto(ee + args.segment<3>(p.arg_offset), goto_gripper, caps.goto_steps, &r);
      break;
    case Routine::kTopGrasp:
      // The one distance RAPS takes as |z| rather than max(z, 0).
      Goto(ee + std::abs(args[p.arg_offset]) * p.axis, mp::kGripperOpen, caps.goto_steps, &r);
      if (!r.terminated) Gripper(mp::kGripperClose, caps.close_steps, &r);
      break;
    case Routine::kTopXYGrasp:
      TopXYGrasp(args.segment<3>(p.arg_offset), &r);
      break;
    case Routine::kMoveAxis:
      Goto(ee + std::max(args[p.arg_offset], 0.0) * p.axis, goto_gripper, caps.goto_steps, &r);
      break;
    case Routine::kOpenGripper:
      Gripper(mp::kGripperOpen, caps.open_steps, &r);
      break;
    case Routine::kCloseGripper:
      Gripper(mp::kGripperClose, caps.close_steps, &r);
      break;
  }
  r.obs = obs_;
  return r;
}

}  // namespace methods::raps
