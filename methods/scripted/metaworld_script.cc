#include "methods/scripted/metaworld_script.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <stdexcept>

namespace methods::scripted {
namespace {

using Eigen::Vector3d;

constexpr double kOpen = -1.0, kClose = 1.0;
constexpr int kCloseSteps = 10;   // env steps the claws get to close (about 6 at kp 400, damping 1000)
constexpr double kMocapStep = 0.01;  // m per unit action

// Where the hand and its mocap are now.
struct HandState {
  Vector3d hand = Vector3d::Zero();   // hand body origin, world (Meta-World's hand position)
  Vector3d mocap = Vector3d::Zero();  // mocap body position, world
};

HandState ReadHand(const envs::Env& env) {
  const mjModel* m = env.model();
  const mjData* d = env.data();
  const envs::RobotInfo& r = env.robot();
  const int mocap = m->body_mocapid[r.mocap_body_id];
  HandState s;
  s.hand = Vector3d(d->xpos + 3 * r.hand_body_id);
  s.mocap = Vector3d(d->mocap_pos + 3 * mocap);
  return s;
}

Eigen::VectorXd MoveTo(const HandState& s, const Vector3d& target, double grip) {
  Eigen::VectorXd a(4);
  a.head<3>() = ((target - s.mocap) / kMocapStep).cwiseMax(-1.0).cwiseMin(1.0);
  a[3] = grip;
  return a;
}

bool Near(const Vector3d& a, const Vector3d& b, double tol) { return (a - b).norm() < tol; }
bool NearXY(const Vector3d& a, const Vector3d& b, double tol) { return (a - b).head<2>().norm() < tol; }

Vector3d ObjectPos(const envs::Env& env, int index) { return env.GetState().objects.at(index).pos_w; }

// The common skeleton: approach above a grasp point, descend, close, then the task's carry phases.
class MwScript : public OraclePolicy {
 public:
  Eigen::VectorXd Act(const envs::Env& env, const envs::Obs&) override {
    const HandState s = ReadHand(env);
    ++phase_steps_;
    switch (phase_) {
      case Phase::kAbove: {
        const Vector3d g = GraspPoint(env);
        if (NearXY(s.hand, g, 0.008)) Enter(Phase::kDescend);
        return MoveTo(s, g + Vector3d(0, 0, 0.1), kOpen);
      }
      case Phase::kDescend: {
        const Vector3d g = GraspPoint(env);
        if (Near(s.hand, g, 0.006) || phase_steps_ > 40) Enter(Phase::kClose);
        return MoveTo(s, g, kOpen);
      }
      case Phase::kClose:
        if (phase_steps_ == 1) hold_ = s.mocap;
        if (phase_steps_ >= kCloseSteps) Enter(Phase::kCarry);
        return MoveTo(s, hold_, kClose);
      case Phase::kCarry: return Carry(env, s);
    }
    return MoveTo(s, s.hand, kOpen);
  }
  int stages_completed() const override { return stages_; }

 protected:
  enum class Phase { kAbove, kDescend, kClose, kCarry };
  // The hand target of the grasp (hand body origin), world.
  virtual Vector3d GraspPoint(const envs::Env& env) const = 0;
  // After the claws closed; phase_steps_ counts from 1 in each carry sub-phase the script keeps itself.
  virtual Eigen::VectorXd Carry(const envs::Env& env, const HandState& s) = 0;
  void Enter(Phase p) {
    phase_ = p;
    phase_steps_ = 0;
  }

