// Geometry, masses, frictions, reset ranges and thresholds of the robosuite tasks PSL uses, as named
// constants (numbers: envs/robosuite/README.md; world frame, z up, metres, radians).
#pragma once

namespace envs::robosuite {

// Lift (RS lift.py): a 0.8 x 0.8 table and a red cube.
struct LiftGeometry {
  static constexpr double kTableTopZ = 0.80;        // table surface, m
  static constexpr double kTableSize = 0.80;        // full x and y size, m
  static constexpr double kTableThickness = 0.05;   // m
  // robosuite draws each half-extent from U[0.020, 0.022] once per model build; our model build has no
  // seed, so the cube uses the midpoint (envs/robosuite/README.md, RS-Lift).
  static constexpr double kCubeHalf = 0.021;        // m
  static constexpr double kCubeDensity = 1000;      // kg/m^3
  static constexpr double kInitXYRange = 0.03;      // xy = table center + U[-r, r]^2, m
  static constexpr double kInitDrop = 0.01;         // cube bottom starts this far above the table, m
  static constexpr double kSuccessHeight = 0.04;    // success: cube z > table top + this, m
  static constexpr double kSuccessReward = 2.25;    // shaped reward on success (before /2.25)
  static constexpr double kGraspBonus = 0.25;
};

// Door (RS door.py, door_lock.xml): a door on a frame with a hinge and a latch, on a narrow table.
struct DoorGeometry {
  static constexpr double kTableX = -0.2, kTableY = -0.35;     // table center, m
  static constexpr double kTableTopZ = 0.80;
  static constexpr double kTableSizeX = 0.8, kTableSizeY = 0.3, kTableThickness = 0.05;
  static constexpr double kRootZ = 1.10;                       // door root height (frame bottom on the table)
  static constexpr double kRootDxLo = 0.07, kRootDxHi = 0.09;  // root x = table x + U[lo, hi]
  static constexpr double kRootDyRange = 0.01;                 // root y = table y + U[-r, r]
  static constexpr double kYawHi = -1.5707963267948966;        // yaw U[-pi/2 - 0.25, -pi/2]
  static constexpr double kYawLo = kYawHi - 0.25;
  static constexpr double kFrameOffsetY = 0.22;                // frame body offset in the root frame (yaw -90 deg)
  static constexpr double kPostRadius = 0.03, kPostHalfZ = 0.295;   // frame posts (0.3 in RS; 5 mm off the table)
  static constexpr double kLatchPostX = 0.045, kHingeX = 0.555;     // post x in the frame
  static constexpr double kPanelX = 0.30;                           // panel center x in the frame
  static constexpr double kPanelHalfX = 0.22, kPanelHalfY = 0.02, kPanelHalfZ = 0.29;
  static constexpr double kPanelMass = 2.43;                        // kg
  static constexpr double kHingeRangeHi = 0.4;                      // hinge range [0, 0.4] rad
  static constexpr double kHingeDamping = 0.1;
  static constexpr double kLatchX = -0.175, kLatchZ = -0.025;       // latch pivot relative to the panel center
  static constexpr double kLatchRange = 1.57;                       // latch range +-, rad
  static constexpr double kLatchStiffness = 1.0, kLatchFrictionLoss = 0.1;
  static constexpr double kLatchMass = 0.1;                          // kg
  static constexpr double kHandleX = 0.075, kHandleY = -0.10;       // handle bar center in the latch frame
  static constexpr double kHandleHalfX = 0.075, kHandleHalfY = 0.015, kHandleHalfZ = 0.02;
  static constexpr double kHandleSiteX = 0.125;                     // handle site (x, kHandleY, 0) in the latch frame
  // Hook behind the panel that catches the latch-side post while the latch is not turned. Our primitive
  // hook clears the post once |latch| > ~1.13 rad (RS estimate: 1.1-1.2).
  static constexpr double kHookX = -0.05, kHookY = 0.05;
  static constexpr double kHookHalfX = 0.04, kHookHalfY = 0.0125, kHookHalfZ = 0.0125;
  static constexpr double kSuccessAngle = 0.3;                      // success: hinge angle > 0.3 rad
  static constexpr double kReachWeight = 0.25, kLatchWeight = 0.25;
};

// PickPlace (RS pick_place.py, bins_arena.xml): a source bin and a target bin with 4 compartments.
struct BinsGeometry {
  static constexpr double kBin1X = 0.10, kBin1Y = -0.25;  // source bin body
  static constexpr double kBin2X = 0.10, kBin2Y = 0.28;   // target bin body
  static constexpr double kBinZ = 0.80;                   // bin body z; floor top = kBinZ + kFloorHalfZ
  static constexpr double kFloorHalfX = 0.2, kFloorHalfY = 0.25, kFloorHalfZ = 0.02;
  static constexpr double kFloorTopZ = kBinZ + kFloorHalfZ;  // 0.82
  static constexpr double kWallHalfT = 0.01, kWallHalfZ = 0.05;  // walls span z 0.80-0.90
  static constexpr double kFriction[3] = {1, 0.005, 0.0001};
  // Compartment id i (robosuite object_to_id; language labels are per task): x in (kCompX[i], +0.195), y in (kCompY[i], +0.245), z in (0.80, 0.90).
  static constexpr double kCompX[4] = {-0.095, 0.100, -0.095, 0.100};
  static constexpr double kCompY[4] = {0.035, 0.035, 0.280, 0.280};
  static constexpr double kCompSizeX = 0.195, kCompSizeY = 0.245;
  static constexpr double kInBinZLo = 0.80, kInBinZHi = 0.90;
  // Compartment centers the reward's hover term (and PSL's oracle) use: x0 + 0.0975, y0 + 0.1225, z 0.80.
  static constexpr double kHoverHalfX = 0.0975, kHoverHalfY = 0.1225;  // bin_size / 4
  static constexpr double kLiftTargetZ = kBinZ + 0.25;                 // r_lift target height, m
  // Objects are placed in bin 1 with x = kBin1X + U[-0.145 + r, 0.145 - r], y = kBin1Y + U[-0.195 + r, 0.195 - r].
  static constexpr double kPlaceHalfX = 0.145, kPlaceHalfY = 0.195;
};

// One PickPlace object as a primitive stand-in of its mesh's bounding box, centered at the body origin.
struct PickObjectSpec {
  const char* name;          // canonical name and MJCF prefix: "milk", "bread", "cereal", "can"
  bool cylinder;             // cylinder (can) or box
  double half[3];            // box half sizes, or {radius, radius, half height} for the cylinder, m
  double density;            // kg/m^3
  double bottom_z;           // robosuite's bottom site z (init: origin z = 0.80 - bottom_z), m
  double radius;             // horizontal radius for non-overlapping placement, m
  int default_bin;           // compartment id of its single-object task
};
inline constexpr PickObjectSpec kMilk{"milk", false, {0.020, 0.020, 0.072}, 100, -0.085, 0.025, 0};
inline constexpr PickObjectSpec kBread{"bread", false, {0.024, 0.020, 0.024}, 50, -0.045, 0.030, 1};
inline constexpr PickObjectSpec kCereal{"cereal", false, {0.050, 0.015, 0.075}, 150, -0.100, 0.040, 2};
inline constexpr PickObjectSpec kCan{"can", true, {0.025, 0.025, 0.040}, 100, -0.060, 0.025, 3};
// Contact parameters of every PickPlace object (RS objects/*.xml).
struct PickObjectContact {
  static constexpr const char* kAttrs =
      "friction=\"0.95 0.3 0.1\" condim=\"4\" solref=\"0.001 1\" solimp=\"0.998 0.998 0.001\"";
  static constexpr double kJointDamping = 0.0005;
};

// NutAssembly (RS nut_assembly.py, pegs_arena.xml, square-nut.xml, round-nut.xml).
struct PegsGeometry {
  static constexpr double kTableTopZ = 0.82, kTableSize = 0.8, kTableThickness = 0.05;
  static constexpr double kPegZ = 0.85, kPegHalfZ = 0.10;          // pegs span z 0.75-0.95
  static constexpr double kSquarePegX = 0.23, kSquarePegY = 0.10, kSquarePegHalf = 0.016;  // peg1 (gold)
  static constexpr double kRoundPegX = 0.23, kRoundPegY = -0.10, kRoundPegRadius = 0.02;   // peg2 (silver)
  static constexpr double kOnPegXY = 0.03;                          // |x - peg_x|, |y - peg_y| < 0.03
  static constexpr double kOnPegZ = kTableTopZ + 0.05;              // nut origin z < 0.87
  static constexpr double kLiftTargetZ = 0.795 + 0.2;               // table body z + 0.2
  // Nut reset: x U[-0.115, -0.11]; square y U[0.11, 0.225], round y U[-0.225, -0.11]; z 0.89; yaw U[0, 2pi).
  static constexpr double kNutXLo = -0.115, kNutXHi = -0.11;
  static constexpr double kSquareNutYLo = 0.11, kSquareNutYHi = 0.225;
  static constexpr double kRoundNutYLo = -0.225, kRoundNutYHi = -0.11;
  static constexpr double kNutInitZ = 0.89;
};
struct NutGeometry {
  static constexpr double kBarHalfZ = 0.01;                          // every nut part is 2 cm tall
  // Square nut: two bars along y at x = +-kSquareSide, two along x at y = +-kSquareSide.
  static constexpr double kSquareSide = 0.03325;
  static constexpr double kSquareBarA[3] = {0.0105, 0.04375, kBarHalfZ};   // at x = +-side
  static constexpr double kSquareBarB[3] = {0.03125, 0.0105, kBarHalfZ};   // at y = +-side
  static constexpr double kSquareHandleX = 0.054;
  // Round nut: 8 tangent boxes on a ring.
  static constexpr double kRingRadius = 0.04245;
  static constexpr double kRingBox[3] = {0.01125, 0.0225, kBarHalfZ};
  static constexpr double kRoundHandleX = 0.06;
  static constexpr double kHandleHalf[3] = {0.02525, 0.015875, kBarHalfZ};
  static constexpr double kDensity = 100;
  static constexpr double kFriction[3] = {0.95, 0.3, 0.1};  // sliding, torsional, rolling
  static constexpr double kSolref[2] = {0.02, 1};            // time constant (s), damping ratio
};

// robosuite's staged-reward multipliers for PickPlace and NutAssembly.
struct StagedMultipliers {
  static constexpr double kReach = 0.1, kGrasp = 0.35, kLift = 0.5, kHover = 0.7;
};

}  // namespace envs::robosuite
