#include "envs/core/arm_dynamics.h"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>

#include "envs/core/mujoco_util.h"

namespace envs {

ArmIndex ResolveArm(const mjModel* m) {
  ArmIndex arm;
  arm.arm_of_dof.assign(m->nv, -1);
  for (int i = 0; i < panda::kArmDof; ++i) {
    const int joint = RequireId(m, mjOBJ_JOINT, panda::ArmJointName(i));
    arm.qpos_adr[i] = m->jnt_qposadr[joint];
    arm.dof_adr[i] = m->jnt_dofadr[joint];
    arm.actuator_id[i] = RequireId(m, mjOBJ_ACTUATOR, panda::ArmActuatorName(i));
    arm.arm_of_dof[arm.dof_adr[i]] = i;
  }
  arm.site_id = RequireId(m, mjOBJ_SITE, panda::kGripSite);
  return arm;
}

Vec7 ArmQpos(const mjData* d, const ArmIndex& arm) {
  Vec7 q;
  for (int i = 0; i < panda::kArmDof; ++i) q[i] = d->qpos[arm.qpos_adr[i]];
  return q;
}

Vec7 ArmQvel(const mjData* d, const ArmIndex& arm) {
  Vec7 v;
  for (int i = 0; i < panda::kArmDof; ++i) v[i] = d->qvel[arm.dof_adr[i]];
  return v;
}

void ArmSiteJacobian(const mjModel* m, const mjData* d, const ArmIndex& arm, std::vector<double>* scratch,
                     Mat67* jac) {
  scratch->resize(6 * static_cast<size_t>(m->nv));
  double* jacp = scratch->data();
  double* jacr = jacp + 3 * m->nv;
  mj_jacSite(m, d, jacp, jacr, arm.site_id);
  for (int r = 0; r < 3; ++r) {
    for (int i = 0; i < panda::kArmDof; ++i) {
      (*jac)(r, i) = jacp[r * m->nv + arm.dof_adr[i]];
      (*jac)(r + 3, i) = jacr[r * m->nv + arm.dof_adr[i]];
    }
  }
}

void ArmMassMatrix(const mjModel* m, const mjData* d, const ArmIndex& arm, Mat7* mass) {
  mass->setZero();
  // qM stores, for each dof i, M(i,i) then M(i,j) for its ancestors j in order (MuJoCo's sparse layout).
  for (int a = 0; a < panda::kArmDof; ++a) {
    int adr = m->dof_Madr[arm.dof_adr[a]];
    for (int j = arm.dof_adr[a]; j >= 0; j = m->dof_parentid[j], ++adr) {
      const int b = arm.arm_of_dof[j];
      if (b < 0) continue;
      (*mass)(a, b) = d->qM[adr];
      (*mass)(b, a) = d->qM[adr];
    }
  }
}

Eigen::Vector3d OrientationError(const Eigen::Matrix3d& desired, const Eigen::Matrix3d& current) {
  return 0.5 * (current.col(0).cross(desired.col(0)) + current.col(1).cross(desired.col(1)) +
                current.col(2).cross(desired.col(2)));
}

}  // namespace envs
