// The Sequencer: PSL's Sequencing Module wrapped around an Env, as the official code wraps its envs (mp_env.py).
// On Reset, and whenever the current stage's termination condition holds, it moves the robot to the next
// stage's target (target position from seq.pose + noise layer -> approach rule -> IK -> OMPL path -> teleport
// or track) before returning the observation. A learner steps it like an Env and reads stage(), stage_steps()
// and the per-stage statistics. Header free of torch; the `psl` method (methods/psl) and saycan build on it.
//
// Per env step: Env::Step(action) -> StageView from the pose source -> StageEnd (default Or(condition,
// Timeout(seq.stage_timeout))) -> if it holds and this is not the last stage: stage + 1 and move. The last
// stage's condition is only recorded: the episode then runs to the horizon, as in the official code.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "envs/core/ik.h"
#include "envs/env.h"
#include "methods/seq/motion.h"
#include "methods/seq/config.h"
#include "methods/seq/pose_source.h"
#include "methods/seq/seq_times.h"
#include "methods/seq/stage_end.h"
#include "methods/seq/target.h"

namespace methods::seq {

// One grounded plan step: what the stage acts on and how it ends.
struct SeqStep {
  Condition condition = Condition::kGrasp;
  int object = -1;    // TaskInfo object the stage aims at (grasp: the object; place: the region's object, or -1)
  int region = -1;    // TaskInfo region (place targets), or -1
  std::string label;  // the plan's region label
};

// Grounds TaskInfo::plan by exact (case-insensitive) label match against objects' and regions' labels; the
// llm grounding (methods/plan/ground.h) is the general path. Throws std::invalid_argument naming a label that matches
// nothing or a condition that is unknown.
std::vector<SeqStep> GroundPlanExact(const envs::TaskInfo& task);

// What one stage did in the current episode.
struct StageStats {
  int steps = 0;                  // env steps the caller took in this stage
  int motion_steps = 0;           // env steps the move to this stage's target took (track, teleport settling)
  bool condition_met = false;     // the stage's own condition held
  bool timed_out = false;         // the stage ended by timeout
  bool reached = false;           // the move succeeded and the grip site ended within kReachTolerance of the target
  double reach_error_m = std::numeric_limits<double>::quiet_NaN();  // grip site to target position after the move, m
  double plan_time_s = 0;         // planner wall time of the move, s
  int ik_failures = 0;            // 1 when IK found no collision-free goal
  int mp_failures = 0;            // 1 when the planner returned no path
  std::string failure;            // "" or planning::AsString of the status (no_ik, start_invalid, goal_invalid, timeout)
  double target_raise_m = 0;      // how far a place pre-pose was raised to clear the held object (0: as planned)
  // Grasp stages: how far the stage's object moved sideways (xy, sim truth) during the move, m; a tracked approach
  // that brushes the object shows here. NaN for other stages.
  double object_moved_m = std::numeric_limits<double>::quiet_NaN();
  bool approached = false;         // a tracked grasp came down from above (kApproachHeightM), not straight in
  // Place and push stages that carry an object: the xy distance from the held object's origin to the stage's
  // target position (before noise and approach rule) after the move, m. The approach rules assume the scripted
  // grasp (target.cc); a grasp elsewhere on the object shows here (MW-Assembly: the ring off the peg's axis). NaN
  // when nothing is held.
  double held_offset_m = std::numeric_limits<double>::quiet_NaN();
};

enum class StageEndMode {
  kConditionOrTimeout,  // the paper's default: condition OR Timeout(H_l)
  kTimeoutOnly,         // the Sec. 5.2 ablation: Timeout(H_l) alone
};

// The IK options Seq solves its targets with (why each: sequencer.cc).
envs::IkOptions SeqIkOptions();

class Sequencer {
 public:
  // Reach tolerance for StageStats::reached, m.
  static constexpr double kReachTolerance = 0.02;
  // A place pre-pose whose IK has no collision-free goal while an object is held is raised in these steps, up to
  // kPlaceRaiseMax, m.
  static constexpr double kPlaceRaiseStep = 0.02;
  static constexpr double kPlaceRaiseMax = 0.12;
  // The per-step condition views are rendered again once the stage's object has moved this far, m (the vision
  // estimate's own median error is 3-5 mm: methods/vision/README.md).
  static constexpr double kViewStillM = 0.001;
  // A tracked grasp approaches from this far above its target, m: the path to there keeps the object an obstacle,
  // the last stretch descends onto it (ArmMotion::MoveVia). Without it the planner, which must let the fingers
  // reach the object, swept the arm through the object and knocked it away (methods/seq/README.md).
  static constexpr double kApproachHeightM = 0.10;

  // env must outlive the sequencer. plan must be non-empty (std::invalid_argument otherwise).
  Sequencer(envs::Env* env, std::vector<SeqStep> plan, SeqConfig config,
            StageEndMode mode = StageEndMode::kConditionOrTimeout, StageThresholds thresholds = {});
  ~Sequencer();