  Phase phase_ = Phase::kAbove;
  int phase_steps_ = 0;
  int stages_ = 0;
  Vector3d hold_ = Vector3d::Zero();
};

// Assembly: grasp the handle, lift the ring above the peg top, centre it over the peg, lower it down the peg.
class AssemblyScript final : public MwScript {
  Vector3d GraspPoint(const envs::Env& env) const override {
    return HandleSite(env) + Vector3d(-0.01, 0, 0.03);
  }
  Eigen::VectorXd Carry(const envs::Env& env, const HandState& s) override {
    const Vector3d ring = ObjectPos(env, 0);
    const Vector3d peg_top = ObjectPos(env, 1) + Vector3d(0, 0, 0.05);
    const Vector3d offset = ring - s.hand;  // the held ring relative to the hand
    if (stages_ == 0 && ring.z() > 0.03) stages_ = 1;
    Vector3d ring_goal(peg_top.x(), peg_top.y(), peg_top.z() + 0.05);
    if (!lowering_) {
      if (ring.z() < peg_top.z() + 0.03) ring_goal.head<2>() = ring.head<2>();  // lift first, straight up
      if (NearXY(ring, peg_top, 0.006) && ring.z() > peg_top.z() + 0.02) lowering_ = true;
    }
    if (lowering_) ring_goal.z() = peg_top.z() - 0.08;
    if (stages_ == 1 && env.Success()) stages_ = 2;
    return MoveTo(s, ring_goal - offset, kClose);
  }
  static Vector3d HandleSite(const envs::Env& env) {
    const envs::ObjectState w = env.GetState().objects.at(0);
    return w.pos_w + w.quat_w * Vector3d(0, -0.13, 0);
  }
  bool lowering_ = false;
};

// Disassemble: grasp the handle, lift straight up until the handle is 20 cm above its start.
class DisassembleScript final : public MwScript {
  Vector3d GraspPoint(const envs::Env& env) const override {
    const envs::ObjectState w = env.GetState().objects.at(0);
    return w.pos_w + w.quat_w * Vector3d(0, -0.13, 0) + Vector3d(-0.01, 0, 0.03);
  }
  Eigen::VectorXd Carry(const envs::Env& env, const HandState& s) override {
    if (stages_ == 0 && env.Success()) stages_ = 1;
    return MoveTo(s, Vector3d(hold_.x(), hold_.y(), 0.3), kClose);
  }
};

// Hammer: grasp the handle 4 cm behind its centre, lift, bring the head level with the nail in front of it, push
// the nail in along +y.
class HammerScript final : public MwScript {
  Vector3d GraspPoint(const envs::Env& env) const override { return ObjectPos(env, 0) + Vector3d(-0.04, 0, 0.02); }
  Eigen::VectorXd Carry(const envs::Env& env, const HandState& s) override {
    const Vector3d hammer = ObjectPos(env, 0);
    const Vector3d offset = hammer - s.hand;
    const Vector3d nail = ObjectPos(env, 1);
    if (stages_ == 0 && hammer.z() > 0.05) stages_ = 1;
    // The hammer body where its head (0.16 along +x) is level with the nail and 4 cm short of it in y.
    Vector3d goal(nail.x() - 0.16, std::min(hammer.y(), nail.y() - 0.11), nail.z() + 0.005);
    if (hammer.z() < nail.z() - 0.02) goal.head<2>() = hammer.head<2>();  // lift first
    if (!striking_ && Near(hammer, goal, 0.01) && hammer.z() > nail.z() - 0.02) striking_ = true;
    if (striking_) goal.y() = nail.y() + 0.1;
    if (stages_ == 1 && env.Success()) stages_ = 2;
    return MoveTo(s, goal - offset, kClose);
  }
  bool striking_ = false;
};

// BinPick: grasp the cube (the aim kept clear of the red bin's walls, as Meta-World's policy), lift to 18 cm,
// carry over the blue bin, lower it in.
class BinPickScript final : public MwScript {
  Vector3d GraspPoint(const envs::Env& env) const override {
    const Vector3d cube = ObjectPos(env, 0);
    return Vector3d(std::clamp(cube.x(), -0.19, -0.05), std::clamp(cube.y(), 0.67, 0.73), cube.z() + 0.04);
  }
  Eigen::VectorXd Carry(const envs::Env& env, const HandState& s) override {
    const Vector3d cube = ObjectPos(env, 0);
    const Vector3d bin(0.12, 0.7, 0.0);
    if (stages_ == 0 && cube.z() > 0.05) stages_ = 1;
    Vector3d goal(s.hand.x(), s.hand.y(), 0.18);
    if (s.hand.z() > 0.15 || over_bin_) goal.head<2>() = bin.head<2>();
    if (NearXY(s.hand, bin, 0.01) && s.hand.z() > 0.1) over_bin_ = true;
    if (over_bin_ && NearXY(s.hand, bin, 0.015)) goal.z() = 0.07;
    if (stages_ == 1 && env.Success()) stages_ = 2;
    return MoveTo(s, goal, kClose);
  }
  bool over_bin_ = false;
};

}  // namespace

std::unique_ptr<OraclePolicy> MakeMetaWorldScript(const envs::Env& env) {
  const std::string& task = env.task().name;
  if (task == "MW-Assembly") return std::make_unique<AssemblyScript>();
  if (task == "MW-Disassemble") return std::make_unique<DisassembleScript>();
  if (task == "MW-Hammer") return std::make_unique<HammerScript>();
  if (task == "MW-BinPick") return std::make_unique<BinPickScript>();
  throw std::invalid_argument(fmt::format("scripted: no Meta-World script for task '{}'", task));
}

}  // namespace methods::scripted
