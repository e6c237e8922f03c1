// Moving the arm to a stage's joint goal (paper Sec. 3.4, App. D.2): build the collision checker (seq.collision),
// plan with OMPL (seq.planner, seq.plan_time) and execute (seq.exec): `teleport` sets the joints along the path
// (Env::TeleportArm, a held object carried, as the official code), `track` follows it with the joint controller
// (Env::StepJointTarget, one waypoint per env step, then a few settling steps).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "envs/env.h"
#include "methods/planning/collision_checker.h"
#include "methods/planning/joint_planner.h"
#include "methods/planning/robot_spheres.h"
#include "methods/seq/config.h"
#include "methods/vision/scene_estimate.h"

namespace methods::seq {

// One motion's inputs besides the goal.
struct MotionContext {
  int held_object = -1;                         // TaskInfo object carried with the hand, or -1
  int target_object = -1;                       // object about to be grasped: allowed to be touched, or -1
  const vision::LabelledCloud* cloud = nullptr; // robot-free scene cloud (required for seq.collision=pointcloud)
};

struct MotionOutcome {
  planning::PlanStatus status = planning::PlanStatus::kTimeout;
  double plan_time_s = 0;           // planner wall time, s
  int env_steps = 0;                // env steps the execution took (track; teleport adds one settling step)
  double goal_error_rad = 0;        // |q - q_goal|_inf after execution, rad
  envs::StepResult last;            // the last env step's result (obs after the motion)
  double reward = 0;                // sum of rewards over those steps
  bool success = false;             // env success at any of those steps
  bool start_escaped = false;       // the start was in contact and was left through the escape ball
  double exec_cpu_s = 0;            // CPU time of the execution (the process, all threads), s
};

class ArmMotion {
 public:
  // MoveVia's descent: joint-space spacing of its waypoints (inf-norm), rad per env step.
  static constexpr double kDescentStepRad = 0.02;
  // env must outlive this. Reads seq.planner/plan_time/collision/exec/motion_plan from config.
  ArmMotion(envs::Env* env, SeqConfig config, uint64_t seed);

  const planning::RobotSpheres& robot() const { return *robot_; }
  const planning::JointLimits& limits() const { return limits_; }
  // The checker seq.collision names, for the env's current state.
  std::unique_ptr<planning::CollisionChecker> MakeChecker(const MotionContext& context) const;
  // The object `object` alone as an obstacle, to add back to a checker that lets it be touched (a grasp's
  // approach): its own cloud points filled down to the support (pointcloud), or the sim checker without the
  // exception (sim). Cheap next to MakeChecker: a few hundred points, no self-collision pairs.
  std::unique_ptr<planning::CollisionChecker> MakeObjectChecker(const MotionContext& context, int object) const;
  // Plans from the current arm joints to q_goal and executes; a failed plan leaves the robot where it was.
  // `checker`: MakeChecker(context) for the current state when the caller has it already (built here when null).
  MotionOutcome MoveTo(const Eigen::VectorXd& q_goal, const MotionContext& context,
                       const planning::CollisionChecker* checker = nullptr);
  // A grasp's approach for tracked execution: plans from the current joints to q_above (the pre-grasp pose above
  // the object) with `checker` (the object to grasp an obstacle), then descends to q_goal along the straight joint
  // segment, slowly (kDescentStepRad per waypoint). A failed plan leaves the robot where it was.
  MotionOutcome MoveVia(const Eigen::VectorXd& q_above, const Eigen::VectorXd& q_goal, int held_object,
                        const planning::CollisionChecker& checker);
  // Executes a given path (first waypoint = current joints) with seq.exec.
  MotionOutcome Execute(const std::vector<Eigen::VectorXd>& path, int held_object);

 private:
  // Plans from the current joints to q_planned with `checker`, appends `tail` (whose first waypoint is q_planned)
  // unplanned, and executes.
  MotionOutcome PlanAndExecute(const Eigen::VectorXd& q_planned, const std::vector<Eigen::VectorXd>& tail,
                               int held_object, const planning::CollisionChecker& checker);

  envs::Env* env_;
  SeqConfig config_;
  uint64_t seed_;
  std::unique_ptr<planning::RobotSpheres> robot_;
  planning::JointLimits limits_;
};

}  // namespace methods::seq