  // Resets the env with `seed` and moves to stage 0's target. The noise layer's RNG is seeded from `seed` too.
  envs::Obs Reset(uint64_t seed);
  // One env step with the caller's action; a stage change moves the robot before returning. The motion's env
  // steps (track mode, teleport settling) are folded into the result: rewards summed, success OR-ed, the
  // returned obs is the one after the motion. `truncated` is the task horizon counted in horizon_steps().
  envs::StepResult Step(const Eigen::VectorXd& action);
  // Env steps of this episode that count toward the task horizon: the caller's own, plus one per stage move
  // whatever its execution (teleport's settling step, or a tracked path of any length). The official code runs a
  // move inside the agent's env step, so its length never shortens the learner's episode; one step per move keeps
  // teleport and track on the same horizon (methods/seq/README.md, "The horizon counts the caller's steps").
  int horizon_steps() const;

  int stage() const { return stage_; }
  int num_stages() const { return static_cast<int>(plan_.size()); }
  int stage_steps() const { return stage_steps_; }
  // Stages whose own condition held so far in this episode.
  int stages_completed() const;
  const std::vector<StageStats>& stats() const { return stats_; }
  const std::vector<SeqStep>& plan() const { return plan_; }
  // The current stage's target pose (after noise and approach rule).
  const TargetPose& target() const { return target_; }
  // The object the current stage is about: the one it grasps, or for a place stage the one the last grasp took
  // (with no grasp before it, the place region's own object, as SeqStep::object); -1 when there is none.
  int stage_object() const { return StageObject(); }
  // This episode's numbers: seq.stage<k>.{steps,reached,condition,timed_out,plan_time_s,reach_error_m,
  // target_raise_m (when raised), object_moved_m and approached (grasp stages), held_offset_m (carrying stages)},
  // seq.ik_failures, seq.mp_failures, seq.fail.<reason>.
  std::map<std::string, double> Metrics() const;
  envs::Env& env() { return *env_; }
  // Wall time per part since construction or the last ClearTimes() (bench seq).
  const SeqTimes& times() const { return times_; }
  void ClearTimes() { times_ = SeqTimes{}; }

 private:
  void BeginStage(envs::StepResult* fold);
  // Snapshot of the scene at stage transitions, vision (render + estimate timed apart) or oracle; with
  // moving_only, vision estimates only the objects that move (MovingObjectsFromFrames).
  SceneSnapshot TimedSnapshot(const VisionViews& views, bool vision, bool moving_only);
  // IK to target_ whose solution `checker` accepts (any when null); a held object raises the place pre-pose when
  // no goal is free (kPlaceRaiseStep, moves target_, records st->target_raise_m).
  envs::IkResult SolveStageIk(const planning::CollisionChecker* checker, bool holding, StageStats* st);
  // The tracked grasp's move: to the pre-grasp pose kApproachHeightM above target_ with the object an obstacle, then
  // down (st->approached); nullopt when the pre-grasp pose has no collision-free IK (the caller moves straight in).
  // `touching`: the stage's checker, which lets the object be touched; the object is added back to it.
  std::optional<MotionOutcome> ApproachFromAbove(const envs::IkResult& grasp_ik, const MotionContext& context,
                                                 const planning::CollisionChecker& touching, StageStats* st);
  std::optional<Eigen::Vector3d> ObjectPosition(const SceneSnapshot& snap, int object);
  Eigen::Vector3d StageTargetPosition(const SeqStep& step, const SceneSnapshot& snap);
  StageView MakeView(const envs::Obs& obs);
  // The object's position for the stage condition: vision on condition_views_ (rendered again only once the
  // object's body moved kViewStillM since the last rendering in this stage), or the sim (oracle).
  std::optional<Eigen::Vector3d> ConditionPosition(int object);
  int StageObject() const;

  envs::Env* env_;
  std::vector<SeqStep> plan_;
  SeqConfig config_;
  StageEndMode mode_;
  StageThresholds thresholds_;
  VisionViews views_;            // stage transitions: targets and the planner's cloud
  VisionViews condition_views_;  // every env step's condition check (vision): same cameras, 128 x 128
  std::unique_ptr<ArmMotion> motion_;
  std::unique_ptr<envs::IkSolver> ik_;
  std::mt19937_64 rng_;
  uint64_t episode_seed_ = 0;                      // Reset's seed: with the stage, it seeds the IK's restarts
  int stage_ = 0;
  int stage_steps_ = 0;
  bool last_stage_ended_ = false;
  int last_grasped_ = -1;                          // object of the most recent grasp stage
  Eigen::VectorXd reset_q_;                        // arm joints at reset (IK seed, as the official code)
  Eigen::Quaterniond reset_ee_quat_ = Eigen::Quaterniond::Identity();
  TargetPose target_;
  Eigen::Vector3d object_start_w_ = Eigen::Vector3d::Zero();
  double joint_start_ = 0;
  // What does not move, as the reset's full estimate saw it before the arm moved (vision): the scene points and
  // the fixed objects' (bins, pegs) points, labelled. Later stage moves estimate only what moves and add this
  // cloud back, so what the arm occludes later is still an obstacle; the fixed objects' positions stay in
  // cached_pos_. Empty until the reset's move has seen them.
  std::optional<vision::LabelledCloud> static_cloud_;
  std::vector<std::optional<Eigen::Vector3d>> cached_pos_;  // last seen estimate per object (vision occlusion)
  std::vector<StageStats> stats_;
  SeqTimes times_;
  // The condition views' last estimate in this stage (vision): of object view_object_ (-1: none yet), with the
  // object's body at view_body_w_ then.
  int view_object_ = -1;
  std::optional<Eigen::Vector3d> view_pos_;
  Eigen::Vector3d view_body_w_ = Eigen::Vector3d::Zero();
};

}  // namespace methods::seq
