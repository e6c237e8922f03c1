// tamp's samplers: top grasps of an object and placements of a grasped object in a region, best first. They read
// the privileged geometry (manipulation::GraspSpecFor, the object's geoms, the region boxes) on the scene's
// scratch world; whether a sample is reachable and collision-free is the refinement's job.
#pragma once

#include <vector>

#include "methods/tamp/planner.h"
#include "methods/tamp/scene.h"

namespace methods::tamp {

// Up to n top grasps of `object` at world state qpos: the reset grip-site orientation turned about world z so the
// closing axis lies across the object's grasp faces, the kGraspYaws smallest turns inside the wrist's range, each
// at the spec's grasp height first, then a few mm higher.
std::vector<Grasp> SampleGrasps(const TampScene& scene, const Qpos& qpos, int object, int n);

// Up to n placements of `object`, held by `grasp`, in region `region`: compartments between the point nearest the
// robot base and the centre, inside the walls; pegs on the peg axis, at turns that keep the wrist in range (the
// square nut only at turns that square it with the peg). Later samples draw from rng.
std::vector<Placement> SamplePlacements(const TampScene& scene, const Grasp& grasp, int object, int region, int n,
                                        envs::Rng* rng);

}  // namespace methods::tamp
