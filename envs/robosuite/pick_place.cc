// The PickPlace family (RS: pick_place.py, bins_arena.xml): objects start in the source bin and
// must end in their compartment of the target bin, released (gripper away). One class; the variants
// (RS-Can, RS-Milk, RS-Cereal, RS-Bread, RS-CanBread, RS-CerealMilk) are rows of robosuite_tasks.cc.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "envs/robosuite/robosuite_tasks.h"
#include "envs/robosuite/rs_common.h"

namespace envs::robosuite {
namespace {

using B = BinsGeometry;
using M = StagedMultipliers;

constexpr int kMaxPlacementTries = 5000;  // robosuite's UniformRandomSampler
constexpr const PickObjectSpec* kAllObjects[4] = {&kMilk, &kBread, &kCereal, &kCan};  // robosuite's order

std::string BinLegsXml() {
  std::string xml;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      xml += fmt::format(
          "<geom type=\"cylinder\" pos=\"{}\" size=\"0.02 {:.6g}\" contype=\"0\" conaffinity=\"0\" "
          "rgba=\"0.3 0.3 0.3 1\"/>\n",
          Vec3(sx * 0.17, sy * 0.22, -(B::kBinZ - B::kFloorHalfZ) / 2 - B::kFloorHalfZ), (B::kBinZ - B::kFloorHalfZ) / 2);
  return xml;
}

std::string BinWallsXml(const std::string& rgba) {
  const std::string attrs = fmt::format("friction=\"1 0.005 0.0001\" rgba=\"{}\"", rgba);
  std::string xml;
  for (int s : {-1, 1}) {
    xml += BoxGeom("", {0, s * B::kFloorHalfY, B::kWallHalfZ}, {B::kFloorHalfX + B::kWallHalfT, B::kWallHalfT, B::kWallHalfZ}, attrs);
    xml += BoxGeom("", {s * B::kFloorHalfX, 0, B::kWallHalfZ}, {B::kWallHalfT, B::kFloorHalfY, B::kWallHalfZ}, attrs);
  }
  return xml;
}

// Source bin: one floor box and four walls.
std::string SourceBinXml() {
  const std::string rgba = "0.8 0.65 0.45 1";
  std::string xml = fmt::format("<body name=\"bin1\" pos=\"{}\">\n", Vec3(B::kBin1X, B::kBin1Y, B::kBinZ));
  xml += BoxGeom("bin1_floor", {0, 0, 0}, {B::kFloorHalfX, B::kFloorHalfY, B::kFloorHalfZ},
                 fmt::format("rgba=\"{}\" {}", rgba, kVisualOnly));
  return xml + BinWallsXml(rgba) + BinLegsXml() + "</body>\n";
}

// Target bin: the floor split into one body + box per compartment (same surface; each compartment is its own
// object with its own pose for segmentation and grounding), four walls and two dividers.
std::string TargetBinXml() {
  const std::string rgba = "0.45 0.3 0.2 1";
  const std::string attrs = fmt::format("friction=\"1 0.005 0.0001\" rgba=\"{}\"", rgba);
  std::string xml = fmt::format("<body name=\"bin2\" pos=\"{}\">\n", Vec3(B::kBin2X, B::kBin2Y, B::kBinZ));
  for (int id = 0; id < 4; ++id) {
    const double cx = B::kCompX[id] + B::kHoverHalfX - B::kBin2X;
    const double cy = B::kCompY[id] + B::kHoverHalfY - B::kBin2Y;
    xml += fmt::format("<body name=\"compartment{}\" pos=\"{}\">\n", id,
                       Vec3(std::copysign(B::kFloorHalfX / 2, cx), std::copysign(B::kFloorHalfY / 2, cy), 0));
    xml += BoxGeom(fmt::format("compartment{}_floor", id), {0, 0, 0}, {B::kFloorHalfX / 2, B::kFloorHalfY / 2, B::kFloorHalfZ},
                   fmt::format("rgba=\"{}\" {}", rgba, kVisualOnly));
    xml += "</body>\n";
  }
  xml += BoxGeom("", {0, 0, B::kWallHalfZ}, {B::kFloorHalfX, B::kWallHalfT, B::kWallHalfZ}, attrs);
  xml += BoxGeom("", {0, 0, B::kWallHalfZ}, {B::kWallHalfT, B::kFloorHalfY, B::kWallHalfZ}, attrs);
  return xml + BinWallsXml(rgba) + BinLegsXml() + "</body>\n";
}

std::string ObjectRgba(const PickObjectSpec& spec) {
  if (spec.name == std::string("milk")) return "0.95 0.95 0.95 1";
  if (spec.name == std::string("bread")) return "0.85 0.6 0.3 1";
  if (spec.name == std::string("cereal")) return "0.9 0.75 0.1 1";
  return "0.7 0.1 0.1 1";
}

std::vector<std::string> ObjectLabels(const PickObjectSpec& spec) {
  if (spec.name == std::string("milk")) return {"milk", "milk carton"};
  if (spec.name == std::string("bread")) return {"bread slice", "bread"};
  if (spec.name == std::string("cereal")) return {"cereal", "cereal box"};
  return {"can", "soda can"};
}

// Resting origin height: robosuite's 0.80 - bottom_site_z, raised where the primitive would start inside
// the bin floor (the milk: 7 mm; envs/robosuite/README.md, "Where we chose").
double InitZ(const PickObjectSpec& spec) {
  return std::max(B::kBinZ - spec.bottom_z, B::kFloorTopZ + spec.half[2] + 0.001);
}

std::string ObjectXml(const PickObjectSpec& spec) {
  std::string xml = fmt::format("<body name=\"{0}\" pos=\"{1}\">\n<joint name=\"{0}_joint\" type=\"free\" damping=\"{2}\"/>\n",
                                spec.name, Vec3(B::kBin1X, B::kBin1Y, InitZ(spec)), PickObjectContact::kJointDamping);
  const std::string attrs = fmt::format("density=\"{}\" {} rgba=\"{}\"", spec.density, PickObjectContact::kAttrs,
                                        ObjectRgba(spec));
  if (spec.cylinder)
    xml += fmt::format("<geom name=\"{}_geom\" type=\"cylinder\" size=\"{:.6g} {:.6g}\" {}/>\n", spec.name,
                       spec.half[0], spec.half[2], attrs);
  else
    xml += BoxGeom(spec.name + std::string("_geom"), {0, 0, 0}, {spec.half[0], spec.half[1], spec.half[2]}, attrs);
  return xml + "</body>\n";
}

class PickPlaceTask final : public Task {
 public:
  explicit PickPlaceTask(PickPlaceSpec spec) : spec_(std::move(spec)) {
    if (spec_.targets.empty()) throw std::logic_error(spec_.name + ": a PickPlace task needs at least one object");
  }

