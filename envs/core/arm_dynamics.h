// Arm-restricted kinematics and dynamics read from an mjData: where a robot's arm lives in a model, the site
// Jacobian and the arm block of the inertia matrix, plus the orientation error robosuite's OSC uses. Shared by the
// controllers and IK. Sizes follow the robot (ArmIndex::dof()); outputs are Eigen::Ref so that fixed-size
// callers (the 7-joint OSC) keep their fixed-size arithmetic.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "envs/core/robot.h"

struct mjModel_;
struct mjData_;
typedef struct mjModel_ mjModel;
typedef struct mjData_ mjData;

namespace envs {

using Vec6 = Eigen::Matrix<double, 6, 1>;

// Where a robot's arm, end effector and mocap body live in a model. Resolved once per model.
struct ArmIndex {
  std::vector<int> qpos_adr;     // qpos addresses of the arm joints, base to tip
  std::vector<int> dof_adr;      // their dof (qvel) addresses
  std::vector<int> motor_id;     // their torque motors (same order), empty when the joints are passive
  Eigen::VectorXd lower, upper;  // joint limits (jnt_range); -inf / +inf for an unlimited joint
  int site_id = -1;              // end-effector site
  int hand_body = -1;            // the palm body (the one a mocap weld holds)
  int mocap_id = -1;             // index into mjData::mocap_pos / mocap_quat, or -1
  std::vector<int> arm_of_dof;   // nv entries: arm joint index of each dof, or -1
  int dof() const { return static_cast<int>(qpos_adr.size()); }
};
// Resolves `robot`'s arm, site, hand and mocap names in `m`. Throws std::invalid_argument naming a missing part,
// an arm joint that is not a hinge or slide, or a motor list that does not match the joints.
ArmIndex ResolveArm(const mjModel* m, const RobotSpec& robot);

// Arm joint positions / velocities; `out` must have dof() entries.
void ArmQpos(const mjData* d, const ArmIndex& arm, Eigen::Ref<Eigen::VectorXd> out);
void ArmQvel(const mjData* d, const ArmIndex& arm, Eigen::Ref<Eigen::VectorXd> out);
Eigen::VectorXd ArmQpos(const mjData* d, const ArmIndex& arm);
// Site Jacobian restricted to the arm dofs, world frame, rows (linear xyz; angular xyz); `jac` is 6 x dof().
// Needs mj_kinematics + mj_comPos on `d`. `scratch` is resized to 6*nv.
void ArmSiteJacobian(const mjModel* m, const mjData* d, const ArmIndex& arm, std::vector<double>* scratch,
                     Eigen::Ref<Eigen::MatrixXd> jac);
// Arm block (dof() x dof()) of the joint-space inertia matrix (needs qM from mj_crb, e.g. after mj_step1).
void ArmMassMatrix(const mjModel* m, const mjData* d, const ArmIndex& arm, Eigen::Ref<Eigen::MatrixXd> mass);
// Bias forces (gravity + Coriolis, qfrc_bias) on the arm dofs.
void ArmBias(const mjData* d, const ArmIndex& arm, Eigen::Ref<Eigen::VectorXd> out);
// robosuite's orientation_error: 0.5 * sum_i (r_i x rd_i) over the columns of current R and desired Rd.
Eigen::Vector3d OrientationError(const Eigen::Matrix3d& desired, const Eigen::Matrix3d& current);

}  // namespace envs
