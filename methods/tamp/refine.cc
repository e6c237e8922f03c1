#include "methods/tamp/refine.h"

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "methods/manipulation/grasp_spec.h"
#include "methods/tamp/samplers.h"

namespace methods::tamp {
namespace {

constexpr double kLiftSkipM = 0.02;      // lifting: the first 2 cm (object still on its support) are not checked
constexpr double kSupportSkipM = 0.015;  // the last 1.5 cm of a bin lowering and the first of the retreat are not
                                         // checked (fingertips near the bin floor), m
constexpr double kRetreatM = 0.10;       // straight rise after releasing, m
constexpr double kPegEngageM = 0.015;    // onto a peg: the ring's origin at least this far below the peg top, m
constexpr int kApproachSettle = 8;       // settling steps at most at the grasp (precision matters) ...
constexpr int kLowerSettle = 3;          // ... and at the release (the object is already over its target)
constexpr int kCloseSteps = 14;          // env steps to close the fingers at most (ends once grasped)
constexpr int kOpenSteps = 6;            // env steps to open the fingers at most: ends after 3 once the pads are off
                                         // the object (a light bread otherwise rides up with the retreat)
constexpr double kNearMargin = 0.001;    // checker margin for segments that work next to surfaces (approach,
                                         // lower, retreat): fingertips come within mm of floors and pegs, m

Segment PathSeg(std::vector<Eigen::VectorXd> path, double gripper, int settle, const char* label,
                Segment::Check check = Segment::Check::kNone, int object = -1, int region = -1) {
  Segment s;
  s.kind = Segment::Kind::kPath;
  s.path = std::move(path);
  s.gripper = gripper;
  s.settle_steps = settle;
  s.label = label;
  s.check = check;
  s.object = object;
  s.region = region;
  return s;
}

Segment GripSeg(double gripper, int steps, const char* label, Segment::Check check = Segment::Check::kNone,
                int object = -1) {
  Segment s;
  s.kind = Segment::Kind::kGripper;
  s.gripper = gripper;
  s.steps = steps;
  s.label = label;
  s.check = check;
  s.object = object;
  return s;
}

}  // namespace

Refiner::Refiner(const TampScene& scene, SegmentBuilder* segments, const TampConfig& config, envs::Rng* rng,
                 std::chrono::steady_clock::time_point deadline)
    : scene_(scene), segments_(segments), config_(config), rng_(rng), deadline_(deadline) {}

bool Refiner::Refine(const std::vector<Action>& skeleton, size_t k, const Node& node, std::vector<Segment>* segments) {
  if (k == skeleton.size()) return true;
  const Action& a = skeleton[k];
  if (a.kind == OpKind::kPick) return RefinePick(skeleton, k, node, segments);
  if (a.kind == OpKind::kPlace) return RefinePlace(skeleton, k, node, segments);
  throw std::logic_error(fmt::format("tamp: no samplers for operator {} (robosuite problems use pick and place)",
                                     a.Name()));
}

bool Refiner::RefinePick(const std::vector<Action>& skeleton, size_t k, const Node& node,
                         std::vector<Segment>* segments) {
  const int ki = static_cast<int>(k);
  const int o = ObjectIndex(skeleton[k].object);
  const StepCheckers checkers{scene_.Checker(node.qpos, -1, -1), scene_.Checker(node.qpos, -1, o, -1, kNearMargin)};
  for (const Grasp& g : SampleGrasps(scene_, node.qpos, o, config_.samples)) {
    if (OutOfTime()) return Fail(ki, PlanFailure::kBudget, "budget"), false;
    ++samples_tried_;
    const size_t mark = segments->size();
    Node child;
    if (!PickSegments(ki, node, o, g, checkers, segments, &child)) continue;
    if (Refine(skeleton, k + 1, child, segments)) return true;
    segments->resize(mark);
  }
  return false;
}

bool Refiner::PickSegments(int k, const Node& node, int o, const Grasp& g, const StepCheckers& checkers,
                           std::vector<Segment>* out, Node* child) {
  const manipulation::GraspSpec& spec = manipulation::GraspSpecFor(scene_.task().suite, scene_.task().objects.at(o).name);
  const Eigen::Vector3d pre = g.hand_pos + Eigen::Vector3d(0, 0, g.hover_m);
  Eigen::VectorXd q_pre;
  std::vector<Eigen::VectorXd> approach, transit, lift;
  if (!segments_->SolvePose(pre, g.hand_rot, node.q, *checkers.move, node.qpos, &q_pre))
    return Fail(k, PlanFailure::kIk, "pick.pregrasp_ik"), false;
  const Line down{pre, g.hand_pos, g.hand_rot, 0.0, spec.at_handle ? 0.0 : kSupportSkipM};
  if (!segments_->StraightPath(q_pre, down, *checkers.near, node.qpos, &approach))
    return Fail(k, PlanFailure::kIk, "pick.approach"), false;
  const Eigen::VectorXd q_grasp = approach.back();
  child->grasp_qpos = scene_.WithArm(node.qpos, q_grasp);
  const auto holding = scene_.Checker(child->grasp_qpos, o, -1, g.finger_half);
  const double lift_dz = std::max(0.03, spec.carry_z - g.obj_pos.z());
  const Line up{g.hand_pos, g.hand_pos + Eigen::Vector3d(0, 0, lift_dz), g.hand_rot, std::max(kLiftSkipM, spec.lift_skip_m)};
  if (!segments_->StraightPath(q_grasp, up, *holding, child->grasp_qpos, &lift))
    return Fail(k, PlanFailure::kIk, "pick.lift"), false;
  if (!segments_->Motion(*checkers.move, node.q, q_pre, deadline_, &transit))
    return Fail(k, PlanFailure::kMotionPlan, "pick.transit_mp"), false;
  out->push_back(PathSeg(transit, -1, 0, "transit"));
  out->push_back(PathSeg(approach, -1, kApproachSettle, "approach"));
  out->back().settle_site = g.hand_pos;
  out->push_back(GripSeg(1, kCloseSteps, "close", Segment::Check::kGrasped, o));
  out->push_back(PathSeg(lift, 1, 0, "lift", Segment::Check::kHeld, o));
  child->q = lift.back();
  child->qpos = scene_.WithArm(node.qpos, child->q);
  child->held = o;
  child->grasp = g;
  return true;
}

bool Refiner::RefinePlace(const std::vector<Action>& skeleton, size_t k, const Node& node,
                          std::vector<Segment>* segments) {
  const int ki = static_cast<int>(k);
  const Action& a = skeleton[k];
  const int o = ObjectIndex(a.object);
  const int r = RegionIndex(a.region);
  if (node.held != o) throw std::logic_error(fmt::format("tamp: {} without holding {}", a.Name(), a.object));
  const StepCheckers checkers{scene_.Checker(node.grasp_qpos, o, -1, node.grasp.finger_half),
                              scene_.Checker(node.grasp_qpos, o, -1, node.grasp.finger_half, kNearMargin)};
  for (const Placement& p : SamplePlacements(scene_, node.grasp, o, r, config_.samples, rng_)) {
    if (OutOfTime()) return Fail(ki, PlanFailure::kBudget, "budget"), false;
    ++samples_tried_;
    const size_t mark = segments->size();
    Node child;
    if (!PlaceSegments(ki, node, o, r, p, checkers, segments, &child)) continue;
    if (Refine(skeleton, k + 1, child, segments)) return true;
    segments->resize(mark);
  }
  return false;
}

bool Refiner::PlaceSegments(int k, const Node& node, int o, int r, const Placement& p, const StepCheckers& checkers,
                            std::vector<Segment>* out, Node* child) {
  const Eigen::Vector3d pre = p.hand_pos + Eigen::Vector3d(0, 0, p.raise_m);
  Eigen::VectorXd q_pre;
  std::vector<Eigen::VectorXd> lower, carry, retreat;
  if (!segments_->SolvePose(pre, p.hand_rot, node.q, *checkers.move, node.grasp_qpos, &q_pre))
    return Fail(k, PlanFailure::kIk, "place.preplace_ik"), false;
  // Onto a peg the hand may stop above the release height once the ring is around the peg (the hand and wrist
  // would touch the peg top lower down); the nut then drops down the peg.
  const envs::RegionInfo& region = scene_.task().regions[r];
  const bool peg = !IsCompartment(region.name);
  const double peg_top = region.center_w.z() + region.half_extent.z();
  const double hand_over_origin = p.hand_pos.z() - p.obj_pos.z();
  const double engaged = peg ? std::max(0.0, pre.z() - (peg_top - kPegEngageM + hand_over_origin)) : -1.0;
  Eigen::Vector3d release = p.hand_pos;
  const Line down{pre, p.hand_pos, p.hand_rot, 0.0, peg ? 0.0 : kSupportSkipM, peg ? engaged : -1.0};
  if (!segments_->StraightPath(q_pre, down, *checkers.near, node.grasp_qpos, &lower, &release))
    return Fail(k, PlanFailure::kIk, "place.lower"), false;
  const Eigen::VectorXd q_release = lower.back();
  const Qpos placed = scene_.WithArm(scene_.WithObject(node.qpos, o, p.rest_pos, p.obj_quat), q_release);
  const auto away = scene_.Checker(placed, -1, o, -1, kNearMargin);
  const Line up{release, release + Eigen::Vector3d(0, 0, kRetreatM), p.hand_rot, kSupportSkipM};
  if (!segments_->StraightPath(q_release, up, *away, placed, &retreat))
    return Fail(k, PlanFailure::kIk, "place.retreat"), false;
  if (!segments_->Motion(*checkers.move, node.q, q_pre, deadline_, &carry))
    return Fail(k, PlanFailure::kMotionPlan, "place.carry_mp"), false;
  out->push_back(PathSeg(carry, 1, 0, "carry", Segment::Check::kHeld, o));
  out->push_back(PathSeg(lower, 1, kLowerSettle, "lower", Segment::Check::kHeld, o, r));
  out->back().settle_site = release;
  out->push_back(GripSeg(-1, kOpenSteps, "open"));
  out->back().object = o;
  out->push_back(PathSeg(retreat, -1, 0, "retreat", Segment::Check::kPlaced, o, r));
  child->q = retreat.back();
  child->qpos = scene_.WithArm(placed, child->q);
  return true;
}

int Refiner::ObjectIndex(const std::string& name) const {
  const envs::TaskInfo& task = scene_.task();
  for (size_t i = 0; i < task.objects.size(); ++i)
    if (task.objects[i].name == name) return static_cast<int>(i);
  throw std::logic_error(fmt::format("tamp: skeleton names unknown object '{}'", name));
}

int Refiner::RegionIndex(const std::string& name) const {
  const envs::TaskInfo& task = scene_.task();
  for (size_t i = 0; i < task.regions.size(); ++i)
    if (task.regions[i].name == name) return static_cast<int>(i);
  throw std::logic_error(fmt::format("tamp: skeleton names unknown region '{}'", name));
}

void Refiner::Fail(int k, PlanFailure f, const char* where) {
  ++rejects_[where];
  if (k >= deepest_) {
    deepest_ = k;
    deepest_failure_ = f;
  }
}

}  // namespace methods::tamp