  TaskInfo Info() const override {
    TaskInfo info;
    info.name = spec_.name;
    info.suite = "robosuite";
    info.description = spec_.description;
    info.horizon = spec_.horizon;
    info.action_dim = 7;
    info.plan = spec_.plan;
    for (const PickTarget& t : spec_.targets) info.objects.push_back(NamedObject(t.object->name, ObjectLabels(*t.object), true));
    for (int id = 0; id < 4; ++id) {
      const std::string name = fmt::format("compartment{}", id);
      std::string compact = spec_.bin_labels[id];
      compact.erase(std::remove(compact.begin(), compact.end(), ' '), compact.end());
      const std::vector<std::string> labels = {spec_.bin_labels[id], compact};
      info.objects.push_back(NamedObject(name, labels, false));
      RegionInfo region = NamedRegion(name, labels);
      region.center_w = CompartmentCenter(id);
      region.half_extent = {B::kHoverHalfX, B::kHoverHalfY, (B::kInBinZHi - B::kInBinZLo) / 2};
      region.support_z = B::kFloorTopZ;
      region.object_index = static_cast<int>(info.objects.size()) - 1;
      info.regions.push_back(region);
    }
    return info;
  }

  std::string SceneXml() const override {
    // Both bin floors are at the same height: one support plane carries the objects (rs_common.h says why).
    std::string xml = FloorXml() + SupportPlaneXml("bins_support", B::kFloorTopZ) + SourceBinXml() + TargetBinXml();
    for (const PickTarget& t : spec_.targets) xml += ObjectXml(*t.object);
    return xml;
  }

