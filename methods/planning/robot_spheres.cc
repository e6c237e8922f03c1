#include "methods/planning/robot_spheres.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <mujoco/mujoco.h>
#include <stdexcept>

#include <fmt/format.h>

namespace planning {
namespace {

int JointOfQposAdr(const mjModel* m, int adr) {
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_qposadr[j] == adr && (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE)) return j;
  throw std::invalid_argument(fmt::format("planning::RobotSpheres: qpos address {} is not a hinge or slide joint", adr));
}

bool IsAncestor(const mjModel* m, int ancestor, int body) {
  for (int b = body; b > 0; b = m->body_parentid[b])
    if (b == ancestor) return true;
  return ancestor == 0;
}

// Axis-aligned bounds of a mesh geom's vertices in the geom frame.
std::pair<Eigen::Vector3d, Eigen::Vector3d> MeshBounds(const mjModel* m, int geom) {
  const int mesh = m->geom_dataid[geom];
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
    const float* p = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + v);
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], static_cast<double>(p[k]));
      hi[k] = std::max(hi[k], static_cast<double>(p[k]));
    }
  }
  return {lo, hi};
}

}  // namespace

std::vector<std::pair<Eigen::Vector3d, double>> CoverBox(const Eigen::Vector3d& half, double cell_m) {
  Eigen::Vector3i n;
  Eigen::Vector3d edge;
  for (int k = 0; k < 3; ++k) {
    n[k] = std::max(1, static_cast<int>(std::ceil(2 * half[k] / cell_m - 1e-9)));
    edge[k] = 2 * half[k] / n[k];
  }
  const double radius = 0.5 * edge.norm();
  std::vector<std::pair<Eigen::Vector3d, double>> out;
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int k = 0; k < n[2]; ++k)
        out.push_back({Eigen::Vector3d(-half[0] + (i + 0.5) * edge[0], -half[1] + (j + 0.5) * edge[1],
                                       -half[2] + (k + 0.5) * edge[2]),
                       radius});
  return out;
}

RobotSpheres::RobotSpheres(const mjModel* model, std::vector<int> arm_qpos_adr, double cell_m)
    : model_(model), arm_qpos_adr_(std::move(arm_qpos_adr)), robot_body_(model->nbody, false) {
  if (arm_qpos_adr_.empty()) throw std::invalid_argument("planning::RobotSpheres: no arm joints given");
  const int first_body = model_->jnt_bodyid[JointOfQposAdr(model_, arm_qpos_adr_.front())];
  const int last_body = model_->jnt_bodyid[JointOfQposAdr(model_, arm_qpos_adr_.back())];
  const int root = model_->body_rootid[first_body];
  for (int b = 0; b < model_->nbody; ++b) robot_body_[b] = model_->body_rootid[b] == root && b != 0;
  // Geoms of bodies moved by the first arm joint get spheres; the hand is the deepest such body past the last joint.
  int hand_depth = -1;
  for (int g = 0; g < model_->ngeom; ++g) {
    const int b = model_->geom_bodyid[g];
    if (!IsAncestor(model_, first_body, b)) continue;
    if (model_->geom_contype[g] == 0 && model_->geom_conaffinity[g] == 0) continue;
    CoverGeom(g, cell_m);
    if (IsAncestor(model_, last_body, b)) {
      int depth = 0;
      for (int a = b; a != last_body; a = model_->body_parentid[a]) ++depth;
      // Prefer the shallowest body past the last joint that has geoms (the hand, not a finger).
      if (hand_depth < 0 || depth < hand_depth) {
        hand_depth = depth;
        hand_body_ = b;
      }
    }
  }
  if (hand_body_ < 0) hand_body_ = last_body;
  // Levers for Travel: |anchor in the joint's body frame| + the body offsets down the chain to each body.
  lever_.assign(model_->nbody, std::vector<double>(arm_qpos_adr_.size(), -1.0));
  for (size_t j = 0; j < arm_qpos_adr_.size(); ++j) {
    const int joint = JointOfQposAdr(model_, arm_qpos_adr_[j]);
    slide_.push_back(model_->jnt_type[joint] == mjJNT_SLIDE);
    const int joint_body = model_->jnt_bodyid[joint];
    const double anchor = Eigen::Map<const Eigen::Vector3d>(model_->jnt_pos + 3 * joint).norm();
    for (int b = 0; b < model_->nbody; ++b) {
      if (!IsAncestor(model_, joint_body, b)) continue;
      double lever = anchor;
      for (int a = b; a != joint_body; a = model_->body_parentid[a])
        lever += Eigen::Map<const Eigen::Vector3d>(model_->body_pos + 3 * a).norm();
      lever_[b][j] = lever;
    }
  }
}

double RobotSpheres::Travel(const Sphere& s, const Eigen::VectorXd& dq) const {
  double travel = 0;
  const double reach = s.center_b.norm() + s.radius;  // body origin to the farthest point of the sphere
  for (size_t j = 0; j < arm_qpos_adr_.size(); ++j) {
    const double lever = lever_[s.body][j];
    if (lever < 0) continue;
    travel += std::abs(dq[j]) * (slide_[j] ? 1.0 : lever + reach);
  }
  return travel;
}

