// Stage termination (paper Sec. 3.4 and App. D.3.1; the official code's: README.md here) as values that combine,
// like OMPL's PlannerTerminationCondition: a StageEnd is a predicate over a StageView, the default is
// Or(condition, Timeout(25)) and the timeout-only ablation is Timeout(25) alone. Pure functions of the view: the
// view is filled from estimated poses (vision) or sim state (oracle) by the sequencer.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>

namespace methods::seq {

// The six conditions of the PSL prompt.
enum class Condition { kGrasp, kPlace, kPush, kOpen, kClose, kTurn };
std::string AsString(Condition c);
// Parses "grasp" | "place" | "push" | "open" | "close" | "turn"; throws std::invalid_argument naming the valid ones.
Condition ConditionFromString(const std::string& name);

// What a condition reads at one env step of a stage. Positions world frame, m.
struct StageView {
  int stage_steps = 0;                                          // env steps taken in this stage so far
  Eigen::Vector3d object_pos_w = Eigen::Vector3d::Zero();      // the stage's object now (estimate or truth)
  Eigen::Vector3d object_start_w = Eigen::Vector3d::Zero();    // the same when the stage began
  bool object_caged = false;      // gripper cages the object: both finger pads touch it (sim contact test)
  Eigen::Vector3d grip_pos_w = Eigen::Vector3d::Zero();        // grip site now
  Eigen::Vector3d region_center_w = Eigen::Vector3d::Zero();   // target region box (place)
  Eigen::Vector3d region_half_extent = Eigen::Vector3d::Zero();
  double joint_angle = 0;         // articulated part (open/close/turn), rad or m
  double joint_start = 0;         // the same when the stage began
};

// Thresholds, each from the environments' success tests (envs/robosuite/README.md; the official stage ends:
// methods/psl/README.md, "What the official code does").
struct StageThresholds {
  double grasp_lift_m = 0.01;     // grasp: object risen more than this since the stage began (official: 0.01)
  double gripper_away_m = 0.0424; // place: grip site farther than this from the object (robosuite: 1 - tanh(10 d) < 0.6)
  double push_m = 0.05;           // push: object moved this far in xy from the stage start
  double open_rad = 0.3;          // open: articulation past this (RS-Door success: hinge > 0.3)
  double close_rad = 0.1;         // close: articulation back below this
  double turn_rad = 0.5;          // turn: articulation changed by more than this since the stage began
};

class StageEnd {
 public:
  using Fn = std::function<bool(const StageView&)>;
  explicit StageEnd(Fn fn, std::string name) : fn_(std::move(fn)), name_(std::move(name)) {}
  bool operator()(const StageView& view) const { return fn_(view); }
  // e.g. "or(grasp, timeout(25))".
  const std::string& name() const { return name_; }

 private:
  Fn fn_;
  std::string name_;
};

// The stage's own condition (App. D.3.1).
StageEnd ConditionEnd(Condition c, const StageThresholds& t = {});
// True once stage_steps >= steps.
StageEnd Timeout(int steps);
StageEnd Or(StageEnd a, StageEnd b);
StageEnd And(StageEnd a, StageEnd b);
// Always false: a stage that only the episode horizon ends.
StageEnd Never();

// False when condition `c` cannot depend on StageView::object_pos_w for this value of object_caged (grasp needs
// the object caged first, place needs it released, open/close/turn read joints only): the caller may then skip
// estimating the object's position (the Sequencer's per-step vision renders).
bool ConditionReadsObjectPosition(Condition c, bool object_caged);

// The individual tests, for callers that want the reason.
bool GraspHolds(const StageView& v, const StageThresholds& t);
bool PlaceHolds(const StageView& v, const StageThresholds& t);
bool InsideRegion(const Eigen::Vector3d& p, const Eigen::Vector3d& center, const Eigen::Vector3d& half_extent);

}  // namespace methods::seq
