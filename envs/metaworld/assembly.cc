// MW-Assembly and MW-Disassemble (MW: sawyer_assembly_peg_v2.py, sawyer_disassemble_peg_v2.py, same scene): a
// wrench (a ring of 8 capsules with a handle) and a peg. Assembly: put the ring over the peg; Disassemble: lift the
// ring off the peg it starts on. Numbers: envs/metaworld/README.md, "Assembly and Disassemble".
#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <cmath>

#include "envs/core/mujoco_util.h"
#include "envs/metaworld/metaworld_tasks.h"
#include "envs/metaworld/mw_common.h"

namespace envs::metaworld {
namespace {

constexpr double kRingRadius = 0.048;        // capsule centres on the axes; the diagonal ones at (0.036, 0.036)
constexpr double kRingCapsule[2] = {0.019, 0.015};  // radius, half length
constexpr double kHandleOffset = 0.13;       // handle centre from the ring centre, along the wrench's -y
constexpr double kPegRadius = 0.02, kPegHalf = 0.05;
constexpr double kHandleHalfLength = 0.01;   // WRENCH_HANDLE_LENGTH / 2: caging snaps x within this
const Eigen::Vector4d kIdealQuat(0.707, 0, 0, 0.707);  // the wrench's yaw 90 deg (reward_quat's target)

// The wrench's collision geoms (Meta-World's asmbly_col: solref 0.01, solimp 0.99 0.99 0.01, condim 3).
std::string WrenchXml() {
  std::string xml =
      "<body name=\"wrench\" pos=\"0 0.6 0.02\" quat=\"0.70710678 0 0 0.70710678\">\n"
      "<freejoint name=\"wrench_joint\"/>\n";
  const double diag = 0.036;
  const double ring[8][2] = {{kRingRadius, 0}, {0, kRingRadius}, {diag, diag},   {-kRingRadius, 0},
                             {0, -kRingRadius}, {-diag, diag},   {-diag, -diag}, {diag, -diag}};
  for (int i = 0; i < 8; ++i) {
    const double angle = std::atan2(ring[i][1], ring[i][0]);
    xml += fmt::format("<geom name=\"wrench_ring{}\" {} type=\"capsule\" size=\"{} {}\" pos=\"{} {} 0\" "
                       "zaxis=\"{:.6f} {:.6f} 0\" mass=\"0.02\" rgba=\"0.6 0.6 0.65 1\"/>\n",
                       i, kObjectContact, kRingCapsule[0], kRingCapsule[1], ring[i][0], ring[i][1], -std::sin(angle), std::cos(angle));
  }
  xml += fmt::format("<geom name=\"wrench_handle\" {} type=\"box\" size=\"0.019 0.038 0.016\" "
                     "pos=\"0 {} 0\" mass=\"0.04\" rgba=\"0.2 0.7 0.3 1\"/>\n", kObjectContact, -kHandleOffset);
  xml += fmt::format("<geom name=\"wrench_neck\" {} type=\"cylinder\" size=\"0.012 0.05\" pos=\"0 -0.1 0\" "
                     "zaxis=\"0 1 0\" mass=\"0.02\" rgba=\"0.6 0.6 0.65 1\"/>\n", kObjectContact);
  xml += "<site name=\"wrench_center\" pos=\"0 0 0\" size=\"0.004\" rgba=\"1 0 0 1\" group=\"3\"/>\n";
  xml += fmt::format("<site name=\"wrench_handle_site\" pos=\"0 {} 0\" size=\"0.005\" rgba=\"1 1 1 1\" group=\"3\"/>\n",
                     -kHandleOffset);
  return xml + "</body>\n";
}

// The peg is a mocap body: fixed during an episode, moved per episode (Meta-World moves the body in the model).
std::string PegXml() {
  return fmt::format("<body name=\"peg\" mocap=\"true\" pos=\"0.1 0.8 0.05\">\n"
                     "<geom name=\"peg_geom\" type=\"cylinder\" size=\"{} {}\" contype=\"0\" conaffinity=\"3\" "
                     "friction=\"1 0.005 0.0001\" rgba=\"0.55 0.1 0.15 1\"/>\n"
                     "<site name=\"peg_top\" pos=\"0 0 {}\" size=\"0.005\" rgba=\"0 0.8 0 1\" group=\"3\"/>\n"
                     "</body>\n", kPegRadius, kPegHalf, kPegHalf);
}

// Meta-World's rejection rule: wrench and peg at least 10 cm apart in xy.
bool FarEnough(const Eigen::VectorXd& g) { return std::hypot(g[0] - g[3], g[1] - g[4]) >= 0.1; }

class WrenchTask final : public MetaWorldTask {
 public:
  WrenchTask(MetaWorldSpec spec, bool disassemble) : MetaWorldTask(std::move(spec)), disassemble_(disassemble) {}