void RobotSpheres::CoverGeom(int g, double cell_m) {
  const mjtNum* size = model_->geom_size + 3 * g;
  std::vector<std::pair<Eigen::Vector3d, double>> local;  // geom frame
  switch (model_->geom_type[g]) {
    case mjGEOM_SPHERE:
      local.push_back({Eigen::Vector3d::Zero(), size[0]});
      break;
    case mjGEOM_CAPSULE: {
      // Centres every r/2 along the axis; the radius reaches the surface midway between two centres.
      const int n = std::max(1, static_cast<int>(std::ceil(2 * size[1] / (0.5 * size[0]))));
      const double radius = std::hypot(size[0], size[1] / n);
      for (int i = 0; i <= n; ++i) local.push_back({Eigen::Vector3d(0, 0, -size[1] + 2 * size[1] * i / n), radius});
      break;
    }
    case mjGEOM_CYLINDER: {
      const int n = std::max(1, static_cast<int>(std::ceil(2 * size[1] / size[0])));
      const double step = 2 * size[1] / n;
      for (int i = 0; i < n; ++i)
        local.push_back({Eigen::Vector3d(0, 0, -size[1] + (i + 0.5) * step), std::hypot(size[0], 0.5 * step)});
      break;
    }
    case mjGEOM_BOX:
    case mjGEOM_ELLIPSOID:
      local = CoverBox(Eigen::Vector3d(size[0], size[1], size[2]), cell_m);
      break;
    case mjGEOM_MESH: {
      const auto [lo, hi] = MeshBounds(model_, g);
      for (auto [c, r] : CoverBox(0.5 * (hi - lo), cell_m)) local.push_back({c + 0.5 * (hi + lo), r});
      break;
    }
    default:
      throw std::invalid_argument(fmt::format("planning::RobotSpheres: robot geom {} has a type ({}) that cannot be "
                                              "covered by spheres", g, static_cast<int>(model_->geom_type[g])));
  }
  const Eigen::Vector3d pos(model_->geom_pos[3 * g], model_->geom_pos[3 * g + 1], model_->geom_pos[3 * g + 2]);
  const Eigen::Quaterniond quat(model_->geom_quat[4 * g], model_->geom_quat[4 * g + 1], model_->geom_quat[4 * g + 2],
                                model_->geom_quat[4 * g + 3]);
  for (const auto& [c, r] : local) spheres_.push_back({model_->geom_bodyid[g], g, pos + quat * c, r});
}

bool RobotSpheres::IsRobotBody(int body) const {
  return body >= 0 && body < static_cast<int>(robot_body_.size()) && robot_body_[body];
}

void RobotSpheres::SetArm(const Eigen::VectorXd& q, mjData* data) const {
  if (q.size() != static_cast<int>(arm_qpos_adr_.size()))
    throw std::invalid_argument(fmt::format("planning::RobotSpheres::SetArm: q has {} entries, the arm has {} joints",
                                            q.size(), arm_qpos_adr_.size()));
  for (size_t i = 0; i < arm_qpos_adr_.size(); ++i) data->qpos[arm_qpos_adr_[i]] = q[i];
  mj_kinematics(model_, data);
}

Eigen::Vector3d RobotSpheres::WorldCenter(const Sphere& s, const mjData* data) const {
  const Eigen::Map<const Eigen::Vector3d> xpos(data->xpos + 3 * s.body);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> xmat(data->xmat + 9 * s.body);
  return xpos + xmat * s.center_b;
}

std::vector<std::pair<int, int>> RobotSpheres::SelfCollisionPairs(const Eigen::VectorXd& q_ref, mjData* scratch) const {
  SetArm(q_ref, scratch);
  auto excluded = [&](int b1, int b2) {
    for (int e = 0; e < model_->nexclude; ++e) {
      const int sig = model_->exclude_signature[e];
      if (sig == ((std::min(b1, b2) << 16) + std::max(b1, b2))) return true;
    }
    return false;
  };
  // MuJoCo's filter: bodies welded together never collide; a weld and its parent weld don't either, unless one
  // of them is the world.
  auto candidate = [&](const Sphere& a, const Sphere& b) {
    const int w1 = model_->body_weldid[a.body], w2 = model_->body_weldid[b.body];
    if (w1 == w2) return false;
    const bool filter_parent = !(model_->opt.disableflags & mjDSBL_FILTERPARENT) && w1 != 0 && w2 != 0;
    if (filter_parent && (w1 == model_->body_weldid[model_->body_parentid[w2]] ||
                          w2 == model_->body_weldid[model_->body_parentid[w1]]))
      return false;
    const bool types = (model_->geom_contype[a.geom] & model_->geom_conaffinity[b.geom]) ||
                       (model_->geom_contype[b.geom] & model_->geom_conaffinity[a.geom]);
    return types && !excluded(a.body, b.body);
  };
  // A body pair whose covers overlap at q_ref is dropped as a whole (an allowed-collision entry).
  std::vector<std::pair<int, int>> overlapping_bodies;
  for (size_t i = 0; i < spheres_.size(); ++i)
    for (size_t j = i + 1; j < spheres_.size(); ++j) {
      const Sphere &a = spheres_[i], &b = spheres_[j];
      if (candidate(a, b) && (WorldCenter(a, scratch) - WorldCenter(b, scratch)).norm() < a.radius + b.radius)
        overlapping_bodies.push_back({std::min(a.body, b.body), std::max(a.body, b.body)});
    }
  std::vector<std::pair<int, int>> pairs;
  for (size_t i = 0; i < spheres_.size(); ++i)
    for (size_t j = i + 1; j < spheres_.size(); ++j) {
      const Sphere &a = spheres_[i], &b = spheres_[j];
      const std::pair<int, int> bodies{std::min(a.body, b.body), std::max(a.body, b.body)};
      if (candidate(a, b) && std::find(overlapping_bodies.begin(), overlapping_bodies.end(), bodies) ==
                                 overlapping_bodies.end())
        pairs.push_back({static_cast<int>(i), static_cast<int>(j)});
    }
  return pairs;
}

}  // namespace planning
