// The RS-Door script: a side grasp of the handle bar (fingers closing vertically, approaching the panel),
// then the hand follows the latch as it turns past the hook, then follows the door as it swings open. Each
// target is the handle's pose at the desired (hinge, latch) angles composed with the hand-to-latch transform
// measured when the grasp closed, so the hand moves exactly as the held handle must.
#pragma once

#include <Eigen/Geometry>

#include "methods/scripted/oracle_policy.h"

namespace methods::scripted {

class DoorScript final : public OraclePolicy {
 public:
  DoorScript(const envs::Env& env, const envs::Obs& reset_obs);
  Eigen::VectorXd Act(const envs::Env& env, const envs::Obs& obs) override;
  int stages_completed() const override { return stages_completed_; }

 private:
  enum class Phase { kPreGrasp, kApproach, kClose, kTurn, kPull, kHold };

  // Grip-site pose of a side grasp at the handle site, `standoff` m in front of it (toward the robot).
  Eigen::Isometry3d SideGrasp(const envs::Env& env, const Eigen::Matrix3d& ee_rot, double standoff) const;
  // The latch body's pose if the door were at hinge angle `hinge` and the latch at `latch`, rad.
  Eigen::Isometry3d LatchPoseAt(const envs::Env& env, double hinge, double latch) const;
  void Enter(Phase phase);

  Eigen::Vector3d closing_local_ = Eigen::Vector3d::UnitY();   // closing axis in the grip-site frame
  Eigen::Vector3d approach_local_ = Eigen::Vector3d::UnitZ();  // fingers' pointing axis in the grip-site frame
  Eigen::Isometry3d hand_in_latch_ = Eigen::Isometry3d::Identity();  // grip site relative to the latch body
  Phase phase_ = Phase::kPreGrasp;
  int phase_steps_ = 0;
  Eigen::Isometry3d hold_ = Eigen::Isometry3d::Identity();
  int stages_completed_ = 0;
};

}  // namespace methods::scripted
