// What the four Meta-World tasks share (numbers: envs/metaworld/README.md): the reward helpers (tolerance, the
// Hamacher product, gripper caging), the Sawyer readings the rewards use, the 50 fixed goals per task, and the
// MetaWorldTask base class (scene with table and walls, cameras, the Sawyer's placement and hand bounds, physics,
// and the reset: pick a goal, settle the hand at its start, place the objects).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "envs/core/task.h"

namespace envs::metaworld {

constexpr int kNumGoals = 50;      // fixed goals (rand_vecs) per task under MT1
constexpr int kRandomGoal = -1;    // MetaWorldSpec::goal: draw the goal index from the episode seed
constexpr int kHorizon = 200;      // env steps (PSL's path_length)
constexpr int kActionRepeat = 2;   // PSL's action repeat on this suite
constexpr int kSettleSteps = 50;   // env steps with the mocap held at the hand's start during reset

// reward_utils.tolerance with the "long_tail" sigmoid (value 0.1 at the margin): 1 for x in [lo, hi], else
// 1 / ((d s)^2 + 1) with d the distance to the nearest bound over the margin and s = 3. Margin 0 (or below):
// 0 outside the bounds.
double Tolerance(double x, double lo, double hi, double margin);
// The Hamacher product a b / (a + b - a b), 0 when both are 0. a, b in [0, 1].
double Hamacher(double a, double b);

// The Sawyer's parts the rewards read, resolved once per model.
struct SawyerHandles {
  int hand_body = -1;
  int left_pad_body = -1, right_pad_body = -1;
  int left_tip_site = -1, right_tip_site = -1;
  int right_finger_actuator = -1, left_finger_actuator = -1;
  std::vector<int> arm_dof_adr;  // the 7 arm joints' dofs (gravity compensation while settling)
};
SawyerHandles FindSawyer(const mjModel* m, const std::string& task);
Eigen::Vector3d HandPos(const mjData* d, const SawyerHandles& s);  // hand body (Meta-World's obs[0:3])
Eigen::Vector3d TcpCenter(const mjData* d, const SawyerHandles& s); // midpoint of the fingertip sites
// The gripper command of the last step (the action's last entry, clipped to [-1, 1]).
double GripperCommand(const mjData* d, const SawyerHandles& s);
// Fingertip distance / 0.1, clipped to [0, 1] (Meta-World's obs[3]).
double FingerGapNormalized(const mjData* d, const SawyerHandles& s);

// _gripper_caging_reward's parameters.
enum class CagingDensity { kHigh, kMedium };
struct CagingParams {
  double obj_radius;          // m
  double pad_success_thresh;  // m
  double object_reach_radius; // m (medium density)
  double xz_thresh;           // m
  double desired_effort = 1;  // gripper command that counts as fully closed
  CagingDensity density = CagingDensity::kHigh;
};
// Where the episode started (after the reset settled): the object's initial position and the TCP's.
struct EpisodeStart {
  Eigen::Vector3d obj_init = Eigen::Vector3d::Zero();
  Eigen::Vector3d tcp_init = Eigen::Vector3d::Zero();
};
double GripperCaging(const mjData* d, const SawyerHandles& s, const Eigen::Vector3d& obj, const EpisodeStart& start,
                     const CagingParams& p);
// The object position the caging reward is given: x snapped to the hand's x when within `half_length`.
Eigen::Vector3d SnapXToHand(Eigen::Vector3d obj, const Eigen::Vector3d& hand, double half_length);
// max(1 - |quat - ideal| / 0.4, 0), quats (w, x, y, z).
double QuatReward(const Eigen::Vector4d& quat, const Eigen::Vector4d& ideal);

// A per-episode random vector's box and the rule it must satisfy (Assembly: wrench and peg 10 cm apart).
struct GoalSpace {
  Eigen::VectorXd lo, hi;                          // same size; a draw is lo + u (hi - lo), u in [0, 1)
  bool (*accept)(const Eigen::VectorXd&) = nullptr;  // null: every draw
};
// 64-bit FNV-1a of the task name: the seed of its fixed goals.
uint64_t GoalSeed(const std::string& task);
// The task's 50 fixed goals, drawn from mt19937_64(GoalSeed(task)) with the engine's raw 53-bit output (identical
// on every platform, unlike std:: distributions).
std::vector<Eigen::VectorXd> FixedGoals(const std::string& task, const GoalSpace& space);

// Static description of one task.
struct MetaWorldSpec {
  std::string name;                 // e.g. "MW-Assembly"
  std::string description;          // App. G
  std::vector<PlanStep> plan;       // App. G
  Eigen::Vector3d hand_init;        // mocap start, m
  Eigen::Vector3d hand_low, hand_high;  // mocap bounds, m
  GoalSpace goals;
  int goal = kRandomGoal;           // fixed goal index 0..49, or kRandomGoal
};

class MetaWorldTask : public Task {
 public:
  // Throws std::invalid_argument for a goal index outside 0..49 (the message names the task).
  explicit MetaWorldTask(MetaWorldSpec spec);

