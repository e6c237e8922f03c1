#include "methods/tamp/scene.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "methods/manipulation/arm_state.h"

namespace methods::tamp {
namespace {

constexpr double kRestMaxS = 1.0;    // resting prediction: at most this much simulated time, s
constexpr double kRestSpeed = 0.01;  // ... ends once every free object moves slower than this (m/s, rad/s)

}  // namespace

bool IsCompartment(const std::string& region) {
  const std::string bin = "_bin";
  return region.rfind("compartment", 0) == 0 ||
         (region.size() > bin.size() && region.compare(region.size() - bin.size(), bin.size(), bin) == 0);
}

envs::TaskInfo LiveTask(const envs::Env& env) {
  envs::TaskInfo task = env.task();
  for (envs::RegionInfo& r : task.regions) {
    if (!r.follows_object || r.object_index < 0) continue;
    const int body = task.objects.at(r.object_index).body_id;
    r.center_w.head<2>() = Eigen::Vector2d(env.data()->xpos[3 * body], env.data()->xpos[3 * body + 1]);
  }
  return task;
}

TampScene::TampScene(const envs::Env& e)
    : env_(e), task_(LiveTask(e)), robot_(e.model(), e.arm_qpos_adr()), limits_(manipulation::ArmLimits(e)),
      arm_adr_(e.arm_qpos_adr()), world_(mj_makeData(e.model())) {
  const mjData* d = env_.data();
  // Mocap bodies keep this episode's poses in the scratch world (MW-Assembly's peg is one; Load sets qpos only).
  mj_copyData(world_.get(), e.model(), d);
  Eigen::Matrix3d site_rot;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) site_rot(r, k) = d->site_xmat[9 * env_.ee_site_id() + 3 * r + k];
  down_rot_ = site_rot;
  closing_local_ = site_rot.transpose() * manipulation::ClosingAxis(env_);
  base_xy_ = env_.robot().base_pos_w.head<2>();
}

double TampScene::ResetClosingYaw() const {
  const Eigen::Vector3d c = down_rot_ * closing_local_;
  return std::atan2(c.y(), c.x());
}

int TampScene::FreeQposAdr(int object) const {
  const int body = task_.objects.at(object).body_id;
  const int jnt = env_.model()->body_jntadr[body];
  if (jnt < 0) throw std::logic_error(fmt::format("tamp: object '{}' has no free joint", task_.objects[object].name));
  return env_.model()->jnt_qposadr[jnt];
}

void TampScene::Load(const Qpos& qpos) const {
  std::copy(qpos.begin(), qpos.end(), world_->qpos);
  mj_kinematics(env_.model(), world_.get());
}

Qpos TampScene::WithArm(Qpos qpos, const Eigen::VectorXd& q) const {
  for (size_t i = 0; i < arm_adr_.size(); ++i) qpos[arm_adr_[i]] = q[i];
  return qpos;
}

Qpos TampScene::WithObject(Qpos qpos, int object, const Eigen::Vector3d& p, const Eigen::Quaterniond& q) const {
  const int adr = FreeQposAdr(object);
  for (int i = 0; i < 3; ++i) qpos[adr + i] = p[i];
  qpos[adr + 3] = q.w(), qpos[adr + 4] = q.x(), qpos[adr + 5] = q.y(), qpos[adr + 6] = q.z();
  return qpos;
}

void TampScene::ObjectPose(const Qpos& qpos, int object, Eigen::Vector3d* p, Eigen::Quaterniond* q) const {
  const int adr = FreeQposAdr(object);
  *p = Eigen::Vector3d(qpos[adr], qpos[adr + 1], qpos[adr + 2]);
  *q = Eigen::Quaterniond(qpos[adr + 3], qpos[adr + 4], qpos[adr + 5], qpos[adr + 6]).normalized();
}

std::unique_ptr<planning::SimChecker> TampScene::Checker(const Qpos& qpos, int held, int ignored, double finger_half,
                                                         double margin) const {
  Load(qpos);
  if (finger_half >= 0) {
    const envs::RobotInfo& r = env_.robot();
    const double f = std::min(std::abs(r.left_finger_open), finger_half);
    world_->qpos[r.left_finger_qpos_adr] = std::copysign(f, r.left_finger_open);
    world_->qpos[r.right_finger_qpos_adr] = std::copysign(f, r.right_finger_open);
    mj_kinematics(env_.model(), world_.get());
  }
  planning::SimCheckerConfig c;
  c.margin_m = margin;
  if (held >= 0) c.held_body = task_.objects.at(held).body_id;
  if (ignored >= 0) c.ignored_bodies.push_back(task_.objects.at(ignored).body_id);
  return std::make_unique<planning::SimChecker>(robot_, world_.get(), c);
}

Qpos TampScene::RestingState() const {
  const mjModel* m = env_.model();
  envs::DataPtr sim(mj_makeData(m));
  mj_copyData(sim.get(), m, env_.data());
  const std::vector<int> dofs = env_.arm_dof_adr();
  const std::vector<double> arm_q(env_.data()->qpos, env_.data()->qpos + m->nq);
  std::vector<int> free_dofs;
  for (size_t i = 0; i < task_.objects.size(); ++i) {
    if (!task_.objects[i].movable) continue;
    const int jnt = m->body_jntadr[task_.objects[i].body_id];
    if (jnt >= 0 && m->jnt_type[jnt] == mjJNT_FREE)
      for (int k = 0; k < 6; ++k) free_dofs.push_back(m->jnt_dofadr[jnt] + k);
  }
  const int max_steps = static_cast<int>(kRestMaxS / m->opt.timestep);
  for (int step = 0; step < max_steps; ++step) {
    double speed = 0;
    for (int d : free_dofs) speed = std::max(speed, std::abs(sim->qvel[d]));
    if (step > 0 && speed < kRestSpeed) break;
    for (size_t i = 0; i < arm_adr_.size(); ++i) sim->qpos[arm_adr_[i]] = arm_q[arm_adr_[i]];
    for (int d : dofs) sim->qvel[d] = 0;
    mj_step(m, sim.get());
  }
  Qpos qpos(env_.data()->qpos, env_.data()->qpos + m->nq);
  for (size_t i = 0; i < task_.objects.size(); ++i) {
    if (!task_.objects[i].movable) continue;
    const int adr = FreeQposAdr(static_cast<int>(i));
    for (int k = 0; k < 7; ++k) qpos[adr + k] = sim->qpos[adr + k];
  }
  return qpos;
}

}  // namespace methods::tamp
