// The scratch world tamp plans in: a private mjData loaded with candidate world states (a full qpos: arm joints
// and object poses), `sim` collision checkers built on it, the robot facts the samplers need (the reset grip-site
// orientation, the closing axis in the grip-site frame, the robot base), and the prediction of where falling
// objects come to rest. It never steps the env.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "envs/core/mujoco_util.h"
#include "envs/env.h"
#include "methods/planning/joint_planner.h"
#include "methods/planning/robot_spheres.h"
#include "methods/planning/sim_checker.h"

namespace methods::tamp {

using Qpos = std::vector<double>;  // a full MuJoCo qpos of the env's model (arm joints, fingers, object poses)

class TampScene {
 public:
  // Build it right after Env::Reset: the grip-site orientation then is the top-down orientation grasps turn about
  // world z. `env` must outlive the scene.
  explicit TampScene(const envs::Env& env);
  TampScene(const TampScene&) = delete;
  TampScene& operator=(const TampScene&) = delete;

  const envs::Env& env() const { return env_; }
  // The task with this episode's region centres (a region that follows its object, MW-Assembly's peg, at the
  // object's reset x, y; LiveTask).
  const envs::TaskInfo& task() const { return task_; }
  // Step() holds the hand's orientation (mocap_xyz: the Sawyer): grasps and placements keep the reset one.
  bool fixed_orientation() const { return env_.robot().controller == "mocap_xyz"; }
  const planning::RobotSpheres& robot() const { return robot_; }
  const planning::JointLimits& limits() const { return limits_; }
  // The scratch data; Load() fills it (mutable through a const scene: the planner's working copy).
  mjData* world() const { return world_.get(); }
  const Eigen::Matrix3d& down_rot() const { return down_rot_; }
  const Eigen::Vector3d& closing_local() const { return closing_local_; }
  const Eigen::Vector2d& base_xy() const { return base_xy_; }
  // Closing-axis yaw of the reset orientation, world, rad.
  double ResetClosingYaw() const;

  // qpos into the scratch data, then forward kinematics.
  void Load(const Qpos& qpos) const;
  // qpos with the arm joints set to q.
  Qpos WithArm(Qpos qpos, const Eigen::VectorXd& q) const;
  // qpos with object `object`'s free joint at position p and orientation q (world).
  Qpos WithObject(Qpos qpos, int object, const Eigen::Vector3d& p, const Eigen::Quaterniond& q) const;
  // Object `object`'s pose in qpos.
  void ObjectPose(const Qpos& qpos, int object, Eigen::Vector3d* p, Eigen::Quaterniond* q) const;
  // The `sim` checker at world state qpos: `held` (or -1) carried with the hand, its fingers closed to
  // finger_half (m per finger, the grasped width; < 0: as in qpos); `ignored` (or -1) may be touched.
  std::unique_ptr<planning::SimChecker> Checker(const Qpos& qpos, int held, int ignored, double finger_half = -1,
                                               double margin = planning::kMotionMarginM) const;
  // The env's current qpos with the free objects where they come to rest: objects still falling or rocking (the
  // nuts start 6 cm above the table) are simulated forward on a scratch copy, the arm held where it is, until
  // every free object is still (at most kRestMaxS of simulated time). The planner has the simulator (privileged).
  Qpos RestingState() const;

 private:
  int FreeQposAdr(int object) const;

  const envs::Env& env_;
  const envs::TaskInfo task_;
  planning::RobotSpheres robot_;
  planning::JointLimits limits_;
  std::vector<int> arm_adr_;
  envs::DataPtr world_;
  Eigen::Matrix3d down_rot_ = Eigen::Matrix3d::Identity();  // grip-site orientation at reset, world
  Eigen::Vector3d closing_local_ = Eigen::Vector3d::UnitY();  // closing axis in the grip-site frame
  Eigen::Vector2d base_xy_ = Eigen::Vector2d::Zero();         // robot base position, world, m
};

// True for a bin compartment region ("compartment0" ..., Meta-World's "blue_bin"); the other regions are pegs.
bool IsCompartment(const std::string& region);

// env.task() with the centres of regions that follow their object (RegionInfo::follows_object) moved to the
// object body's x, y now (call after Reset).
envs::TaskInfo LiveTask(const envs::Env& env);

}  // namespace methods::tamp
