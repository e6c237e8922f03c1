#include "methods/planning/sim_checker.h"

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>
#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace planning {
namespace {

Eigen::Isometry3d BodyPose(const mjData* d, int body) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body);
  T.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * body);
  return T;
}

}  // namespace

struct SimChecker::Impl {
  const RobotSpheres* robot = nullptr;
  mjModel* model = nullptr;  // private copy with margins raised
  mjData* scratch = nullptr;
  SimCheckerConfig config;
  int held_qpos_adr = -1;
  Eigen::Isometry3d T_hand_held = Eigen::Isometry3d::Identity();

  ~Impl() {
    if (scratch) mj_deleteData(scratch);
    if (model) mj_deleteModel(model);
  }
  bool Counts(int body1, int body2) const {
    for (int b : config.ignored_bodies)
      if (b == body1 || b == body2) return false;
    const bool r1 = robot->IsRobotBody(body1), r2 = robot->IsRobotBody(body2);
    const bool h1 = body1 == config.held_body && body1 >= 0, h2 = body2 == config.held_body && body2 >= 0;
    if ((r1 && h2) || (r2 && h1)) return false;
    return r1 || r2 || h1 || h2;
  }
};

SimChecker::SimChecker(const RobotSpheres& robot, const mjData* reference, SimCheckerConfig config)
    : impl_(std::make_unique<Impl>()) {
  impl_->robot = &robot;
  impl_->config = config;
  impl_->model = mj_copyModel(nullptr, robot.model());
  mjModel* m = impl_->model;
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (robot.IsRobotBody(b) || (b == config.held_body && b >= 0)) m->geom_margin[g] = std::max(m->geom_margin[g], config.margin_m);
  }
  impl_->scratch = mj_makeData(m);
  mj_copyData(impl_->scratch, m, reference);
  if (config.held_body >= 0) {
    const int jnt = m->body_jntadr[config.held_body];
    if (jnt < 0 || m->jnt_type[jnt] != mjJNT_FREE)
      throw std::invalid_argument(fmt::format("planning::SimChecker: held body {} ('{}') has no free joint",
                                              config.held_body, mj_id2name(m, mjOBJ_BODY, config.held_body)));
    impl_->held_qpos_adr = m->jnt_qposadr[jnt];
    mj_kinematics(m, impl_->scratch);
    impl_->T_hand_held = BodyPose(impl_->scratch, robot.hand_body()).inverse() * BodyPose(impl_->scratch, config.held_body);
  }
}

SimChecker::~SimChecker() = default;

int SimChecker::CountCollisions(const Eigen::VectorXd& q) const {
  const Impl& s = *impl_;
  s.robot->SetArm(q, s.scratch);  // runs mj_kinematics on the shared model layout
  if (s.held_qpos_adr >= 0) {
    const Eigen::Isometry3d T = BodyPose(s.scratch, s.robot->hand_body()) * s.T_hand_held;
    const Eigen::Quaterniond quat(T.linear());
    mjtNum* qpos = s.scratch->qpos + s.held_qpos_adr;
    for (int k = 0; k < 3; ++k) qpos[k] = T.translation()[k];
    qpos[3] = quat.w(), qpos[4] = quat.x(), qpos[5] = quat.y(), qpos[6] = quat.z();
  }
  mj_kinematics(s.model, s.scratch);
  mj_collision(s.model, s.scratch);
  int count = 0;
  for (int i = 0; i < s.scratch->ncon; ++i) {
    const mjContact& c = s.scratch->contact[i];
    if (c.dist >= s.config.margin_m) continue;
    if (s.Counts(s.model->geom_bodyid[c.geom1], s.model->geom_bodyid[c.geom2])) ++count;
  }
  return count;
}

bool SimChecker::IsValid(const Eigen::VectorXd& q) const { return CountCollisions(q) == 0; }

}  // namespace planning
