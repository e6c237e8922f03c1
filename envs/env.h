// The Env API: the only way methods see a simulated task. envs/ knows MuJoCo and nothing of methods.
// Frames: world z up, metres, radians, quaternions (w, x, y, z) unless a field says otherwise.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

struct mjModel_;
struct mjData_;
typedef struct mjModel_ mjModel;
typedef struct mjData_ mjData;

namespace envs {

// The random generator of every random draw in envs/ and of the IK's restarts (seeded by the caller).
using Rng = std::mt19937_64;

// One rendered camera image. Rows top-down, row-major.
struct Frame {
  std::string camera;              // camera name, e.g. "agentview", "eye_in_hand"
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;        // height x width x 3; empty unless requested
  std::vector<float> depth_m;      // height x width, metric z-depth along the optical axis, m; empty unless requested
  std::vector<int32_t> seg;        // height x width, TaskInfo object index, or -1 (robot: kSegRobot, background/arena: -1)
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();         // pinhole intrinsics, pixels (u right, v down)
  Eigen::Isometry3d T_world_cam = Eigen::Isometry3d::Identity();  // camera pose; camera frame x right, y down, z forward (OpenCV)
};
constexpr int32_t kSegRobot = -2;  // segmentation id of every robot geom (arm, hand, fingers)

// What to render, as in {"agentview", 128, 128, rgb+depth+seg}.
struct CameraRequest {
  std::string camera;
  int width = 84;
  int height = 84;
  bool rgb = true;
  bool depth = false;
  bool seg = false;
};

// A scene object with its language labels, resolved to MuJoCo ids once at model build time.
struct ObjectInfo {
  std::string name;                 // canonical name, e.g. "can", "square_nut", "door"
  std::vector<std::string> labels;  // language labels and synonyms, e.g. {"can", "soda can"}
  int body_id = -1;                 // MuJoCo body id of the object's root body
  std::vector<int> geom_ids;        // collision geoms belonging to the object
  bool movable = true;              // has a free joint (false: fixed or articulated like the door)
};

// A target region: a bin compartment, a peg, a handle. Used by Seq to aim and by planners as goals.
struct RegionInfo {
  std::string name;                 // e.g. "bin4", "gold_peg", "door_handle"
  std::vector<std::string> labels;  // e.g. {"bin 4", "bin4"}
  Eigen::Vector3d center_w = Eigen::Vector3d::Zero();     // world frame, m (for a handle: its site, at reset)
  Eigen::Vector3d half_extent = Eigen::Vector3d::Zero();  // axis-aligned half sizes, m
  int object_index = -1;            // TaskInfo object this region belongs to (peg, door), or -1
  // Height of the surface an object placed here comes to rest on (a compartment's floor top, the table top
  // around a peg), world z, m; NaN when the region has no support (a handle).
  double support_z = std::numeric_limits<double>::quiet_NaN();
  // An object counts as in the region only while its origin is below this height (a nut threaded onto a peg:
  // robosuite's on-peg test), world z, m; +inf when the box above is the whole test.
  double inside_below_z = std::numeric_limits<double>::infinity();
  // The region moves with its object from episode to episode (MW-Assembly's peg): center_w is nominal and its
  // x, y are the object body's at the episode's reset (object_index must be set).
  bool follows_object = false;
};

// One step of a language plan: (region label, stage termination condition), as in the paper's App. G.
struct PlanStep {
  std::string region;     // e.g. "can", "bin 4"
  std::string condition;  // grasp | place | push | open | close | turn
};

// Static facts about a task: built once, shared by every episode.
struct TaskInfo {
  std::string name;              // e.g. "RS-Can"
  std::string suite;             // e.g. "robosuite"
  std::string description;       // the paper's task description (App. G)
  int horizon = 0;               // env steps per episode (PSL's path_length)
  int action_dim = 0;            // e.g. 7 for OSC_POSE + gripper (set by the robot's controller)
  std::vector<PlanStep> plan;    // the paper's plan for this task
  std::vector<ObjectInfo> objects;
  std::vector<RegionInfo> regions;
  std::vector<std::string> cameras;  // camera names this task can render
  int action_repeat = 1;         // env steps per agent action in PSL's runs of this suite (Meta-World: 2); the
                                 // methods' *.action_repeat keys apply it, the Env never repeats actions itself
  int physics_substeps = 0;      // physics steps per env step (robosuite 25, Meta-World 5; set by the Env)
  double physics_timestep_s = 0; // seconds per physics step (robosuite 0.002, Meta-World 0.0025; set by the Env)
};

// The robot as methods see it (Env::robot()): static, resolved once per model. Ids index model(); every
// vector of arm joints is ordered base to tip and has arm_dof() entries. Hinge joints are in rad, slides in m.
struct RobotInfo {
  std::string name;                      // robot description, e.g. "panda", "free_hand" (envs/core/robot.h)
  std::string controller;                // Step()'s action space, e.g. "osc_pose", "mocap_pose"
  std::vector<std::string> controllers;  // every controller it offers ("joint_target": StepJointTarget works)
  std::vector<int> arm_qpos_adr;         // qpos addresses of the arm joints (those IK and planners move)
  std::vector<int> arm_dof_adr;          // dof (qvel) addresses of the same joints
  Eigen::VectorXd arm_lower;             // joint lower limits (jnt_range), arm_dof() entries
  Eigen::VectorXd arm_upper;             // joint upper limits
  int ee_site_id = -1;                   // end-effector (grip) site: Obs::ee_pos_w / ee_quat_w and IK's target
  int root_body_id = -1;                 // every robot geom lies in this body's subtree (segmentation kSegRobot)
  int hand_body_id = -1;                 // the palm; the fingers are bodies below it
  std::vector<int> palm_geoms;           // collision geoms of the hand that are not on a finger
  std::vector<int> left_pad_geoms;       // fingertip pad collision geoms (IsGrasped: both sides touch)
  std::vector<int> right_pad_geoms;
  int left_finger_qpos_adr = -1;         // finger slide joints: gripper_opening = left - right qpos
  int right_finger_qpos_adr = -1;
  double left_finger_open = 0;           // finger joint values when fully open, m (the Panda: +0.04, -0.04)
  double right_finger_open = 0;
  int mocap_body_id = -1;                // mocap body welded to the hand (the controller moves it), or -1
  Eigen::Vector3d base_pos_w = Eigen::Vector3d::Zero();  // where the robot stands (the task's placement), m
  std::string wrist_camera;              // camera on the hand, e.g. "eye_in_hand"
  int arm_dof() const { return static_cast<int>(arm_qpos_adr.size()); }
  bool offers(const std::string& controller_name) const {
    return std::find(controllers.begin(), controllers.end(), controller_name) != controllers.end();
  }
};

// Proprioception plus whatever frames were requested.
struct Obs {
  Eigen::Vector3d ee_pos_w = Eigen::Vector3d::Zero();   // end-effector site position, world, m
  Eigen::Quaterniond ee_quat_w = Eigen::Quaterniond::Identity();  // end-effector site orientation, world
  double gripper_opening = 0;                           // distance between finger joints, m (0 closed, 0.08 open)
  Eigen::VectorXd joint_pos;                            // arm joints, RobotInfo::arm_dof() entries, rad (m: slides)
  Eigen::VectorXd joint_vel;                            // arm joints, rad/s (m/s: slides)
  std::map<std::string, Frame> frames;                  // requested cameras by name
};

// Privileged simulator state for oracle modes and planners.
struct ObjectState {
  Eigen::Vector3d pos_w = Eigen::Vector3d::Zero();
  Eigen::Quaterniond quat_w = Eigen::Quaterniond::Identity();
};
struct State {
  std::vector<ObjectState> objects;     // indexed like TaskInfo::objects
  std::map<std::string, double> joints; // articulated parts, e.g. {"door_hinge", 0.12}
};

// The result of one env step.
struct StepResult {
  Obs obs;
  double reward = 0;
  bool success = false;      // the task's success test at this step
  bool terminated = false;   // episode over for a reason other than time (e.g. unstable sim)
  bool truncated = false;    // horizon reached
  std::string error;         // non-empty when terminated by a fault (e.g. "simulation unstable: ...")
};

// One simulated task instance. Not thread-safe: one Env per thread; create more with the factory.
class Env {
 public:
  virtual ~Env() = default;
  virtual const TaskInfo& task() const = 0;
  // Starts an episode; all randomness of the episode derives from seed.
  virtual Obs Reset(uint64_t seed) = 0;
  // Applies one action in [-1, 1]^action_dim. Throws std::invalid_argument on wrong size or non-finite values.
  virtual StepResult Step(const Eigen::VectorXd& action) = 0;
  // Renders a camera now. Throws std::invalid_argument for an unknown camera name.
  virtual Frame Render(const CameraRequest& request) = 0;
  // Frames to attach to every Obs from now on (empty: none).
  virtual void SetObservationCameras(std::vector<CameraRequest> requests) = 0;
  virtual State GetState() const = 0;
  virtual bool Success() const = 0;
  virtual double Reward() const = 0;
  virtual int steps() const = 0;  // env steps taken in this episode

