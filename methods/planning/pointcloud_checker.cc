#include "methods/planning/pointcloud_checker.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <mujoco/mujoco.h>

#include "methods/vision/point_index.h"

namespace planning {

struct PointCloudChecker::Impl {
  const RobotSpheres* robot = nullptr;
  const mjModel* model = nullptr;
  mjData* scratch = nullptr;
  PointCloudCheckerConfig config;
  std::unique_ptr<vision::PointIndex> tree;  // the scene (null: none)
  mutable std::vector<size_t> hits;          // scratch of GeomTouches' radius queries
  std::vector<std::pair<int, int>> self_pairs;
  std::vector<Sphere> carried;  // on robot->hand_body()
  Sphere carried_bound;         // holds every carried sphere: far from the scene, none of them is queried
  Eigen::VectorXd q_ref;        // arm joints of the reference data
  mutable std::vector<Eigen::Vector3d> centers;  // world centres of robot spheres at the last checked q
  // Per body with spheres: a bounding sphere of its spheres (body frame); a body whose bound touches no point
  // skips its spheres' queries.
  struct Bound {
    int body;
    Eigen::Vector3d center_b;
    double radius;
    std::vector<int> spheres;
  };
  std::vector<Bound> bounds;
  std::vector<int> geoms;  // robot geoms the spheres cover (tested exactly against the support plane)
  // Per body with spheres (robot or carried): a sphere at the body origin that holds all of them, for SweepBound.
  std::vector<Sphere> reach;
  void Reach(const Sphere& sphere) {
    auto it = std::find_if(reach.begin(), reach.end(), [&](const Sphere& r) { return r.body == sphere.body; });
    if (it == reach.end()) it = reach.insert(reach.end(), Sphere{sphere.body, -1, Eigen::Vector3d::Zero(), 0});
    it->radius = std::max(it->radius, sphere.center_b.norm() + sphere.radius);
  }