  TaskInfo Info() const override;
  std::string SceneXml() const override;
  RobotPlacement Placement() const override;
  PhysicsOptions Physics() const override;
  void Bind(const mjModel* model, TaskInfo* info) override;
  // Goal index (the spec's, or rng() % 50), hand settled at hand_init (gripper open, 50 env steps), PlaceObjects,
  // then the episode start for the caging reward.
  void InitializeEpisode(const mjModel* model, mjData* data, Rng* rng) override;

  const MetaWorldSpec& spec() const { return spec_; }
  int goal_index() const { return goal_index_; }                 // this episode's (-1 before the first reset)
  const Eigen::VectorXd& goal_vector() const { return goal_vec_; }
  const std::vector<Eigen::VectorXd>& goals() const { return goals_; }

 protected:
  // The task's objects and fixtures (children of <worldbody>).
  virtual std::string ObjectsXml() const = 0;
  // Task info extras (objects, regions) and ids.
  virtual void AddObjects(TaskInfo* info) const = 0;
  virtual void BindObjects(const mjModel* model, TaskInfo* info) = 0;
  // Puts the objects where `goal` says; returns the object's initial position for the caging reward.
  virtual Eigen::Vector3d PlaceObjects(const mjModel* model, mjData* data, const Eigen::VectorXd& goal) = 0;

  SawyerHandles sawyer_;
  EpisodeStart start_;

 private:
  void SettleHand(const mjModel* model, mjData* data) const;

  MetaWorldSpec spec_;
  std::vector<Eigen::VectorXd> goals_;
  int goal_index_ = -1;
  Eigen::VectorXd goal_vec_;
};

// Contact attributes of Meta-World's object collision geoms (solref 0.01, solimp 0.99 0.99 0.01; condim 3, the
// bin-picking cube 4), movable: contype 1 / conaffinity 1.
inline constexpr const char* kObjectContact =
    "contype=\"1\" conaffinity=\"1\" condim=\"3\" solref=\"0.01 1\" solimp=\"0.99 0.99 0.01\"";

// MJCF helpers. Fixed geoms use contype 0 / conaffinity 3 (they meet objects and the robot, never each other);
// movable objects 1 / 1. `attrs` is extra attribute text.
std::string FixedBox(const std::string& name, const Eigen::Vector3d& pos, const Eigen::Vector3d& half,
                     const std::string& attrs);
// A camera at `pos` looking at `target`, with `up` as the image's up direction (world).
std::string LookAtCamera(const std::string& name, const Eigen::Vector3d& pos, const Eigen::Vector3d& target,
                         const Eigen::Vector3d& up, double fovy_deg);
// Sets a free joint's pose and zeroes its velocity. quat (w, x, y, z).
void SetFreeJoint(const mjModel* m, mjData* d, int joint, const Eigen::Vector3d& pos, const Eigen::Vector4d& quat);
Eigen::Vector3d SitePos(const mjData* d, int site);
Eigen::Vector3d BodyPos(const mjData* d, int body);
Eigen::Vector4d BodyQuat(const mjData* d, int body);

}  // namespace envs::metaworld
