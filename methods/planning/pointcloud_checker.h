// Collision checking from vision (paper App. D.2): the robot's link spheres at q against a k-d tree
// (vision::PointIndex, FLANN) of the robot-free scene cloud (the spheres find candidate points, the exact distance to the
// robot's primitive geoms decides), plus sphere self-collision. A grasped object is removed from
// the scene by the caller and carried with the hand as a set of small spheres around its points. Optionally a
// support plane seen in the cloud (vision::EstimateSupportHeight) is an obstacle everywhere: the robot's geoms
// (exact, from its own model) must stay above it. SweepBound bounds the travel of every sphere, so the planner
// checks edges densely enough for the margin to cover the gaps between checked states.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <vector>

#include "methods/planning/collision_checker.h"
#include "methods/planning/robot_spheres.h"

namespace planning {

struct PointCloudCheckerConfig {
  double margin_m = 0.01;             // clearance kept between every robot geom and the cloud, m
  bool self_collision = true;         // also test sphere pairs of non-adjacent robot bodies
  double carried_point_radius_m = 0.006;  // radius of the sphere around each carried object point, m
  // Height of a horizontal support (table top, bin floors) estimated from the cloud, world z, m: the half-space
  // below it is an obstacle everywhere (what the cameras see of the support ends at its visible edges; a robot
  // reaching under it from the side would hit it). -inf: none.
  double support_z = -std::numeric_limits<double>::infinity();
  double support_margin_m = 0.005;  // robot geoms and carried points must stay this far above support_z, m
};

// Not thread-safe (scratch mjData); see collision_checker.h.
class PointCloudChecker final : public CollisionChecker {
 public:
  // robot and its model must outlive the checker. `reference` supplies every non-arm joint (fingers, objects) and
  // the configuration at which self-collision pairs are calibrated; it is copied. scene_w: robot-free points, m.
  PointCloudChecker(const RobotSpheres& robot, const mjData* reference, const std::vector<Eigen::Vector3d>& scene_w,
                    PointCloudCheckerConfig config = {});
  ~PointCloudChecker() override;
  PointCloudChecker(const PointCloudChecker&) = delete;
  PointCloudChecker& operator=(const PointCloudChecker&) = delete;

  // Carries these points (world frame at the reference configuration) rigidly with robot.hand_body().
  void AttachPoints(const std::vector<Eigen::Vector3d>& object_w);
  bool IsValid(const Eigen::VectorXd& q) const override;
  // Largest travel of any robot or carried sphere along q -> q + dq (RobotSpheres::Travel), m.
  double SweepBound(const Eigen::VectorXd& dq) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace planning
