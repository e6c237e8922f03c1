#include "methods/seq/config.h"

namespace methods::seq {

const harness::ParamTable<SeqConfig>& SeqParamTable() {
  using C = SeqConfig;
  static const auto table =
      harness::ParamTable<C>("seq.")
          .Enum(PSL_FIELD(C, pose), kPoseSourceNames,
                "target positions from sim state (oracle) or two RGB-D views + segmentation (vision, App. D.2)")
          .Float(PSL_FIELD(C, pose_noise_sigma), 0.0, 1.0,
                 "std of Gaussian noise added to target positions, m (Table 3)")
          .Enum(PSL_FIELD(C, planner), planning::kPlannerNames, "OMPL joint-space planner")
          .Float(PSL_FIELD(C, plan_time), 0.01, 60.0, "motion-planning budget per stage transition, s")
          .Enum(PSL_FIELD(C, collision), kCollisionNames,
                "planner collision model: robot spheres vs scene cloud, or MuJoCo collision (privileged)")
          .Enum(PSL_FIELD(C, exec), kExecNames,
                "follow the path by setting joints (official code) or with the joint controller in simulation")
          .Int(PSL_FIELD(C, stage_timeout), 1, 10000, "H_l: env steps a stage may take before it times out")
          .Bool(PSL_FIELD(C, motion_plan), "plan a collision-free path; false jumps to the IK goal (official default)")
          .Enum(PSL_FIELD(C, place), kPlaceTargetNames,
                "place pre-pose: the fixed offset from the region (official; assumes the scripted grasp), or its xy "
                "from where the held object sits in the hand")
          .AddedLater()
          .Float(PSL_FIELD(C, place_dz), -0.2, 0.2, "added to a place pre-pose's height, m (0: the approach rule's)")
          .AddedLater();
  return table;
}

}  // namespace methods::seq
