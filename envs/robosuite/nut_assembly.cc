// The NutAssembly family (RS: nut_assembly.py, pegs_arena.xml, square-nut.xml, round-nut.xml; envs/robosuite/README.md):
// nuts start on the left of the table and must be dropped over their pegs (square/gold nut on the square gold
// peg, round/silver nut on the round silver peg) and released. Variants: RS-NutSquare, RS-NutRound,
// RS-NutAssembly (robosuite_tasks.cc).
//
// Physics cost (envs/robosuite/README.md, "physics cost"): a nut's walls (bars, ring boxes, handle) do not touch
// the table. Against a flat support only a body's convex hull matters, so each nut carries invisible, massless
// "feet" that touch the table and nothing else: a sole (one box for the square ring; two boxes turned 45 degrees
// apart for the round ring, whose corners are the ring's outer corners) and two thin capsules along the handle's
// outer bottom and top edges. A nut lying flat then makes 6 (square) or 10 (round) table contacts instead of 20
// and 36, each made firmer by the number of wall contacts it stands in for. Walls still meet the robot, the pegs
// and the other nut with their own shape.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "envs/robosuite/robosuite_tasks.h"
#include "envs/robosuite/rs_common.h"

namespace envs::robosuite {
namespace {

using P = PegsGeometry;
using N = NutGeometry;
using M = StagedMultipliers;

// Collision classes (contype / conaffinity bits). The robot is contype 2 / conaffinity 1 (envs/core); the pegs,
// the floor and the nut walls keep MuJoCo's default 1 / 1, so they meet the robot and each other but not the
// table plane (8 / 2), which meets the robot (contype 2) and the nut feet (0 / 8).
constexpr const char* kTablePlaneAttrs = "contype=\"8\" conaffinity=\"2\"";
constexpr const char* kFootCollision = "contype=\"0\" conaffinity=\"8\"";
// Feet are in a geom group the renderer hides (like the support plane) and are not part of the nut's shape.
constexpr int kFootGroup = 4;
// Table contacts of a nut lying flat that one foot contact stands in for: 4 bars x 4 corners -> 4 sole corners;
// 8 ring boxes x 4 -> 2 soles x 4; the handle's 4 -> 2 capsule ends.
constexpr double kWallContactsPerSoleContact = 4;
constexpr double kWallContactsPerTipContact = 2;
constexpr double kTipRadius = 2e-4;  // m; the handle's outer corners are rounded off by 0.15 mm against the table

std::string ContactAttrs() {
  return fmt::format("friction=\"{:.6g} {:.6g} {:.6g}\" solref=\"{:.6g} {:.6g}\"", N::kFriction[0], N::kFriction[1],
                     N::kFriction[2], N::kSolref[0], N::kSolref[1]);
}

// Contact parameters of a foot that stands in for `share` wall contacts of a nut lying flat, so that the nut is
// held as firmly as the wall contacts held it. A resting soft contact yields under load in proportion to
// (1 - d) / d, d being its impedance (solimp), so d is raised until that is `share` times smaller; solref then
// keeps the reference damping 2 / (dmax tc) and stiffness d / (dmax tc zeta)^2 (at full depth) of the wall
// contacts. Friction: the elementwise max of nut and table, what MuJoCo gave the wall contacts; priority 1 makes
// the foot's parameters the contact's.
// The other attributes make a foot an invisible, massless geom that meets the table only.
std::string FootAttrs(double share) {
  mjtNum default_solref[mjNREF], solimp[mjNIMP];
  mj_defaultSolRefImp(default_solref, solimp);  // the walls' and the table's solimp (the walls' solref: N::kSolref)
  const auto firmer = [share](double d) { return 1 / (1 + (1 - d) / d / share); };
  const double dmax = solimp[1], dmax_foot = firmer(dmax);
  const double tc = N::kSolref[0] * dmax / dmax_foot, zeta = N::kSolref[1] * std::sqrt(dmax_foot / dmax);
  return fmt::format(
      "friction=\"{:.6g} {:.6g} {:.6g}\" solref=\"{:.6g} {:.6g}\" solimp=\"{:.6g} {:.6g} {:.6g} {:.6g} {:.6g}\" "
      "priority=\"1\" density=\"0\" {} group=\"{}\" rgba=\"0 0 0 0\"",
      std::max(N::kFriction[0], kSupportFriction[0]), std::max(N::kFriction[1], kSupportFriction[1]),
      std::max(N::kFriction[2], kSupportFriction[2]), tc, zeta, firmer(solimp[0]), dmax_foot, solimp[2], solimp[3],
      solimp[4], kFootCollision, kFootGroup);
}

// One nut kind: its name, its peg, its reset range and look.
struct NutKind {
  const char* name;        // MJCF body name
  const char* peg;         // MJCF body name of its peg
  double peg_x, peg_y;     // peg position, m
  double y_lo, y_hi;       // reset y range, m
  const char* rgba;
  std::vector<std::string> labels;
  std::vector<std::string> peg_labels;
};
const NutKind& SquareNut() {
  static const NutKind kind{"square_nut", "gold_peg", P::kSquarePegX, P::kSquarePegY, P::kSquareNutYLo,
                            P::kSquareNutYHi, "0.85 0.65 0.15 1", {"gold nut", "square nut", "gold square nut"},
                            {"gold peg", "square peg"}};
  return kind;
}
const NutKind& RoundNut() {
  static const NutKind kind{"round_nut", "silver_peg", P::kRoundPegX, P::kRoundPegY, P::kRoundNutYLo,
                            P::kRoundNutYHi, "0.75 0.75 0.8 1", {"silver nut", "round nut", "silver round nut"},
                            {"silver peg", "round peg"}};
  return kind;
}

std::string PegsXml() {
  std::string xml = fmt::format("<body name=\"gold_peg\" pos=\"{}\">\n", Vec3(P::kSquarePegX, P::kSquarePegY, P::kPegZ));
  xml += BoxGeom("gold_peg_geom", {0, 0, 0}, {P::kSquarePegHalf, P::kSquarePegHalf, P::kPegHalfZ},
                 "rgba=\"0.85 0.65 0.15 1\"");
  xml += "</body>\n";
  xml += fmt::format("<body name=\"silver_peg\" pos=\"{}\">\n", Vec3(P::kRoundPegX, P::kRoundPegY, P::kPegZ));
  xml += fmt::format("<geom name=\"silver_peg_geom\" type=\"cylinder\" size=\"{:.6g} {:.6g}\" rgba=\"0.75 0.75 0.8 1\"/>\n",
                     P::kRoundPegRadius, P::kPegHalfZ);
  return xml + "</body>\n";
}

// The sole boxes of a nut (see the file comment): yaw about the nut's z axis (rad) and half sizes (m).
struct Sole {
  double yaw;
  Eigen::Vector3d half;
};
std::vector<Sole> Soles(bool square) {
  if (square) return {{0.0, {N::kSquareBarA[1], N::kSquareBarA[1], N::kBarHalfZ}}};  // the ring's outer square
  // The ring's hull is an octagon whose faces are the boxes' outer faces (apothem ring radius + half depth) and
  // whose corners are the pairs of adjacent box corners (each pair 0.5 mm apart, so the octagon's corners are
  // within 0.2 mm of them). Two squares turned +-22.5 degrees have the octagon's 8 corners as their own.
  const double corner_radius = (N::kRingRadius + N::kRingBox[0]) / std::cos(M_PI / 8);
  const Eigen::Vector3d half(corner_radius / std::sqrt(2.0), corner_radius / std::sqrt(2.0), N::kBarHalfZ);
  return {{-M_PI / 8, half}, {M_PI / 8, half}};
}

// The feet of a nut whose handle box is centred at x = handle_x (see the file comment).
std::string FeetXml(bool square, double handle_x) {
  std::string xml;
  const std::string sole_attrs = FootAttrs(kWallContactsPerSoleContact);
  for (const Sole& sole : Soles(square)) {
    const Eigen::Quaterniond q = YawQuat(sole.yaw);
    xml += fmt::format("<geom type=\"box\" size=\"{}\" quat=\"{:.9g} 0 0 {:.9g}\" {}/>\n",
                       Vec3(sole.half.x(), sole.half.y(), sole.half.z()), q.w(), q.z(), sole_attrs);
  }
  // Capsules inside the handle's outer bottom and top edges, touching its end and bottom / top faces.
  const double x = handle_x + N::kHandleHalf[0] - kTipRadius, y = N::kHandleHalf[1] - kTipRadius;
  const std::string tip_attrs = FootAttrs(kWallContactsPerTipContact);
  for (int side : {-1, 1}) {
    const double z = side * (N::kHandleHalf[2] - kTipRadius);
    xml += fmt::format("<geom type=\"capsule\" fromto=\"{} {}\" size=\"{:.6g}\" {}/>\n", Vec3(x, -y, z), Vec3(x, y, z),
                       kTipRadius, tip_attrs);
  }
  return xml;
}

std::string NutXml(const NutKind& kind, bool square) {
  const std::string attrs = fmt::format("density=\"{}\" {} rgba=\"{}\"", N::kDensity, ContactAttrs(), kind.rgba);
  std::string xml = fmt::format("<body name=\"{0}\" pos=\"{1}\">\n<freejoint name=\"{0}_joint\"/>\n", kind.name,
                                Vec3(-0.11, kind.y_lo, P::kNutInitZ));
  if (square) {
    for (int s : {-1, 1}) {
      xml += BoxGeom("", {s * N::kSquareSide, 0, 0}, {N::kSquareBarA[0], N::kSquareBarA[1], N::kSquareBarA[2]}, attrs);
      xml += BoxGeom("", {0, s * N::kSquareSide, 0}, {N::kSquareBarB[0], N::kSquareBarB[1], N::kSquareBarB[2]}, attrs);
    }
  } else {
    for (int k = 0; k < 8; ++k) {
      const double a = k * M_PI / 4;
      const Eigen::Quaterniond q = YawQuat(a);
      xml += fmt::format("<geom type=\"box\" pos=\"{}\" size=\"{}\" quat=\"{:.9g} 0 0 {:.9g}\" {}/>\n",
                         Vec3(N::kRingRadius * std::cos(a), N::kRingRadius * std::sin(a), 0),
                         Vec3(N::kRingBox[0], N::kRingBox[1], N::kRingBox[2]), q.w(), q.z(), attrs);
    }
  }
  const double handle_x = square ? N::kSquareHandleX : N::kRoundHandleX;
  xml += BoxGeom(std::string(kind.name) + "_handle", {handle_x, 0, 0}, {N::kHandleHalf[0], N::kHandleHalf[1], N::kHandleHalf[2]},
                 attrs);
  xml += FeetXml(square, handle_x);
  xml += fmt::format("<site name=\"{}_handle_site\" pos=\"{:.6g} 0 0\" size=\"0.005\" rgba=\"0 1 0 0\"/>\n", kind.name,
                     handle_x);
  return xml + "</body>\n";
}

// The geoms that make up a nut's shape (its feet left out): what grasp tests, segmentation and planners see.
std::vector<int> ShapeGeoms(const mjModel* model, int body) {
  std::vector<int> geoms = GeomsOfSubtree(model, body);
  std::erase_if(geoms, [model](int g) { return model->geom_group[g] == kFootGroup; });
  return geoms;
}

class NutAssemblyTask final : public Task {
 public:
  explicit NutAssemblyTask(NutAssemblySpec spec) : spec_(std::move(spec)) {
    if (!spec_.square && !spec_.round) throw std::logic_error(spec_.name + ": a NutAssembly task needs a nut");
    if (spec_.square) kinds_.push_back({&SquareNut(), true});
    if (spec_.round) kinds_.push_back({&RoundNut(), false});
  }

