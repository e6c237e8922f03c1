#include "envs/core/arm_dynamics.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <limits>
#include <stdexcept>

#include "envs/core/mujoco_util.h"

namespace envs {

ArmIndex ResolveArm(const mjModel* m, const RobotSpec& robot) {
  if (!robot.arm_motors.empty() && robot.arm_motors.size() != robot.arm_joints.size())
    throw std::invalid_argument(fmt::format("robot '{}': {} arm motors for {} arm joints", robot.name,
                                            robot.arm_motors.size(), robot.arm_joints.size()));
  ArmIndex arm;
  const int n = static_cast<int>(robot.arm_joints.size());
  arm.arm_of_dof.assign(m->nv, -1);
  arm.lower.resize(n);
  arm.upper.resize(n);
  for (int i = 0; i < n; ++i) {
    const int joint = RequireId(m, mjOBJ_JOINT, robot.arm_joints[i]);
    if (m->jnt_type[joint] != mjJNT_HINGE && m->jnt_type[joint] != mjJNT_SLIDE)
      throw std::invalid_argument(fmt::format("robot '{}': arm joint '{}' is not a hinge or slide", robot.name,
                                              robot.arm_joints[i]));
    arm.qpos_adr.push_back(m->jnt_qposadr[joint]);
    arm.dof_adr.push_back(m->jnt_dofadr[joint]);
    arm.arm_of_dof[m->jnt_dofadr[joint]] = i;
    const bool limited = m->jnt_limited[joint];
    arm.lower[i] = limited ? m->jnt_range[2 * joint] : -std::numeric_limits<double>::infinity();
    arm.upper[i] = limited ? m->jnt_range[2 * joint + 1] : std::numeric_limits<double>::infinity();
    if (!robot.arm_motors.empty()) arm.motor_id.push_back(RequireId(m, mjOBJ_ACTUATOR, robot.arm_motors[i]));
  }
  arm.site_id = RequireId(m, mjOBJ_SITE, robot.ee_site);
  arm.hand_body = RequireId(m, mjOBJ_BODY, robot.hand_body);
  if (!robot.mocap_body.empty()) {
    arm.mocap_id = m->body_mocapid[RequireId(m, mjOBJ_BODY, robot.mocap_body)];
    if (arm.mocap_id < 0)
      throw std::invalid_argument(
          fmt::format("robot '{}': body '{}' is not a mocap body", robot.name, robot.mocap_body));
  }
  return arm;
}

void ArmQpos(const mjData* d, const ArmIndex& arm, Eigen::Ref<Eigen::VectorXd> out) {
  for (int i = 0; i < arm.dof(); ++i) out[i] = d->qpos[arm.qpos_adr[i]];
}

void ArmQvel(const mjData* d, const ArmIndex& arm, Eigen::Ref<Eigen::VectorXd> out) {
  for (int i = 0; i < arm.dof(); ++i) out[i] = d->qvel[arm.dof_adr[i]];
}

Eigen::VectorXd ArmQpos(const mjData* d, const ArmIndex& arm) {
  Eigen::VectorXd q(arm.dof());
  ArmQpos(d, arm, q);
  return q;
}

void ArmSiteJacobian(const mjModel* m, const mjData* d, const ArmIndex& arm, std::vector<double>* scratch,
                     Eigen::Ref<Eigen::MatrixXd> jac) {
  scratch->resize(6 * static_cast<size_t>(m->nv));
  double* jacp = scratch->data();
  double* jacr = jacp + 3 * m->nv;
  mj_jacSite(m, d, jacp, jacr, arm.site_id);
  for (int r = 0; r < 3; ++r) {
    for (int i = 0; i < arm.dof(); ++i) {
      jac(r, i) = jacp[r * m->nv + arm.dof_adr[i]];
      jac(r + 3, i) = jacr[r * m->nv + arm.dof_adr[i]];
    }
  }
}

void ArmMassMatrix(const mjModel* m, const mjData* d, const ArmIndex& arm, Eigen::Ref<Eigen::MatrixXd> mass) {
  mass.setZero();
  // qM stores, for each dof i, M(i,i) then M(i,j) for its ancestors j in order (MuJoCo's sparse layout).
  for (int a = 0; a < arm.dof(); ++a) {
    int adr = m->dof_Madr[arm.dof_adr[a]];
    for (int j = arm.dof_adr[a]; j >= 0; j = m->dof_parentid[j], ++adr) {
      const int b = arm.arm_of_dof[j];
      if (b < 0) continue;
      mass(a, b) = d->qM[adr];
      mass(b, a) = d->qM[adr];
    }
  }
}

void ArmBias(const mjData* d, const ArmIndex& arm, Eigen::Ref<Eigen::VectorXd> out) {
  for (int i = 0; i < arm.dof(); ++i) out[i] = d->qfrc_bias[arm.dof_adr[i]];
}

Eigen::Vector3d OrientationError(const Eigen::Matrix3d& desired, const Eigen::Matrix3d& current) {
  return 0.5 * (current.col(0).cross(desired.col(0)) + current.col(1).cross(desired.col(1)) +
                current.col(2).cross(desired.col(2)));
}

}  // namespace envs
