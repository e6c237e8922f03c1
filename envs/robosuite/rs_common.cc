#include "envs/robosuite/rs_common.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace envs::robosuite {
namespace {

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool IsIn(int id, const std::vector<int>& ids) { return std::find(ids.begin(), ids.end(), id) != ids.end(); }

}  // namespace

RobotHandles FindRobotHandles(const mjModel* model) {
  RobotHandles robot;
  for (int i = 0; i < model->nsite; ++i) {
    const char* name = mj_id2name(model, mjOBJ_SITE, i);
    if (name && EndsWith(name, "grip_site")) robot.grip_site = i;
  }
  for (int i = 0; i < model->ngeom; ++i) {
    const char* raw = mj_id2name(model, mjOBJ_GEOM, i);
    if (!raw || !Contains(raw, "pad") || model->geom_contype[i] + model->geom_conaffinity[i] == 0) continue;
    const std::string name = raw;
    if (Contains(name, "left") || Contains(name, "finger1")) robot.left_pad_geoms.push_back(i);
    else if (Contains(name, "right") || Contains(name, "finger2")) robot.right_pad_geoms.push_back(i);
  }
  if (robot.grip_site < 0) throw std::logic_error("robosuite task: the model has no site named '*grip_site'");
  if (robot.left_pad_geoms.empty() || robot.right_pad_geoms.empty())
    throw std::logic_error(
        "robosuite task: the model needs colliding finger-pad geoms named '*left*pad*' and '*right*pad*' "
        "(or '*finger1*pad*' / '*finger2*pad*') for robosuite's grasp test");
  return robot;
}

int RequireId(const mjModel* model, mjtObj type, const std::string& name, const std::string& task) {
  const int id = mj_name2id(model, type, name.c_str());
  if (id < 0) throw std::logic_error(fmt::format("{}: the compiled model has no {} named '{}'", task,
                                                 mju_type2Str(type), name));
  return id;
}

std::vector<int> GeomsOfSubtree(const mjModel* model, int body_id) {
  std::vector<int> geoms;
  for (int g = 0; g < model->ngeom; ++g) {
    for (int b = model->geom_bodyid[g]; b > 0; b = model->body_parentid[b]) {
      if (b == body_id) {
        geoms.push_back(g);
        break;
      }
    }
  }
  return geoms;
}

bool CheckGrasp(const mjData* data, const RobotHandles& robot, const std::vector<int>& object_geoms) {
  bool left = false;
  bool right = false;
  for (int i = 0; i < data->ncon; ++i) {
    const int g1 = data->contact[i].geom1;
    const int g2 = data->contact[i].geom2;
    const bool object1 = IsIn(g1, object_geoms);
    const bool object2 = IsIn(g2, object_geoms);
    if (!object1 && !object2) continue;
    const int other = object1 ? g2 : g1;
    left = left || IsIn(other, robot.left_pad_geoms);
    right = right || IsIn(other, robot.right_pad_geoms);
  }
  return left && right;
}

Eigen::Vector3d GripPos(const mjData* data, const RobotHandles& robot) { return SitePos(data, robot.grip_site); }

Eigen::Vector3d BodyPos(const mjData* data, int body_id) {
  return Eigen::Vector3d(data->xpos[3 * body_id], data->xpos[3 * body_id + 1], data->xpos[3 * body_id + 2]);
}

Eigen::Vector3d SitePos(const mjData* data, int site_id) {
  return Eigen::Vector3d(data->site_xpos[3 * site_id], data->site_xpos[3 * site_id + 1],
                         data->site_xpos[3 * site_id + 2]);
}

double Closeness(double distance, double scale) { return 1.0 - std::tanh(scale * distance); }

bool GripperAway(const Eigen::Vector3d& grip_pos, const Eigen::Vector3d& object_pos) {
  return Closeness((grip_pos - object_pos).norm()) < 0.6;
}