  double Reward(const mjModel*, const mjData* d) const override {
    const Eigen::Vector3d hand = HandPos(d, sawyer_);
    const Eigen::Vector3d handle = SitePos(d, handle_site_);
    const Eigen::Vector3d center = SitePos(d, center_site_);
    const double r_quat = QuatReward(BodyQuat(d, wrench_body_), kIdealQuat);
    CagingParams p{0.015, 0.02, 0.01, 0.01};
    p.density = disassemble_ ? CagingDensity::kHigh : CagingDensity::kMedium;
    const double r_grab = GripperCaging(d, sawyer_, SnapXToHand(handle, hand, kHandleHalfLength), start_, p);
    const double r_place = disassemble_ ? LiftReward(center) : AssemblyPlaceReward(center);
    if (Success(nullptr, d)) return 10.0;
    return (2.0 * r_grab + 6.0 * r_place) * r_quat;
  }

  // Assembly: ring centre within 2 cm of the peg axis and below the peg top. Disassemble: the handle above the
  // target height (15 cm over the ring's start).
  bool Success(const mjModel*, const mjData* d) const override {
    if (disassemble_) return SitePos(d, handle_site_).z() > target_.z();
    const Eigen::Vector3d e = target_ - SitePos(d, center_site_);
    return std::hypot(e.x(), e.y()) < 0.02 && e.z() > 0;
  }

 protected:
  std::string ObjectsXml() const override { return WrenchXml() + PegXml(); }

  void AddObjects(TaskInfo* info) const override {
    ObjectInfo wrench{"wrench", {"green wrench", "wrench", "nut"}, -1, {}, true};
    ObjectInfo peg{"peg", {"maroon peg", "small maroon peg", "peg"}, -1, {}, false};
    info->objects = {wrench, peg};
    RegionInfo region;
    region.name = "peg";
    region.labels = peg.labels;
    // The peg's cylinder (z 0..0.1): the ring centre lies inside once the wrench is down the peg. Nominal x, y;
    // the episode's are the peg body's (follows_object).
    region.center_w = Eigen::Vector3d(0, 0.8, kPegHalf);
    region.half_extent = Eigen::Vector3d(kPegRadius, kPegRadius, kPegHalf);
    region.object_index = 1;
    region.follows_object = true;
    region.support_z = 0.0;
    info->regions = {region};
  }

