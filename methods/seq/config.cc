#include "methods/psl/seq_params.h"

namespace methods::psl {

std::vector<harness::ParamSpec> SeqParams() {
  using namespace harness;
  return {
      ChoiceParam("seq.pose", "oracle", {"oracle", "vision"},
                  "target positions from sim state (oracle) or two RGB-D views + segmentation (vision, App. D.2)"),
      FloatParam("seq.pose_noise_sigma", 0.0, 0.0, 1.0, "std of Gaussian noise added to target positions, m (Table 3)"),
      ChoiceParam("seq.planner", "aitstar", {"aitstar", "rrtconnect"}, "OMPL joint-space planner"),
      FloatParam("seq.plan_time", 1.0, 0.01, 60.0, "motion-planning budget per stage transition, s"),
      ChoiceParam("seq.collision", "pointcloud", {"pointcloud", "sim"},
                  "planner collision model: robot spheres vs scene cloud, or MuJoCo collision (privileged)"),
      ChoiceParam("seq.exec", "teleport", {"teleport", "track"},
                  "follow the path by setting joints (official code) or with the joint controller in simulation"),
      IntParam("seq.stage_timeout", 25, 1, 10000, "H_l: env steps a stage may take before it times out"),
      BoolParam("seq.motion_plan", true, "plan a collision-free path; false jumps to the IK goal (official default)"),
  };
}

SeqConfig SeqConfigFromParams(const harness::ParamSet& params) {
  SeqConfig c;
  c.pose = params.GetString("seq.pose");
  c.pose_noise_sigma = params.GetFloat("seq.pose_noise_sigma");
  c.planner = params.GetString("seq.planner");
  c.plan_time = params.GetFloat("seq.plan_time");
  c.collision = params.GetString("seq.collision");
  c.exec = params.GetString("seq.exec");
  c.stage_timeout = static_cast<int>(params.GetInt("seq.stage_timeout"));
  c.use_planner = params.GetBool("seq.motion_plan");
  return c;
}

}  // namespace methods::psl
