// MW-Hammer (MW: sawyer_hammer_v2.py, hammer.xml, hammerblock.xml): a hammer lying on the table and a nail
// sticking out of a wooden box on a slide joint; success once the nail is driven 9 cm in. Numbers:
// envs/metaworld/README.md, "Hammer".
#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include "envs/core/mujoco_util.h"
#include "envs/metaworld/metaworld_tasks.h"
#include "envs/metaworld/mw_common.h"

namespace envs::metaworld {
namespace {

const Eigen::Vector3d kBoxPos(0.24, 0.85, 0.0);
const Eigen::Vector3d kNailInBox(0, -0.21, 0.11);
const Eigen::Vector3d kGoalInBox(0, -0.11, 0.11);       // the target site (reward)
const Eigen::Vector3d kHeadOffset(0.16, 0.06, 0.0);      // hammer body -> the head point the reward uses
constexpr double kNailDriven = 0.09;                     // slide value of success, m
constexpr double kHandleHalfLength = 0.07;               // HAMMER_HANDLE_LENGTH / 2: caging snaps x within this
const Eigen::Vector4d kIdealQuat(1, 0, 0, 0);

std::string HammerXml() {
  std::string xml = "<body name=\"hammer\" pos=\"0 0.6 0.02\">\n<freejoint name=\"hammer_joint\"/>\n";
  xml += fmt::format("<geom name=\"hammer_handle\" {} type=\"capsule\" size=\"0.02 0.14\" zaxis=\"1 0 0\" "
                     "mass=\"0.1\" rgba=\"0.75 0.15 0.1 1\"/>\n", kObjectContact);
  xml += fmt::format("<geom name=\"hammer_head\" {} type=\"cylinder\" size=\"0.026 0.025\" pos=\"0.16 0 0\" "
                     "zaxis=\"1 0 0\" mass=\"0.2\" rgba=\"0.55 0.55 0.6 1\"/>\n", kObjectContact);
  const double faces[4][4] = {{0.026, 0.02, 0.015, 0.1}, {-0.026, 0.02, 0.015, 0.1}, {0.056, 0.038, 0.016, 0.3},
                              {-0.056, 0.038, 0.016, 0.3}};  // y, radius, half length, mass
  for (int i = 0; i < 4; ++i) {
    xml += fmt::format("<geom name=\"hammer_face{}\" {} type=\"cylinder\" size=\"{} {}\" pos=\"0.16 {} 0\" "
                       "zaxis=\"0 1 0\" mass=\"{}\" rgba=\"0.55 0.55 0.6 1\"/>\n",
                       i, kObjectContact, faces[i][1], faces[i][2], faces[i][0], faces[i][3]);
  }
  return xml + "</body>\n";
}

// The box (fixed; a slot at z 0.11 between two side blocks) with the nail on its slide joint (damping 2).
std::string NailBoxXml() {
  std::string xml = fmt::format("<body name=\"nail_box\" pos=\"{} {} {}\">\n", kBoxPos.x(), kBoxPos.y(), kBoxPos.z());
  const char* wood = "rgba=\"0.6 0.42 0.25 1\"";
  xml += FixedBox("nail_box_top", {0, 0, 0.172}, {0.1, 0.1, 0.048}, wood);
  xml += FixedBox("nail_box_side_r", {0.058, 0, 0.11}, {0.042, 0.1, 0.014}, wood);
  xml += FixedBox("nail_box_side_l", {-0.058, 0, 0.11}, {0.042, 0.1, 0.014}, wood);
  xml += FixedBox("nail_box_bottom", {0, 0, 0.048}, {0.1, 0.1, 0.048}, wood);
  xml += fmt::format("<body name=\"nail\" pos=\"{} {} {}\">\n", kNailInBox.x(), kNailInBox.y(), kNailInBox.z());
  xml += "<joint name=\"nail_slide\" type=\"slide\" axis=\"0 1 0\" range=\"0 0.1\" damping=\"2\" armature=\"0.001\"/>\n";
  xml += fmt::format("<geom name=\"nail_shaft\" {} type=\"cylinder\" size=\"0.01 0.06\" pos=\"0 0.057 0\" "
                     "zaxis=\"0 1 0\" rgba=\"0.7 0.7 0.72 1\"/>\n", kObjectContact);
  xml += fmt::format("<geom name=\"nail_head\" {} type=\"cylinder\" size=\"0.03 0.009\" zaxis=\"0 1 0\" "
                     "rgba=\"0.7 0.7 0.72 1\"/>\n", kObjectContact);
  xml += "</body>\n";
  xml += fmt::format("<site name=\"nail_goal\" pos=\"{} {} {}\" size=\"0.005\" rgba=\"0 0.8 0 1\" group=\"3\"/>\n",
                     kGoalInBox.x(), kGoalInBox.y(), kGoalInBox.z());
  return xml + "</body>\n";
}

class HammerTask final : public MetaWorldTask {
 public:
  explicit HammerTask(MetaWorldSpec spec) : MetaWorldTask(std::move(spec)) {}

