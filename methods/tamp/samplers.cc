#include "methods/tamp/samplers.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "envs/core/mujoco_util.h"
#include "methods/manipulation/grasp_spec.h"
#include "methods/manipulation/pose_control.h"

namespace methods::tamp {
namespace {

using manipulation::AxisYaw;
using manipulation::GraspSpec;
using manipulation::GraspSpecFor;
using manipulation::RotZ;
using manipulation::WrapAngle;

constexpr double kWallMargin = 0.015;      // placements keep object and fingers this far inside compartment walls, m
constexpr double kFingerThickness = 0.025; // a finger's reach beyond the grasped width along the closing axis, m
constexpr double kFingerHalfWidth = 0.012; // a finger's half width across the closing axis, m
constexpr double kMaxWristTurn = -1.8;     // hand turns about world z from the reset orientation stay inside
constexpr double kMaxWristTurnUp = 3.2;    //   [kMaxWristTurn, kMaxWristTurnUp] (joint 7's range; scripted README)
constexpr size_t kGraspYaws = 3;           // grasp yaws per height (the smallest hand turns)
constexpr double kGraspRaiseM = 0.005;     // grasp height samples: the spec's, then +5 mm, +10 mm
// A robot that holds its orientation (the Sawyer) cannot turn its claws away from a wall: its grasps also slide
// along the closing axis (the open pads are 8.8 cm apart, MW's cube 4 cm wide) and across it (the pads are 3 cm
// wide), m: (along, across) pairs, the likeliest first.
constexpr double kGraspShiftsM[][2] = {{0, 0}, {0.01, 0}, {-0.01, 0}, {0, 0.01}, {0, -0.01}, {0.02, 0}, {-0.02, 0}};
constexpr double kCentreJitterM = 0.01;    // Meta-World bins: later placement samples within 1 cm of the centre

// Half the object's width between the fingers of grasp g: the extent, along the closing axis, of the object's
// geoms that the fingers' plane (the vertical plane through the grip site along the closing axis) cuts.
double HalfWidthAtGrasp(const TampScene& scene, const Qpos& qpos, int object, const Grasp& g) {
  scene.Load(qpos);
  const mjModel* m = scene.env().model();
  const mjData* world = scene.world();
  const Eigen::Vector3d c = g.hand_rot * scene.closing_local();
  const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(c).normalized();
  double half = 0;
  for (int geom : scene.task().objects.at(object).geom_ids) {
    Eigen::Matrix3d R;
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) R(r, k) = world->geom_xmat[9 * geom + 3 * r + k];
    const Eigen::Vector3d center = Eigen::Map<const Eigen::Vector3d>(world->geom_xpos + 3 * geom) - g.hand_pos;
    const double* size = m->geom_size + 3 * geom;
    Eigen::Vector3d half_ext(size[0], size[1], size[2]);
    if (m->geom_type[geom] == mjGEOM_CYLINDER || m->geom_type[geom] == mjGEOM_CAPSULE) half_ext = {size[0], size[0], size[1]};
    if (m->geom_type[geom] == mjGEOM_SPHERE) half_ext = {size[0], size[0], size[0]};
    auto extent = [&](const Eigen::Vector3d& axis) { return (R.transpose() * axis).cwiseAbs().dot(half_ext); };
    if (std::abs(center.dot(across)) > extent(across)) continue;  // the fingers' plane misses this geom
    half = std::max(half, std::abs(center.dot(c)) + extent(c));
  }
  return half;
}

// Hand turns about world z (from the reset orientation) that put the closing axis across the object's grasp
// faces, inside the wrist's range, the kGraspYaws smallest. A robot that holds its orientation (the Sawyer's
// mocap_xyz) grasps at the reset orientation only.
std::vector<double> GraspTurns(const TampScene& scene, const GraspSpec& spec, const Eigen::Quaterniond& obj_q) {
  if (scene.fixed_orientation()) return {0.0};
  std::vector<double> turns;
  if (spec.symmetry == 0) {  // round: any yaw; try the reset yaw, then eighth turns
    for (int k = -4; k <= 4; ++k) turns.push_back(k * M_PI / 4);
  } else {
    const double period = spec.symmetry == 1 ? M_PI : M_PI / 2;
    const double a0 = WrapAngle(AxisYaw(obj_q, spec.symmetry == 1 ? 1 : 0) - scene.ResetClosingYaw(), period);
    for (int k = -4; k <= 4; ++k) turns.push_back(a0 + k * period);
  }
  turns.erase(std::remove_if(turns.begin(), turns.end(),
                             [](double a) { return a < kMaxWristTurn || a > kMaxWristTurnUp; }),
              turns.end());
  std::stable_sort(turns.begin(), turns.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
  if (turns.size() > kGraspYaws) turns.resize(kGraspYaws);
  return turns;
}

// Object yaw changes to try for a placement: none for bins; on a peg (the hand at the handle, 5-6 cm off the
// ring's centre; none for a robot that holds its orientation) the turns that keep the wrist in range, the hand nearest the robot base first (the pegs are far
// away); the square nut only by turns that square it with the peg. Empty when no turn keeps the wrist in range.
std::vector<double> PlacementTurns(const TampScene& scene, const GraspSpec& spec, const Grasp& grasp,
                                   const envs::RegionInfo& r) {
  if (IsCompartment(r.name) || scene.fixed_orientation()) return {0.0};
  const Eigen::Vector3d closing = grasp.hand_rot * scene.closing_local();
  const double hand_turn0 = std::atan2(closing.y(), closing.x()) - scene.ResetClosingYaw();
  std::vector<double> turns;
  const double t0 = spec.square ? WrapAngle(-AxisYaw(grasp.obj_quat, 0), M_PI / 2) : 0.0;
  const double step = spec.square ? M_PI / 2 : M_PI / 4;
  for (int k = -8; k <= 8; ++k) {
    const double t = t0 + k * step;
    const double total = WrapAngle(hand_turn0, 2 * M_PI) + t;
    if (total >= kMaxWristTurn && total <= kMaxWristTurnUp) turns.push_back(t);
  }
  const Eigen::Vector2d c = r.center_w.head<2>();
  const Eigen::Vector3d offset = grasp.hand_pos - grasp.obj_pos;
  auto hand_to_base = [&](double t) { return (c + (RotZ(t) * offset).head<2>() - scene.base_xy()).norm(); };
  std::stable_sort(turns.begin(), turns.end(), [&](double a, double b) { return hand_to_base(a) < hand_to_base(b) - 1e-9; });
  return turns;
}

// Sample i's object-origin xy in region r (compartments: inside the walls by the object's footprint or the open
// fingers' extent along x and y, whichever is larger, plus a margin; between the point nearest the robot base,
// sample 0, and the centre. Pegs: the ring's centre on the peg axis; later samples jitter by at most 1 mm).
Eigen::Vector2d PlacementXY(const TampScene& scene, const GraspSpec& spec, const Grasp& grasp,
                            const envs::RegionInfo& r, double turn, int i, envs::Rng* rng) {
  const Eigen::Vector2d c = r.center_w.head<2>();
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  // MW-BinPick succeeds within a 5 cm ball around the blue bin's origin (envs/metaworld/README.md): the centre.
  if (IsCompartment(r.name) && scene.task().suite == "metaworld")
    return i == 0 ? c : c + kCentreJitterM * Eigen::Vector2d(unit(*rng), unit(*rng));
  if (!IsCompartment(r.name)) {
    if (i == 0) return c;
    return c + 0.001 * Eigen::Vector2d(unit(*rng), unit(*rng));
  }
  const Eigen::Vector3d cl = RotZ(turn) * grasp.hand_rot * scene.closing_local();
  const double reach = grasp.finger_half + kFingerThickness;
  const Eigen::Vector2d fp(std::max(spec.footprint, std::abs(cl.x()) * reach + std::abs(cl.y()) * kFingerHalfWidth),
                           std::max(spec.footprint, std::abs(cl.y()) * reach + std::abs(cl.x()) * kFingerHalfWidth));
  const Eigen::Vector2d inner = (r.half_extent.head<2>() - fp).array() - kWallMargin;
  const Eigen::Vector2d near = scene.base_xy().cwiseMax(c - inner).cwiseMin(c + inner);
  if (i == 0) return near;
  return near + Eigen::Vector2d(0.5 * (unit(*rng) + 1), 0.5 * (unit(*rng) + 1)).cwiseProduct(c - near);
}

}  // namespace

std::vector<Grasp> SampleGrasps(const TampScene& scene, const Qpos& qpos, int object, int n) {
  const envs::ObjectInfo& info = scene.task().objects.at(object);
  const GraspSpec& spec = GraspSpecFor(scene.task().suite, info.name);
  Eigen::Vector3d obj_p;
  Eigen::Quaterniond obj_q;
  scene.ObjectPose(qpos, object, &obj_p, &obj_q);
  Eigen::Vector3d ref = obj_p;
  if (spec.at_handle) {
    scene.Load(qpos);
    const int site = envs::RequireId(scene.env().model(), mjOBJ_SITE, info.name + "_handle_site");
    ref = Eigen::Map<const Eigen::Vector3d>(scene.world()->site_xpos + 3 * site);
  }
  const std::vector<double> turns = GraspTurns(scene, spec, obj_q);
  // The kGraspYaws smallest turns at one height before the next height: the spec's grasp height first, then a few
  // mm higher (the fingertips of a low grasp may not clear the table). A fixed-orientation robot: its one turn at
  // the spec's height, slid along and across the closing axis (kGraspShiftsM), then higher.
  const int shifts = scene.fixed_orientation() ? static_cast<int>(std::size(kGraspShiftsM)) : 1;
  const int per_height = static_cast<int>(turns.size()) * shifts;
  std::vector<Grasp> out;
  for (int i = 0; static_cast<int>(out.size()) < n && !turns.empty() && i < 3 * per_height; ++i) {
    Grasp g;
    g.hand_rot = RotZ(turns[i % turns.size()]) * scene.down_rot();
    const double* shift = kGraspShiftsM[(i % per_height) / turns.size()];
    const Eigen::Vector3d along = g.hand_rot * scene.closing_local();
    const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(along).normalized();
    g.hand_pos = ref + Eigen::Vector3d(0, 0, spec.grip_dz + kGraspRaiseM * (i / per_height)) + shift[0] * along +
                 shift[1] * across;
    g.obj_pos = obj_p;
    g.obj_quat = obj_q;
    g.hover_m = manipulation::PreGraspHeight(spec, obj_p.z(), g.hand_pos.z());
    g.finger_half = HalfWidthAtGrasp(scene, qpos, object, g);
    out.push_back(g);
  }
  return out;
}

std::vector<Placement> SamplePlacements(const TampScene& scene, const Grasp& grasp, int object, int region, int n,
                                        envs::Rng* rng) {
  const GraspSpec& spec = GraspSpecFor(scene.task().suite, scene.task().objects.at(object).name);
  const envs::RegionInfo& r = scene.task().regions.at(region);
  const std::vector<double> turns = PlacementTurns(scene, spec, grasp, r);
  if (turns.empty()) return {};
  std::vector<Placement> out;
  for (int i = 0; i < n; ++i) {
    const double t = turns[i % turns.size()];
    const Eigen::Vector2d xy = PlacementXY(scene, spec, grasp, r, t, i, rng);
    Placement p;
    const Eigen::Matrix3d turn = RotZ(t);
    p.obj_pos = Eigen::Vector3d(xy.x(), xy.y(), spec.release_z);
    p.obj_quat = Eigen::Quaterniond(turn * grasp.obj_quat.toRotationMatrix()).normalized();
    p.hand_pos = p.obj_pos + turn * (grasp.hand_pos - grasp.obj_pos);
    p.hand_rot = turn * grasp.hand_rot;
    p.raise_m = std::max(0.02, spec.carry_z - spec.release_z);
    // Objects are centred primitives (top = half height): they rest on the region's support (the bin floor;
    // the table around a peg).
    p.rest_pos = Eigen::Vector3d(xy.x(), xy.y(), std::min(spec.release_z, r.support_z + spec.top));
    out.push_back(p);
  }
  return out;
}

}  // namespace methods::tamp
