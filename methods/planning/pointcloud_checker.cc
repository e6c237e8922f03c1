#include "methods/planning/pointcloud_checker.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <mujoco/mujoco.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

namespace planning {

struct PointCloudChecker::Impl {
  const RobotSpheres* robot = nullptr;
  const mjModel* model = nullptr;
  mjData* scratch = nullptr;
  PointCloudCheckerConfig config;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  bool has_scene = false;
  std::vector<std::pair<int, int>> self_pairs;
  std::vector<Sphere> carried;  // on robot->hand_body()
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

  ~Impl() {
    if (scratch) mj_deleteData(scratch);
  }
  bool Touches(const Eigen::Vector3d& c, double r) const {
    if (!has_scene) return false;
    pcl::Indices idx;
    std::vector<float> d2;
    return tree.radiusSearch(pcl::PointXYZ(c.x(), c.y(), c.z()), r, idx, d2, 1) > 0;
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
  if (!scene_w.empty()) {
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (const Eigen::Vector3d& p : scene_w) cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    impl_->tree.setInputCloud(cloud);
    impl_->has_scene = true;
  }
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
  for (const Eigen::Vector3d& p : object_w)
    impl_->carried.push_back({hand, -1, xmat.transpose() * (p - xpos), impl_->config.carried_point_radius_m});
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
      if (near && s.Touches(s.centers[i], all[i].radius + margin)) return false;
    }
  }
  for (const Sphere& sphere : s.carried)
    if (s.Touches(s.robot->WorldCenter(sphere, s.scratch), sphere.radius + margin)) return false;
  for (const auto& [i, j] : s.self_pairs)
    if ((s.centers[i] - s.centers[j]).squaredNorm() < (all[i].radius + all[j].radius) * (all[i].radius + all[j].radius))
      return false;
  return true;
}

}  // namespace planning