  // Robot access for IK, planning and teleporting (privileged).
  virtual const mjModel* model() const = 0;
  virtual const mjData* data() const = 0;
  virtual const RobotInfo& robot() const = 0;
  std::vector<int> arm_qpos_adr() const { return robot().arm_qpos_adr; }  // shorthands for robot()'s fields
  std::vector<int> arm_dof_adr() const { return robot().arm_dof_adr; }
  int ee_site_id() const { return robot().ee_site_id; }
  // Sets the arm joints (arm_dof() entries, zero velocity) and runs forward kinematics; a held object (index)
  // moves with the hand; a mocap-driven robot's mocap body follows the hand. Throws std::invalid_argument on
  // wrong size or non-finite values.
  virtual void TeleportArm(const Eigen::VectorXd& q, int held_object = -1) = 0;
  // True when both finger pads touch the object's geoms.
  virtual bool IsGrasped(int object_index) const = 0;

  // One control step (same substeps, reward, success and truncation as Step) that drives the arm toward the
  // joint target q_target (arm_dof() entries) with the robot's "joint_target" controller instead of Step's
  // (the Panda: computed torque, kp 400, kd 40, clipped to the motor limits: small steps settle in about 4 env
  // steps, 0.3 rad jumps in about 10). gripper_action as Step's last dim (+1 closes). For tracking planned joint
  // paths: feed successive waypoints, one per step. Throws std::invalid_argument on wrong size or non-finite
  // values; a robot that does not offer "joint_target" throws std::logic_error.
  virtual StepResult StepJointTarget(const Eigen::VectorXd& q_target, double gripper_action) {
    throw std::logic_error("this Env has no joint-target controller");
  }
  // MuJoCo warnings raised in the current episode (unstable physics, full contact buffers).
  virtual int sim_warnings() const { return 0; }
};

// Creates fresh Env instances of one task (each has its own mjData; the compiled model may be shared).
using EnvFactory = std::function<std::unique_ptr<Env>()>;

}  // namespace envs
