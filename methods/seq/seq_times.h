// Where a Sequencer's time goes, part by part (read by `psl-harness bench seq`). Each field is CPU seconds of the
// process (CLOCK_PROCESS_CPUTIME_ID, every thread: on a shared machine wall time mostly measures the others' load)
// summed since the last Sequencer::ClearTimes(); the parts do not overlap.
#pragma once

#include <ctime>

namespace methods::seq {

struct SeqTimes {
  double render_s = 0;     // stage transitions: rendering the vision views (seq.pose vision, or a point cloud)
  double estimate_s = 0;   // stage transitions: vision::EstimateScene on those frames (+ the model offsets)
  double checker_s = 0;    // building the collision checker (scene cloud, support, fill, k-d tree)
  double ik_s = 0;         // IK to the stage target, collision-checked (with the place raises)
  double plan_s = 0;       // motion planning (OMPL, the checker's queries, the path's re-check)
  double exec_s = 0;       // executing the path: teleport + settling step, or the tracked env steps
  double reference_s = 0;  // the stage's reference position for its condition (grasp, push; condition views)
  double stage_other_s = 0;  // the rest of the stage transitions (oracle snapshot, targets, bookkeeping)
  double condition_s = 0;  // every env step: the stage's view for its end condition (vision: 128 px renders)
  int transitions = 0;     // stage transitions timed (Reset's included)
  int steps = 0;           // caller env steps timed

  double StageTotal() const { return render_s + estimate_s + checker_s + ik_s + plan_s + exec_s + reference_s + stage_other_s; }
};

// CPU seconds of this process so far (all threads).
inline double CpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace methods::seq