  TaskInfo Info() const override {
    TaskInfo info;
    info.name = spec_.name;
    info.suite = "robosuite";
    info.description = spec_.description;
    info.horizon = spec_.horizon;
    info.action_dim = 7;
    info.plan = spec_.plan;
    for (const Kind& k : kinds_) info.objects.push_back(NamedObject(k.kind->name, k.kind->labels, true));
    for (const NutKind* peg : {&SquareNut(), &RoundNut()}) {
      info.objects.push_back(NamedObject(peg->peg, peg->peg_labels, false));
      RegionInfo region{peg->peg, peg->peg_labels};
      region.center_w = {peg->peg_x, peg->peg_y, P::kPegZ};
      region.half_extent = {P::kOnPegXY, P::kOnPegXY, P::kPegHalfZ};
      region.support_z = P::kTableTopZ;   // a nut off the peg rests on the table
      region.inside_below_z = P::kOnPegZ;  // robosuite's on-peg height test
      region.object_index = static_cast<int>(info.objects.size()) - 1;
      info.regions.push_back(region);
    }
    return info;
  }

  std::string SceneXml() const override {
    std::string xml = FloorXml() + TableXml("table", 0, 0, P::kTableTopZ, P::kTableSize, P::kTableSize,
                                           P::kTableThickness, true, kTablePlaneAttrs);
    xml += PegsXml();
    for (const Kind& k : kinds_) xml += NutXml(*k.kind, k.square);
    return xml;
  }