  RobotPlacement Placement() const override {
    RobotPlacement placement;
    placement.base_pos_w = {-0.5, -0.1, 0.912};  // robosuite's bins arena
    return placement;
  }

  void Bind(const mjModel* model, TaskInfo* info) override {
    robot_ = FindRobotHandles(model);
    objects_.clear();
    for (size_t i = 0; i < spec_.targets.size(); ++i) {
      const std::string name = spec_.targets[i].object->name;
      BoundObject bound;
      bound.body = RequireId(model, mjOBJ_BODY, name, spec_.name);
      bound.joint = RequireId(model, mjOBJ_JOINT, name + "_joint", spec_.name);
      bound.geoms = GeomsOfSubtree(model, bound.body);
      bound.bin = spec_.targets[i].success_bin;
      info->objects[i].body_id = bound.body;
      info->objects[i].geom_ids = bound.geoms;
      objects_.push_back(bound);
    }
    for (int id = 0; id < 4; ++id) {
      ObjectInfo& compartment = info->objects[spec_.targets.size() + id];
      compartment.body_id = RequireId(model, mjOBJ_BODY, fmt::format("compartment{}", id), spec_.name);
      compartment.geom_ids = GeomsOfSubtree(model, compartment.body_id);
    }
  }

  void InitializeEpisode(const mjModel* model, mjData* data, Rng* rng) override {
    std::vector<const PickObjectSpec*> sampled;
    if (spec_.sample_all_four) sampled.assign(std::begin(kAllObjects), std::end(kAllObjects));
    else for (const PickTarget& t : spec_.targets) sampled.push_back(t.object);
    std::vector<Eigen::Vector3d> placed;  // x, y, clearance radius
    for (const PickObjectSpec* spec : sampled) {
      const Eigen::Vector3d xyr = SamplePlacement(*spec, placed, rng);
      placed.push_back(xyr);
      const double yaw = Uniform(rng, 0, 2 * M_PI);
      for (size_t i = 0; i < spec_.targets.size(); ++i)
        if (spec_.targets[i].object == spec)
          SetFreeJointPose(model, data, objects_[i].joint, {xyr.x(), xyr.y(), InitZ(*spec)}, yaw);
    }
  }

  // robosuite: sum of placed objects + the best staged term over active objects, x reward_scale
  // (/4 in multi-object mode, which PSL's reward_scale 4 cancels).
  double Reward(const mjModel* model, const mjData* data) const override {
    const std::vector<bool> placed = InBins(data);
    std::vector<const BoundObject*> active;
    for (size_t i = 0; i < objects_.size(); ++i)
      if (!placed[i]) active.push_back(&objects_[i]);
    const double raw = std::count(placed.begin(), placed.end(), true) + BestStagedTerm(data, active);
    return raw * spec_.reward_scale / (spec_.sample_all_four ? 1.0 : 4.0);
  }

  bool Success(const mjModel* model, const mjData* data) const override {
    const std::vector<bool> placed = InBins(data);
    return std::all_of(placed.begin(), placed.end(), [](bool b) { return b; });
  }

 private:
  struct BoundObject {
    int body = -1;
    int joint = -1;
    std::vector<int> geoms;
    int bin = -1;  // success compartment id
  };

  static Eigen::Vector3d CompartmentCenter(int id) {
    return {B::kCompX[id] + B::kHoverHalfX, B::kCompY[id] + B::kHoverHalfY, (B::kInBinZLo + B::kInBinZHi) / 2};
  }

  // robosuite's not_in_bin, negated: the body origin lies inside the compartment's box.
  static bool InsideCompartment(const Eigen::Vector3d& p, int id) {
    return p.x() > B::kCompX[id] && p.x() < B::kCompX[id] + B::kCompSizeX && p.y() > B::kCompY[id] &&
           p.y() < B::kCompY[id] + B::kCompSizeY && p.z() > B::kInBinZLo && p.z() < B::kInBinZHi;
  }