void SetFreeJointPose(const mjModel* model, mjData* data, int joint_id, const Eigen::Vector3d& pos_w, double yaw) {
  if (model->jnt_type[joint_id] != mjJNT_FREE)
    throw std::logic_error(fmt::format("joint '{}' is not a free joint", mj_id2name(model, mjOBJ_JOINT, joint_id)));
  const int qadr = model->jnt_qposadr[joint_id];
  const int vadr = model->jnt_dofadr[joint_id];
  const Eigen::Quaterniond q = YawQuat(yaw);
  const double pose[7] = {pos_w.x(), pos_w.y(), pos_w.z(), q.w(), q.x(), q.y(), q.z()};
  std::copy(pose, pose + 7, data->qpos + qadr);
  std::fill(data->qvel + vadr, data->qvel + vadr + 6, 0.0);
}

Eigen::Quaterniond YawQuat(double yaw) { return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())); }

double Uniform(Rng* rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(*rng); }

ObjectInfo NamedObject(const std::string& name, std::vector<std::string> labels, bool movable) {
  ObjectInfo object;
  object.name = name;
  object.labels = std::move(labels);
  object.movable = movable;
  return object;
}

RegionInfo NamedRegion(const std::string& name, std::vector<std::string> labels) {
  RegionInfo region;
  region.name = name;
  region.labels = std::move(labels);
  return region;
}

std::string Vec3(double x, double y, double z) { return fmt::format("{:.6g} {:.6g} {:.6g}", x, y, z); }

std::string BoxGeom(const std::string& name, const Eigen::Vector3d& pos, const Eigen::Vector3d& half,
                    const std::string& extra) {
  const std::string name_attr = name.empty() ? "" : fmt::format(" name=\"{}\"", name);
  return fmt::format("<geom{} type=\"box\" pos=\"{}\" size=\"{}\" {}/>\n", name_attr, Vec3(pos.x(), pos.y(), pos.z()),
                     Vec3(half.x(), half.y(), half.z()), extra);
}

std::string SupportPlaneXml(const std::string& name, double z, const std::string& plane_attrs) {
  return fmt::format(
      "<geom name=\"{}\" type=\"plane\" pos=\"0 0 {:.6g}\" size=\"1.5 1.5 0.1\" friction=\"{:.6g} {:.6g} {:.6g}\" "
      "rgba=\"0 0 0 0\" group=\"4\" {}/>\n",
      name, z, kSupportFriction[0], kSupportFriction[1], kSupportFriction[2], plane_attrs);
}

std::string TableXml(const std::string& name, double cx, double cy, double top_z, double size_x, double size_y,
                     double thickness, bool support_plane, const std::string& plane_attrs) {
  const double leg_half = (top_z - thickness) / 2;
  std::string xml = support_plane ? SupportPlaneXml(name + "_support", top_z, plane_attrs) : "";
  xml += fmt::format("<body name=\"{}\" pos=\"{}\">\n", name, Vec3(cx, cy, top_z - thickness / 2));
  xml += BoxGeom(name + "_top", {0, 0, 0}, {size_x / 2, size_y / 2, thickness / 2},
                 fmt::format("friction=\"{:.6g} {:.6g} {:.6g}\" rgba=\"0.55 0.45 0.35 1\" {}", kSupportFriction[0],
                             kSupportFriction[1], kSupportFriction[2], support_plane ? kVisualOnly : ""));
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      xml += fmt::format(
          "<geom type=\"cylinder\" pos=\"{}\" size=\"0.025 {:.6g}\" contype=\"0\" conaffinity=\"0\" "
          "rgba=\"0.3 0.3 0.3 1\"/>\n",
          Vec3(sx * (size_x / 2 - 0.1), sy * (size_y / 2 - 0.1), -thickness / 2 - leg_half), leg_half);
    }
  }
  return xml + "</body>\n";
}

std::string FloorXml() {
  return "<geom name=\"rs_floor\" type=\"plane\" size=\"3 3 0.1\" rgba=\"0.8 0.8 0.8 1\"/>\n";
}

}  // namespace envs::robosuite