  void Bind(const mjModel* model, TaskInfo* info) override {
    robot_ = FindRobotHandles(model);
    nuts_.clear();
    for (size_t i = 0; i < kinds_.size(); ++i) {
      const NutKind& kind = *kinds_[i].kind;
      BoundNut nut;
      nut.body = RequireId(model, mjOBJ_BODY, kind.name, spec_.name);
      nut.joint = RequireId(model, mjOBJ_JOINT, std::string(kind.name) + "_joint", spec_.name);
      nut.handle_site = RequireId(model, mjOBJ_SITE, std::string(kind.name) + "_handle_site", spec_.name);
      nut.geoms = ShapeGeoms(model, nut.body);
      nut.peg_xy = {kind.peg_x, kind.peg_y};
      info->objects[i].body_id = nut.body;
      info->objects[i].geom_ids = nut.geoms;
      nuts_.push_back(nut);
    }
    for (size_t j = 0; j < 2; ++j) {
      ObjectInfo& peg = info->objects[kinds_.size() + j];
      peg.body_id = RequireId(model, mjOBJ_BODY, peg.name, spec_.name);
      peg.geom_ids = GeomsOfSubtree(model, peg.body_id);
    }
  }

  // Both nuts are always drawn (square first, as robosuite's sequential sampler does); absent ones are skipped.
  void InitializeEpisode(const mjModel* model, mjData* data, Rng* rng) override {
    for (const NutKind* kind : {&SquareNut(), &RoundNut()}) {
      const double x = Uniform(rng, P::kNutXLo, P::kNutXHi);
      const double y = Uniform(rng, kind->y_lo, kind->y_hi);
      const double yaw = Uniform(rng, 0, 2 * M_PI);
      for (size_t i = 0; i < kinds_.size(); ++i)
        if (kinds_[i].kind == kind) SetFreeJointPose(model, data, nuts_[i].joint, {x, y, P::kNutInitZ}, yaw);
    }
  }