  // objects_in_bins: inside the success compartment and the gripper away from the object.
  std::vector<bool> InBins(const mjData* data) const {
    const Eigen::Vector3d grip = GripPos(data, robot_);
    std::vector<bool> placed;
    for (const BoundObject& o : objects_) {
      const Eigen::Vector3d p = BodyPos(data, o.body);
      placed.push_back(InsideCompartment(p, o.bin) && GripperAway(grip, p));
    }
    return placed;
  }

  double BestStagedTerm(const mjData* data, const std::vector<const BoundObject*>& active) const {
    if (active.empty()) return 0.0;
    const Eigen::Vector3d grip = GripPos(data, robot_);
    double min_dist = std::numeric_limits<double>::infinity();
    double min_z_gap = std::numeric_limits<double>::infinity();
    std::vector<int> active_geoms;
    for (const BoundObject* o : active) {
      const Eigen::Vector3d p = BodyPos(data, o->body);
      min_dist = std::min(min_dist, (grip - p).norm());
      min_z_gap = std::min(min_z_gap, std::max(0.0, B::kLiftTargetZ - p.z()));
      active_geoms.insert(active_geoms.end(), o->geoms.begin(), o->geoms.end());
    }
    const double r_reach = M::kReach * Closeness(min_dist);
    const bool grasping = CheckGrasp(data, robot_, active_geoms);
    const double r_grasp = grasping ? M::kGrasp : 0.0;
    const double r_lift = grasping ? M::kGrasp + (M::kLift - M::kGrasp) * Closeness(min_z_gap, 15.0) : 0.0;
    double r_hover = 0.0;
    // The hover target is the success compartment (the RS fork's swapped two-object bins are not followed).
    for (const BoundObject* o : active) {
      const Eigen::Vector3d p = BodyPos(data, o->body);
      const Eigen::Vector3d c = CompartmentCenter(o->bin);
      const double d = std::hypot(p.x() - c.x(), p.y() - c.y());
      const bool above = std::abs(p.x() - c.x()) < B::kHoverHalfX && std::abs(p.y() - c.y()) < B::kHoverHalfY;
      const double base = above ? M::kLift : r_lift;
      r_hover = std::max(r_hover, base + (M::kHover - M::kLift) * Closeness(d));
    }
    return std::max({r_reach, r_grasp, r_lift, r_hover});
  }

  // robosuite's UniformRandomSampler in bin 1: uniform xy (ranges shrunk by robosuite's horizontal radius)
  // until no two objects overlap. The overlap test uses the footprint's circumscribed radius where that is
  // larger (the cereal box: 0.052 vs 0.04), because overlapping primitives would start interpenetrating.
  static Eigen::Vector3d SamplePlacement(const PickObjectSpec& spec, const std::vector<Eigen::Vector3d>& placed, Rng* rng) {
    const double footprint = spec.cylinder ? spec.half[0] : std::hypot(spec.half[0], spec.half[1]);
    const double clearance = std::max(spec.radius, footprint);
    for (int attempt = 0; attempt < kMaxPlacementTries; ++attempt) {
      const double x = B::kBin1X + Uniform(rng, -B::kPlaceHalfX + spec.radius, B::kPlaceHalfX - spec.radius);
      const double y = B::kBin1Y + Uniform(rng, -B::kPlaceHalfY + spec.radius, B::kPlaceHalfY - spec.radius);
      const bool free = std::none_of(placed.begin(), placed.end(), [&](const Eigen::Vector3d& other) {
        return std::hypot(x - other.x(), y - other.y()) <= clearance + other.z();
      });
      if (free) return {x, y, clearance};
    }
    throw std::runtime_error(fmt::format("{}: no non-overlapping placement for '{}' after {} tries", "PickPlace",
                                         spec.name, kMaxPlacementTries));
  }

  PickPlaceSpec spec_;
  RobotHandles robot_;
  std::vector<BoundObject> objects_;  // indexed like spec_.targets
};

}  // namespace

std::unique_ptr<Task> MakePickPlaceTask(const PickPlaceSpec& spec) { return std::make_unique<PickPlaceTask>(spec); }

}  // namespace envs::robosuite
