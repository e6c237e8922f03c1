// Arm-restricted kinematics and dynamics read from an mjData: site Jacobian and the arm block of the inertia
// matrix, plus the orientation error robosuite's OSC uses. Shared by the OSC, joint controller and IK.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "envs/core/panda.h"

struct mjModel_;
struct mjData_;
typedef struct mjModel_ mjModel;
typedef struct mjData_ mjData;

namespace envs {

using Vec7 = Eigen::Matrix<double, panda::kArmDof, 1>;
using Mat7 = Eigen::Matrix<double, panda::kArmDof, panda::kArmDof>;
using Mat67 = Eigen::Matrix<double, 6, panda::kArmDof>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// Where the arm lives in a model. Resolved once per model.
struct ArmIndex {
  std::array<int, panda::kArmDof> qpos_adr{};  // qpos addresses of joints 1..7
  std::array<int, panda::kArmDof> dof_adr{};   // dof (qvel) addresses of joints 1..7
  std::array<int, panda::kArmDof> actuator_id{};  // torque motor ids
  int site_id = -1;                            // grip site (TCP)
  std::vector<int> arm_of_dof;                 // nv entries: arm joint index of each dof, or -1
};
// Resolves the Panda's names in `m`; throws std::invalid_argument naming a missing part.
ArmIndex ResolveArm(const mjModel* m);

Vec7 ArmQpos(const mjData* d, const ArmIndex& arm);
Vec7 ArmQvel(const mjData* d, const ArmIndex& arm);
// Site Jacobian restricted to the arm dofs, world frame, rows (linear xyz; angular xyz). Needs mj_kinematics +
// mj_comPos on `d`. `scratch` is resized to 6*nv.
void ArmSiteJacobian(const mjModel* m, const mjData* d, const ArmIndex& arm, std::vector<double>* scratch,
                     Mat67* jac);
// Arm block of the joint-space inertia matrix (needs qM from mj_crb, e.g. after mj_step1 or mj_forward).
void ArmMassMatrix(const mjModel* m, const mjData* d, const ArmIndex& arm, Mat7* mass);
// robosuite's orientation_error: 0.5 * sum_i (r_i x rd_i) over the columns of current R and desired Rd.
Eigen::Vector3d OrientationError(const Eigen::Matrix3d& desired, const Eigen::Matrix3d& current);

}  // namespace envs