  double Reward(const mjModel* m, const mjData* d) const override {
    const Eigen::Vector3d hand = HandPos(d, sawyer_);
    const Eigen::Vector3d hammer = BodyPos(d, hammer_body_);
    const Eigen::Vector3d head = hammer + kHeadOffset;
    const double r_quat = QuatReward(BodyQuat(d, hammer_body_), kIdealQuat);
    const CagingParams p{0.015, 0.02, 0.01, 0.01};
    const double r_grab = GripperCaging(d, sawyer_, SnapXToHand(hammer, hand, kHandleHalfLength), start_, p);
    const Eigen::Vector3d target = kBoxPos + kGoalInBox;
    const double r_place = 0.1 * (head.z() > 0.02 ? 1.0 : 0.0) + 0.9 * Tolerance((target - head).norm(), 0, 0.02, 0.2);
    const double reward = (2.0 * r_grab + 6.0 * r_place) * r_quat;
    return Success(m, d) && reward > 5.0 ? 10.0 : reward;
  }

  bool Success(const mjModel*, const mjData* d) const override { return d->qpos[nail_qpos_] > kNailDriven; }

  std::map<std::string, double> JointReadings(const mjModel*, const mjData* d) const override {
    return {{"nail_slide", d->qpos[nail_qpos_]}};
  }

 protected:
  std::string ObjectsXml() const override { return HammerXml() + NailBoxXml(); }

  void AddObjects(TaskInfo* info) const override {
    info->objects = {ObjectInfo{"hammer", {"red hammer", "hammer", "small red hammer handle"}, -1, {}, true},
                     ObjectInfo{"nail", {"nail", "gray nail on wooden box"}, -1, {}, false},
                     ObjectInfo{"nail_box", {"wooden box", "box"}, -1, {}, false}};
    RegionInfo nail;
    nail.name = "nail";
    nail.labels = info->objects[1].labels;
    nail.center_w = kBoxPos + kNailInBox;
    nail.half_extent = Eigen::Vector3d(0.03, 0.009, 0.03);
    nail.object_index = 1;
    info->regions = {nail};
  }

  void BindObjects(const mjModel* m, TaskInfo* info) override {
    hammer_body_ = RequireId(m, mjOBJ_BODY, "hammer");
    hammer_joint_ = RequireId(m, mjOBJ_JOINT, "hammer_joint");
    nail_qpos_ = m->jnt_qposadr[RequireId(m, mjOBJ_JOINT, "nail_slide")];
    const int bodies[3] = {hammer_body_, RequireId(m, mjOBJ_BODY, "nail"), RequireId(m, mjOBJ_BODY, "nail_box")};
    for (int o = 0; o < 3; ++o) {
      info->objects[o].body_id = bodies[o];
      for (int g = 0; g < m->ngeom; ++g) {
        if (m->geom_bodyid[g] == bodies[o]) info->objects[o].geom_ids.push_back(g);
      }
    }
  }

  // goal = the hammer's position (body origin at z 0: the table contact pushes it up, as in Meta-World).
  Eigen::Vector3d PlaceObjects(const mjModel* m, mjData* d, const Eigen::VectorXd& goal) override {
    const Eigen::Vector3d pos = goal.head<3>();
    SetFreeJoint(m, d, hammer_joint_, pos, kIdealQuat);
    return pos;
  }

 private:
  int hammer_body_ = -1, hammer_joint_ = -1, nail_qpos_ = -1;
};

}  // namespace

std::unique_ptr<Task> MakeHammerTask(int goal) {
  MetaWorldSpec s;
  s.name = "MW-Hammer";
  s.description = "use the red hammer to push in the nail.";
  s.plan = {{"red hammer", "grasp"}, {"nail", "push"}};
  s.hand_init = Eigen::Vector3d(0, 0.4, 0.2);
  s.hand_low = Eigen::Vector3d(-0.5, 0.40, 0.05);
  s.hand_high = Eigen::Vector3d(0.5, 1.0, 0.5);
  s.goals.lo = Eigen::Vector3d(-0.1, 0.4, 0.0);
  s.goals.hi = Eigen::Vector3d(0.1, 0.5, 0.0);
  s.goal = goal;
  return std::make_unique<HammerTask>(std::move(s));
}

}  // namespace envs::metaworld
