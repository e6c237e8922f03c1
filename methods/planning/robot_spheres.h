// A sphere model of a MuJoCo robot arm for point-cloud collision checking (paper App. D.2 "Visual Motion
// Planning": the robot's geometry at a sampled q against the scene cloud). Every collision geom of the bodies
// moved by the arm joints is covered by spheres (primitives exactly or conservatively, meshes through their
// bounding box); sphere centres move with their body under forward kinematics (mj_kinematics).
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

struct mjModel_;
struct mjData_;
typedef struct mjModel_ mjModel;
typedef struct mjData_ mjData;

namespace planning {

// One covering sphere, fixed to a body.
struct Sphere {
  int body = -1;                                       // MuJoCo body id it moves with
  int geom = -1;                                       // geom it covers, or -1 (attached points)
  Eigen::Vector3d center_b = Eigen::Vector3d::Zero();  // centre in the body frame, m
  double radius = 0;                                   // m
};

// Conservative sphere cover of a box with half extents `half` centred at the origin of its own frame: a grid of
// cells no longer than about `cell_m`, one sphere per cell through the cell's corners.
std::vector<std::pair<Eigen::Vector3d, double>> CoverBox(const Eigen::Vector3d& half, double cell_m);

class RobotSpheres {
 public:
  // model must outlive this object. arm_qpos_adr: qpos addresses of the planned joints (envs::Env::arm_qpos_adr).
  // cell_m: target size of box/mesh cover cells, m. Throws std::invalid_argument for an address that is no joint.
  RobotSpheres(const mjModel* model, std::vector<int> arm_qpos_adr, double cell_m = 0.03);

  const mjModel* model() const { return model_; }
  const std::vector<Sphere>& spheres() const { return spheres_; }
  const std::vector<int>& arm_qpos_adr() const { return arm_qpos_adr_; }
  // True for every body of the robot's kinematic tree (base included), e.g. to filter MuJoCo contacts.
  bool IsRobotBody(int body) const;
  // The body rigidly attached past the last planned joint that carries geoms (link7 or the hand): held objects
  // are attached to it.
  int hand_body() const { return hand_body_; }
  // Writes q into data->qpos at the arm addresses and runs mj_kinematics.
  void SetArm(const Eigen::VectorXd& q, mjData* data) const;
  // World centre of a sphere after SetArm (or any kinematics) on `data`.
  Eigen::Vector3d WorldCenter(const Sphere& s, const mjData* data) const;
  // An upper bound (m) on how far any point of sphere s travels along the straight joint motion q -> q + dq, from
  // any q: sum over the arm joints that move its body of |dq_j| times the longest the lever from joint j's anchor
  // to the sphere's surface can be (the link offsets along the chain, whatever the joints in between do).
  double Travel(const Sphere& s, const Eigen::VectorXd& dq) const;
  // Index pairs of spheres on bodies that MuJoCo would test against each other (different, non-parent-child
  // bodies with compatible contype/conaffinity, no <exclude>) and that do not already overlap at configuration
  // q_ref (covers are conservative; overlaps at a known-good configuration are cover artefacts).
  std::vector<std::pair<int, int>> SelfCollisionPairs(const Eigen::VectorXd& q_ref, mjData* scratch) const;

 private:
  void CoverGeom(int geom, double cell_m);

  const mjModel* model_;
  std::vector<int> arm_qpos_adr_;
  std::vector<Sphere> spheres_;
  std::vector<bool> robot_body_;  // per body
  // Per body x arm joint: longest distance from the joint's anchor to the body's origin over all configurations
  // (-1: the joint does not move the body); slide joints: 0 (their travel is |dq| itself, see Travel).
  std::vector<std::vector<double>> lever_;
  std::vector<bool> slide_;       // per arm joint
  int hand_body_ = -1;
};

}  // namespace planning