  // robosuite: nuts on pegs + the best staged term over active nuts, x reward_scale (/2 with both nuts).
  double Reward(const mjModel* model, const mjData* data) const override {
    const std::vector<bool> on = OnPegs(data);
    std::vector<const BoundNut*> active;
    for (size_t i = 0; i < nuts_.size(); ++i)
      if (!on[i]) active.push_back(&nuts_[i]);
    const double raw = std::count(on.begin(), on.end(), true) + BestStagedTerm(data, active);
    return raw * spec_.reward_scale / (nuts_.size() == 2 ? 2.0 : 1.0);
  }

  bool Success(const mjModel* model, const mjData* data) const override {
    const std::vector<bool> on = OnPegs(data);
    return std::all_of(on.begin(), on.end(), [](bool b) { return b; });
  }

 private:
  struct Kind {
    const NutKind* kind;
    bool square;
  };
  struct BoundNut {
    int body = -1;
    int joint = -1;
    int handle_site = -1;
    std::vector<int> geoms;
    Eigen::Vector2d peg_xy = Eigen::Vector2d::Zero();
  };

  // objects_on_pegs: the nut origin within 3 cm of its peg in x and y, below table + 5 cm, gripper away.
  std::vector<bool> OnPegs(const mjData* data) const {
    const Eigen::Vector3d grip = GripPos(data, robot_);
    std::vector<bool> on;
    for (const BoundNut& n : nuts_) {
      const Eigen::Vector3d p = BodyPos(data, n.body);
      const bool over = std::abs(p.x() - n.peg_xy.x()) < P::kOnPegXY && std::abs(p.y() - n.peg_xy.y()) < P::kOnPegXY &&
                        p.z() < P::kOnPegZ;
      on.push_back(over && GripperAway(grip, p));
    }
    return on;
  }

  double BestStagedTerm(const mjData* data, const std::vector<const BoundNut*>& active) const {
    if (active.empty()) return 0.0;
    const Eigen::Vector3d grip = GripPos(data, robot_);
    double min_dist = std::numeric_limits<double>::infinity();
    double min_z_gap = std::numeric_limits<double>::infinity();
    std::vector<int> active_geoms;
    for (const BoundNut* n : active) {
      min_dist = std::min(min_dist, (grip - SitePos(data, n->handle_site)).norm());
      min_z_gap = std::min(min_z_gap, std::max(0.0, P::kLiftTargetZ - BodyPos(data, n->body).z()));
      active_geoms.insert(active_geoms.end(), n->geoms.begin(), n->geoms.end());
    }
    const double r_reach = M::kReach * Closeness(min_dist);
    const bool grasping = CheckGrasp(data, robot_, active_geoms);
    const double r_grasp = grasping ? M::kGrasp : 0.0;
    const double r_lift = grasping ? M::kGrasp + (M::kLift - M::kGrasp) * Closeness(min_z_gap, 15.0) : 0.0;
    double r_hover = 0.0;
    for (const BoundNut* n : active) {
      const Eigen::Vector3d p = BodyPos(data, n->body);
      const double d = std::hypot(p.x() - n->peg_xy.x(), p.y() - n->peg_xy.y());
      r_hover = std::max(r_hover, r_lift + (M::kHover - M::kLift) * Closeness(d));
    }
    return std::max({r_reach, r_grasp, r_lift, r_hover});
  }

  NutAssemblySpec spec_;
  std::vector<Kind> kinds_;  // present nuts, square first
  RobotHandles robot_;
  std::vector<BoundNut> nuts_;  // indexed like kinds_
};

}  // namespace

std::unique_ptr<Task> MakeNutAssemblyTask(const NutAssemblySpec& spec) {
  return std::make_unique<NutAssemblyTask>(spec);
}

}  // namespace envs::robosuite