  // Lowest world z of geom g in the scratch data's pose (primitives exactly; a mesh by its bounding box).
  double LowestZ(int g) const {
    const mjtNum* size = model->geom_size + 3 * g;
    const mjtNum* R = scratch->geom_xmat + 9 * g;  // row-major; row 2 = world z of the geom axes
    const double z = scratch->geom_xpos[3 * g + 2];
    const double ax = std::abs(R[6]), ay = std::abs(R[7]), az = std::abs(R[8]);
    switch (model->geom_type[g]) {
      case mjGEOM_SPHERE: return z - size[0];
      case mjGEOM_CAPSULE: return z - az * size[1] - size[0];
      case mjGEOM_CYLINDER: return z - az * size[1] - std::sqrt(std::max(0.0, 1 - az * az)) * size[0];
      case mjGEOM_BOX: case mjGEOM_ELLIPSOID: return z - ax * size[0] - ay * size[1] - az * size[2];
      default: return z - model->geom_rbound[g];  // meshes: their bounding sphere
    }
  }
  ~Impl() {
    if (scratch) mj_deleteData(scratch);
  }
  bool Touches(const Eigen::Vector3d& c, double r) const { return tree && tree->AnyWithin(c, r); }
  // Distance from world point p to geom g in the scratch pose (negative inside), for the primitives the robot
  // is made of; NaN for other types (their covering spheres decide).
  double GeomDistance(int g, const Eigen::Vector3d& p) const {
    const Eigen::Map<const Eigen::Vector3d> pos(scratch->geom_xpos + 3 * g);
    const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(scratch->geom_xmat + 9 * g);
    const Eigen::Vector3d l = R.transpose() * (p - pos);
    const mjtNum* size = model->geom_size + 3 * g;
    switch (model->geom_type[g]) {
      case mjGEOM_SPHERE: return l.norm() - size[0];
      case mjGEOM_CAPSULE: return Eigen::Vector3d(l.x(), l.y(), l.z() - std::clamp(l.z(), -size[1], size[1])).norm() - size[0];
      case mjGEOM_CYLINDER: {
        const double radial = l.head<2>().norm() - size[0], axial = std::abs(l.z()) - size[1];
        return radial > 0 && axial > 0 ? std::hypot(radial, axial) : std::max(radial, axial);
      }
      case mjGEOM_BOX: {
        const Eigen::Vector3d out = l.cwiseAbs() - Eigen::Vector3d(size[0], size[1], size[2]);
        return out.maxCoeff() > 0 ? out.cwiseMax(0.0).norm() : out.maxCoeff();
      }
      default: return std::nan("");
    }
  }
  // True when a scene point lies within `margin` of the geom that `sphere` covers: the points within the sphere's
  // radius + margin of its centre are candidates, then the geom's exact distance decides (the covers overshoot
  // their geoms by up to ~1 cm, enough to make fingertips at a grasp touch the support under the object).
  bool GeomTouches(const Sphere& sphere, const Eigen::Vector3d& c, double margin) const {
    if (!tree) return false;
    if (sphere.geom < 0) return tree->AnyWithin(c, sphere.radius + margin);
    tree->Within(c, sphere.radius + margin, &hits);
    for (const size_t i : hits) {
      const double d = GeomDistance(sphere.geom, tree->point(i));
      if (!(d >= margin)) return true;  // NaN (no exact distance): the sphere's word stands
    }
    return false;
  }
};

PointCloudChecker::PointCloudChecker(const RobotSpheres& robot, const mjData* reference,
                                     const std::vector<Eigen::Vector3d>& scene_w, PointCloudCheckerConfig config)
    : impl_(std::make_unique<Impl>()) {
  // mjData has no model pointer: the robot's model is the one the reference data was made for.
  impl_->robot = &robot;
  impl_->config = config;
  impl_->model = robot.model();
  impl_->scratch = mj_makeData(impl_->model);
  mj_copyData(impl_->scratch, impl_->model, reference);
  if (!scene_w.empty()) impl_->tree = std::make_unique<vision::PointIndex>(scene_w);
  const std::vector<Sphere>& all = robot.spheres();
  for (size_t i = 0; i < all.size(); ++i) {
    auto it = std::find_if(impl_->bounds.begin(), impl_->bounds.end(), [&](const Impl::Bound& b) { return b.body == all[i].body; });
    if (it == impl_->bounds.end()) {
      impl_->bounds.push_back({all[i].body, Eigen::Vector3d::Zero(), 0, {}});
      it = impl_->bounds.end() - 1;
    }
    it->spheres.push_back(static_cast<int>(i));
  }
  for (Impl::Bound& b : impl_->bounds) {
    for (int i : b.spheres) b.center_b += all[i].center_b / b.spheres.size();
    for (int i : b.spheres) b.radius = std::max(b.radius, (all[i].center_b - b.center_b).norm() + all[i].radius);
  }
  for (const Sphere& sphere : all) {
    if (std::find(impl_->geoms.begin(), impl_->geoms.end(), sphere.geom) == impl_->geoms.end())
      impl_->geoms.push_back(sphere.geom);
    impl_->Reach(sphere);
  }
  impl_->q_ref.resize(robot.arm_qpos_adr().size());
  for (int i = 0; i < impl_->q_ref.size(); ++i) impl_->q_ref[i] = reference->qpos[robot.arm_qpos_adr()[i]];
  if (config.self_collision) impl_->self_pairs = robot.SelfCollisionPairs(impl_->q_ref, impl_->scratch);
}

PointCloudChecker::~PointCloudChecker() = default;

void PointCloudChecker::AttachPoints(const std::vector<Eigen::Vector3d>& object_w) {
  impl_->robot->SetArm(impl_->q_ref, impl_->scratch);
  const int hand = impl_->robot->hand_body();
  const Eigen::Map<const Eigen::Vector3d> xpos(impl_->scratch->xpos + 3 * hand);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> xmat(impl_->scratch->xmat + 9 * hand);
  for (const Eigen::Vector3d& p : object_w) {
    impl_->carried.push_back({hand, -1, xmat.transpose() * (p - xpos), impl_->config.carried_point_radius_m});
    impl_->Reach(impl_->carried.back());
  }
  Sphere& bound = impl_->carried_bound;
  bound = {hand, -1, Eigen::Vector3d::Zero(), 0};
  for (const Sphere& c : impl_->carried) bound.center_b += c.center_b / impl_->carried.size();
  for (const Sphere& c : impl_->carried) bound.radius = std::max(bound.radius, (c.center_b - bound.center_b).norm() + c.radius);
}

bool PointCloudChecker::IsValid(const Eigen::VectorXd& q) const {
  const Impl& s = *impl_;
  s.robot->SetArm(q, s.scratch);
  const double margin = s.config.margin_m;
  const std::vector<Sphere>& all = s.robot->spheres();
  s.centers.resize(all.size());
  for (const Impl::Bound& b : s.bounds) {
    const Sphere bound{b.body, -1, b.center_b, b.radius};
    const bool near = s.Touches(s.robot->WorldCenter(bound, s.scratch), b.radius + margin);
    for (int i : b.spheres) {
      s.centers[i] = s.robot->WorldCenter(all[i], s.scratch);
      if (near && s.GeomTouches(all[i], s.centers[i], margin)) return false;
    }
  }
  const double floor = s.config.support_z + s.config.support_margin_m;
  for (int g : s.geoms)
    if (s.LowestZ(g) < floor) return false;
  if (!s.carried.empty()) {
    const Eigen::Vector3d bound = s.robot->WorldCenter(s.carried_bound, s.scratch);
    const bool near = s.Touches(bound, s.carried_bound.radius + margin);
    if (near || bound.z() - s.carried_bound.radius < floor) {
      for (const Sphere& sphere : s.carried) {
        const Eigen::Vector3d c = s.robot->WorldCenter(sphere, s.scratch);
        if (c.z() - sphere.radius < floor || (near && s.Touches(c, sphere.radius + margin))) return false;
      }
    }
  }
  for (const auto& [i, j] : s.self_pairs)
    if ((s.centers[i] - s.centers[j]).squaredNorm() < (all[i].radius + all[j].radius) * (all[i].radius + all[j].radius))
      return false;
  return true;
}

double PointCloudChecker::SweepBound(const Eigen::VectorXd& dq) const {
  double travel = 0;
  for (const Sphere& reach : impl_->reach) travel = std::max(travel, impl_->robot->Travel(reach, dq));
  return travel;
}

}  // namespace planning
