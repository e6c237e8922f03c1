// Shared pieces of the robosuite suite (envs/robosuite/README.md): the robot handles a task needs (grip site, finger pads),
// robosuite's grasp test, staged-reward helpers, free-joint pose setters and small MJCF builders.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <random>
#include <string>
#include <vector>

#include "envs/core/task.h"

namespace envs::robosuite {

// The robot parts a robosuite reward reads, resolved by name after compilation (RS: manipulation_env.py).
struct RobotHandles {
  int grip_site = -1;                  // the TCP site ("grip_site"; robosuite's gripper0_grip_site)
  std::vector<int> left_pad_geoms;     // collision geoms of the left finger pad
  std::vector<int> right_pad_geoms;    // collision geoms of the right finger pad
};

// Finds the grip site (name ending in "grip_site") and the two finger-pad geoms (names containing "pad",
// told apart by "left"/"right" or "finger1"/"finger2"). Throws std::logic_error naming what is missing.
RobotHandles FindRobotHandles(const mjModel* model);

// Resolves a name to an id of the given type; throws std::logic_error naming the object and the task.
int RequireId(const mjModel* model, mjtObj type, const std::string& name, const std::string& task);
// Every geom whose body is `body_id` or a descendant of it.
std::vector<int> GeomsOfSubtree(const mjModel* model, int body_id);

// robosuite's _check_grasp: some object geom touches a left pad geom AND some object geom touches a right one.
bool CheckGrasp(const mjData* data, const RobotHandles& robot, const std::vector<int>& object_geoms);

// Grip-site position, world frame, m.
Eigen::Vector3d GripPos(const mjData* data, const RobotHandles& robot);
// Body origin position, world frame, m (robosuite's body_xpos).
Eigen::Vector3d BodyPos(const mjData* data, int body_id);
// Site position, world frame, m.
Eigen::Vector3d SitePos(const mjData* data, int site_id);

// 1 - tanh(scale * distance): robosuite's bounded closeness term.
double Closeness(double distance, double scale = 10.0);
// robosuite's "gripper away" test used by in-bin and on-peg: 1 - tanh(10 d) < 0.6 (d > ~0.0424 m).
bool GripperAway(const Eigen::Vector3d& grip_pos, const Eigen::Vector3d& object_pos);

// Sets a free joint's pose (position + yaw about world z) and zeroes its velocity.
void SetFreeJointPose(const mjModel* model, mjData* data, int joint_id, const Eigen::Vector3d& pos_w, double yaw);
// Quaternion (w,x,y,z) of a rotation by `yaw` about world z.
Eigen::Quaterniond YawQuat(double yaw);
// Uniform draw in [lo, hi) from the episode RNG.
double Uniform(Rng* rng, double lo, double hi);

// A TaskInfo object / region with its names (ids and geometry filled later).
ObjectInfo NamedObject(const std::string& name, std::vector<std::string> labels, bool movable);
RegionInfo NamedRegion(const std::string& name, std::vector<std::string> labels);

// MJCF snippets.
std::string Vec3(double x, double y, double z);
// A box geom; `extra` holds further attributes (friction, rgba, contype...).
std::string BoxGeom(const std::string& name, const Eigen::Vector3d& pos, const Eigen::Vector3d& half,
                    const std::string& extra);
// Attributes of a geom that is seen (and segmented) but never collides.
inline constexpr const char* kVisualOnly = "contype=\"0\" conaffinity=\"0\"";
// Friction (sliding, torsional, rolling) of table tops, bin floors and their support planes.
inline constexpr double kSupportFriction[3] = {1, 0.005, 0.0001};
// An invisible collision plane at height z that stands in for flat supports (table tops, bin floors).
// Why: MuJoCo's box-box collider emits phantom contacts as deep as a box's width for boxes resting
// face-to-face (google-deepmind/mujoco#3476; seen here with objects on bin floors), which launches them.
// `plane_attrs` adds attributes to the plane (e.g. its own contype/conaffinity).
std::string SupportPlaneXml(const std::string& name, double z, const std::string& plane_attrs = "");
// A tabletop (top surface at top_z, full size x,y, thickness t) with four visual legs down to the floor.
// With support_plane, the top is visual only and an invisible plane at top_z (with `plane_attrs`) carries the objects.
std::string TableXml(const std::string& name, double cx, double cy, double top_z, double size_x, double size_y,
                     double thickness, bool support_plane, const std::string& plane_attrs = "");
// Ground plane at z = 0 (lights come from the model assembly).
std::string FloorXml();

}  // namespace envs::robosuite