  void BindObjects(const mjModel* m, TaskInfo* info) override {
    wrench_body_ = RequireId(m, mjOBJ_BODY, "wrench");
    wrench_joint_ = RequireId(m, mjOBJ_JOINT, "wrench_joint");
    peg_body_ = RequireId(m, mjOBJ_BODY, "peg");
    handle_site_ = RequireId(m, mjOBJ_SITE, "wrench_handle_site");
    center_site_ = RequireId(m, mjOBJ_SITE, "wrench_center");
    info->objects[0].body_id = wrench_body_;
    info->objects[1].body_id = peg_body_;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] == wrench_body_) info->objects[0].geom_ids.push_back(g);
      if (m->geom_bodyid[g] == peg_body_) info->objects[1].geom_ids.push_back(g);
    }
  }

  // goal = (wrench xyz, peg top xyz) for Assembly; (wrench xyz, unused xyz) for Disassemble, whose peg stands under
  // the ring (3 cm above it) and whose target is 15 cm above the ring.
  Eigen::Vector3d PlaceObjects(const mjModel* m, mjData* d, const Eigen::VectorXd& goal) override {
    const Eigen::Vector3d obj = goal.head<3>();
    target_ = disassemble_ ? Eigen::Vector3d(obj + Eigen::Vector3d(0, 0, 0.15)) : Eigen::Vector3d(goal.tail<3>());
    const Eigen::Vector3d peg = disassemble_ ? Eigen::Vector3d(obj + Eigen::Vector3d(0, 0, 0.03))
                                             : Eigen::Vector3d(target_ - Eigen::Vector3d(0, 0, kPegHalf));
    const int mocap = m->body_mocapid[peg_body_];
    for (int k = 0; k < 3; ++k) d->mocap_pos[3 * mocap + k] = peg[k];
    SetFreeJoint(m, d, wrench_joint_, obj, Eigen::Vector4d(1, 0, 0, 1));
    return obj;
  }

 private:
  // Meta-World's _reward_pos (Assembly): lifted, then the ring over the peg with a log-shaped height funnel.
  double AssemblyPlaceReward(const Eigen::Vector3d& center) const {
    Eigen::Vector3d e = target_ - center;
    const double radius = std::hypot(e.x(), e.y());
    const bool success = radius < 0.02 && e.z() > 0;
    const double threshold = success ? 0.02 : 0.01;
    const double target_height = radius > threshold ? 0.02 * std::log(radius - threshold) + 0.2 : 0.0;
    e.z() = 3.0 * (target_height - center.z());
    const bool lifted = center.z() > 0.02 || radius < threshold;
    return 0.1 * (lifted ? 1.0 : 0.0) + 0.9 * Tolerance(e.norm(), 0.0, 0.02, 0.4);
  }
  // Disassemble: lifted, then the ring toward 10 cm above the target.
  double LiftReward(const Eigen::Vector3d& center) const {
    const double error = (target_ + Eigen::Vector3d(0, 0, 0.1) - center).norm();
    return 0.1 * (center.z() > 0.02 ? 1.0 : 0.0) + 0.9 * Tolerance(error, 0.0, 0.02, 0.2);
  }

  bool disassemble_;
  int wrench_body_ = -1, wrench_joint_ = -1, peg_body_ = -1, handle_site_ = -1, center_site_ = -1;
  Eigen::Vector3d target_ = Eigen::Vector3d::Zero();
};

GoalSpace AssemblyGoals() {
  GoalSpace g;
  g.lo.resize(6);
  g.hi.resize(6);
  g.lo << 0, 0.6, 0.02, -0.1, 0.75, 0.1;
  g.hi << 0, 0.6, 0.02, 0.1, 0.85, 0.1;
  g.accept = FarEnough;
  return g;
}

// Meta-World lists x low 0.1, high 0.0: the draw spans [0, 0.1] either way.
GoalSpace DisassembleGoals() {
  GoalSpace g;
  g.lo.resize(6);
  g.hi.resize(6);
  g.lo << 0.1, 0.6, 0.025, -0.1, 0.6, 0.1699;
  g.hi << 0.0, 0.75, 0.02501, 0.1, 0.75, 0.1701;
  g.accept = FarEnough;
  return g;
}

}  // namespace

std::unique_ptr<Task> MakeAssemblyTask(int goal) {
  MetaWorldSpec s;
  s.name = "MW-Assembly";
  s.description = "put the green wrench on the maroon peg.";
  s.plan = {{"green wrench", "grasp"}, {"maroon peg", "place"}};
  s.hand_init = Eigen::Vector3d(0, 0.6, 0.2);
  s.hand_low = Eigen::Vector3d(-0.5, 0.40, 0.05);
  s.hand_high = Eigen::Vector3d(0.5, 1.0, 0.5);
  s.goals = AssemblyGoals();
  s.goal = goal;
  return std::make_unique<WrenchTask>(std::move(s), false);
}

std::unique_ptr<Task> MakeDisassembleTask(int goal) {
  MetaWorldSpec s;
  s.name = "MW-Disassemble";
  s.description = "remove the green wrench from the peg.";
  s.plan = {{"green wrench", "grasp"}};
  s.hand_init = Eigen::Vector3d(0, 0.4, 0.2);
  s.hand_low = Eigen::Vector3d(-0.5, 0.40, 0.05);
  s.hand_high = Eigen::Vector3d(0.5, 1.0, 0.5);
  s.goals = DisassembleGoals();
  s.goal = goal;
  return std::make_unique<WrenchTask>(std::move(s), true);
}

}  // namespace envs::metaworld
