#include "envs/core/sawyer.h"

#include <fmt/format.h>

namespace envs {
namespace {

using namespace sawyer;

constexpr const char* kJointNames[kArmDof] = {"sawyer_j0", "sawyer_j1", "sawyer_j2", "sawyer_j3",
                                              "sawyer_j4", "sawyer_j5", "sawyer_j6"};

// Arm joints at reset: the hand at (0, 0.6, 0.2) with the fingers down (solved once with envs/core/ik.h; the
// tasks then move the mocap to their own start and let the arm settle, as Meta-World's reset does).
constexpr double kInitQpos[kArmDof] = {1.70448, -0.863155, -0.617682, 1.63034, 0.476537, 0.95887, 2.66764};

// The gripper (Meta-World's "hand" frame: x along the fingers toward the tips, y the closing axis). Each claw is a
// box with a pad box 3 mm further in; the fingertip sites sit at the claws' far ends. The claw bodies are placed
// so that the shifted joints (left 0..0.03 open at 0.03, right -0.04..0 open at -0.04) put the claws at y +-0.05
// when open, as Meta-World's l_close = 0 / r_close = 0. The wrist cameras (Meta-World's positions, 15 cm behind
// the fingers) look along the hand's y (world +y, over the table) pitched 15 deg toward the fingertips, with the
// image up along -x (world up): upright images, unlike the fork's quat (-1, -1.3, 0, 0), which rolls them 90 deg here.
constexpr const char* kHandXml = R"(
<body name="sawyer_hand" pos="0 0 0.12" quat="-1 0 1 0">
  <inertial pos="-0.03 0 0" mass="0.1" diaginertia="1e-4 1e-4 1e-4"/>
  <camera name="eye_in_hand" mode="fixed" pos="0.06 -0.15 0" xyaxes="0 0 1 -0.965926 0.258819 0" fovy="90"/>
  <camera name="gripperPOVpos" mode="fixed" pos="0.06 -0.15 0" xyaxes="0 0 1 -0.965926 0.258819 0" fovy="90"/>
  <camera name="gripperPOVneg" mode="fixed" pos="-0.06 -0.15 0" xyaxes="0 0 1 -0.965926 0.258819 0" fovy="90"/>
  <site name="sawyer_grip_site" pos="0.045 0 0" size="0.005" rgba="1 0 0 0" group="3"/>
  <geom name="sawyer_rail" type="box" pos="-0.05 0 0" size="0.005 0.055 0.005" rgba="0.5 0.5 0.5 1"/>
  <body name="sawyer_right_claw" pos="0 -0.01 0">
    <inertial pos="0 0 0" mass="0.02" diaginertia="1e-5 1e-5 1e-5"/>
    <joint name="sawyer_right_finger_joint" type="slide" axis="0 1 0" range="-0.04 0" damping="1000" armature="100"/>
    <geom name="sawyer_right_claw_collision" class="sawyer_claw" rgba="1 1 1 1"/>
    <site name="sawyer_right_tip" pos="0.045 0 0" size="0.006" rgba="1 0 0 0" group="3"/>
    <body name="sawyer_right_pad" pos="0 0.003 0">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-6 1e-6 1e-6"/>
      <geom name="sawyer_right_pad_collision" class="sawyer_pad" rgba="1 1 1 1"/>
    </body>
  </body>
  <body name="sawyer_left_claw" pos="0 0.02 0">
    <inertial pos="0 0 0" mass="0.02" diaginertia="1e-5 1e-5 1e-5"/>
    <joint name="sawyer_left_finger_joint" type="slide" axis="0 1 0" range="0 0.03" damping="1000" armature="100"/>
    <geom name="sawyer_left_claw_collision" class="sawyer_claw" rgba="0 1 1 1"/>
    <site name="sawyer_left_tip" pos="0.045 0 0" size="0.006" rgba="1 0 0 0" group="3"/>
    <body name="sawyer_left_pad" pos="0 -0.003 0">
      <inertial pos="0 0 0" mass="0.01" diaginertia="1e-6 1e-6 1e-6"/>
      <geom name="sawyer_left_pad_collision" class="sawyer_pad" rgba="0 1 1 1"/>
    </body>
  </body>
</body>)";

// Pedestal, base and the 7 links with Meta-World's offsets and inertials; primitive stand-ins for the link meshes
// (visual only, like the meshes there), the gripper base as a colliding cylinder (the palm).
constexpr const char* kArmXml = R"(
    <body name="sawyer_base" pos="{x} {y} {z}" childclass="sawyer">
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <geom type="box" size="0.11 0.2 0.265" pos="-0.325 0 -0.38" rgba="0.2 0.2 0.2 1"/>
      <geom type="cylinder" size="0.18 0.31" pos="-0.02 0 -0.29" rgba="0.2 0.2 0.2 1"/>
      <geom type="cylinder" size="0.08 0.06" pos="0 0 0.06"/>
      <body name="sawyer_l0" pos="0 0 0.08">
        <inertial pos="0.024366 0.010969 0.14363" quat="0.894823 0.00899958 -0.170275 0.412573" mass="5.3213" diaginertia="0.0651588 0.0510944 0.0186218"/>
        <joint name="sawyer_j0" range="-3.0503 3.0503"/>
        <geom type="cylinder" size="0.075 0.1" pos="0 0 0.1"/>
        <geom type="capsule" size="0.06 0.04" pos="0.081 0.05 0.237" quat="0.5 -0.5 0.5 0.5"/>
        <body name="sawyer_head" pos="0 0 0.2965">
          <inertial pos="0.0053207 -2.6549e-05 0.1021" quat="0.999993 7.08405e-05 -0.00359857 -0.000626247" mass="1.5795" diaginertia="0.0118334 0.00827089 0.00496574"/>
          <geom type="cylinder" size="0.07 0.06" pos="0 0 0.09" class="sawyer_dark"/>
          <geom type="box" size="0.001 0.12 0.07" pos="0.075 0 0.1" class="sawyer_dark"/>
        </body>
        <body name="sawyer_l1" pos="0.081 0.05 0.237" quat="0.5 -0.5 0.5 0.5">
          <inertial pos="-0.0030849 -0.026811 0.092521" quat="0.424888 0.891987 0.132364 -0.0794296" mass="4.505" diaginertia="0.0224339 0.0221624 0.0097097"/>
          <joint name="sawyer_j1" range="-3.8 -0.5"/>
          <geom type="cylinder" size="0.065 0.07" pos="0 0 0.07"/>
          <geom type="capsule" size="0.06 0.03" pos="0 -0.09 0.1425" quat="0.707107 0.707107 0 0"/>
          <body name="sawyer_l2" pos="0 -0.14 0.1425" quat="0.707107 0.707107 0 0">
            <inertial pos="-0.00016044 -0.014967 0.13582" quat="0.707831 -0.0524761 0.0516007 0.702537" mass="1.745" diaginertia="0.0257928 0.025506 0.00292515"/>
            <joint name="sawyer_j2" range="-3.0426 3.0426"/>
            <geom type="cylinder" size="0.055 0.13" pos="0 0 0.13"/>
            <body name="sawyer_l3" pos="0 -0.042 0.26" quat="0.707107 -0.707107 0 0">
              <inertial pos="-0.0048135 -0.0281 -0.084154" quat="0.902999 0.385391 -0.0880901 0.168247" mass="2.5097" diaginertia="0.0102404 0.0096997 0.00369622"/>
              <joint name="sawyer_j3" range="-3.0439 3.0439"/>
              <geom type="cylinder" size="0.055 0.07" pos="0 -0.01 -0.06"/>
              <body name="sawyer_l4" pos="0 -0.125 -0.1265" quat="0.707107 0.707107 0 0">
                <inertial pos="-0.0018844 0.0069001 0.1341" quat="0.803612 0.031257 -0.0298334 0.593582" mass="1.1136" diaginertia="0.0136549 0.0135493 0.00127353"/>
                <joint name="sawyer_j4" range="-2.9761 2.9761"/>
                <geom type="cylinder" size="0.045 0.13" pos="0 0 0.13"/>
                <body name="sawyer_l5" pos="0 0.031 0.275" quat="0.707107 -0.707107 0 0">
                  <inertial pos="0.0061133 -0.023697 0.076416" quat="0.404076 0.9135 0.0473125 0.00158335" mass="1.5625" diaginertia="0.00474131 0.00422857 0.00190672"/>
                  <joint name="sawyer_j5" range="-2.9761 2.9761"/>
                  <geom type="cylinder" size="0.05 0.06" pos="0 -0.05 0.1" quat="0.707107 0.707107 0 0"/>
                  <body name="sawyer_l6" pos="0 -0.11 0.1053" quat="0.0616248 0.06163 -0.704416 0.704416">
                    <inertial pos="-8.0726e-06 0.0085838 -0.0049566" quat="0.479044 0.515636 -0.513069 0.491322" mass="0.3292" diaginertia="0.000360258 0.000311068 0.000214974"/>
                    <joint name="sawyer_j6" range="-4.7124 4.7124"/>
                    <geom type="cylinder" size="0.055 0.025" pos="0 0.015 -0.01"/>
                    <body name="sawyer_right_hand" pos="0 0 0.0245" quat="0.707107 0 0 0.707107">
                      <inertial pos="0 0 0.03" mass="0.05" diaginertia="1e-4 1e-4 1e-4"/>
                      <geom name="sawyer_palm_collision" class="sawyer_palm" type="cylinder" size="0.035 0.0375" pos="0 0 0.0375"/>
                      {hand}
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="sawyer_mocap" mocap="true" pos="0 0.6 0.2" quat="0.70710678 0 0.70710678 0"/>
)";

RobotSpec SawyerSpec() {
  RobotSpec s;
  s.name = kRobotName;
  s.root_body = kRootBody;
  s.hand_body = kHandBody;
  s.ee_site = kGripSite;
  s.wrist_camera = "eye_in_hand";
  s.arm_joints.assign(std::begin(kJointNames), std::end(kJointNames));
  s.mocap_body = kMocapBody;
  s.init_qpos.assign(std::begin(kInitQpos), std::end(kInitQpos));
  s.init_noise_sigma = 0;  // Meta-World randomizes only its objects and goals
  s.gripper.left_joint = "sawyer_left_finger_joint";
  s.gripper.right_joint = "sawyer_right_finger_joint";
  s.gripper.left_actuator = kLeftFingerActuator;
  s.gripper.right_actuator = kRightFingerActuator;
  s.gripper.left_pad = "sawyer_left_pad_collision";
  s.gripper.right_pad = "sawyer_right_pad_collision";
  s.gripper.left_open = 0.03;
  s.gripper.right_open = -0.04;
  s.gripper.direct = true;
  s.controllers = {ControllerKind::kMocapPosition, ControllerKind::kMocapPose};
  // Meta-World: the deltas add to the mocap's own position, 1 cm per unit action. The box is a fallback; every
  // Meta-World task sets its hand bounds (RobotPlacement::mocap_box_w).
  s.mocap.from_hand = false;
  s.mocap.max_delta_pos = kMocapStep;
  s.mocap.workspace_lo = Eigen::Vector3d(-0.5, 0.4, 0.05);
  s.mocap.workspace_hi = Eigen::Vector3d(0.5, 1.0, 0.5);
  return s;
}

class SawyerRobot final : public Robot {
 public:
  const RobotSpec& spec() const override { return spec_; }

  // Visual geoms by default (contype 0); the palm, claws and pads collide with the scene. Claws and pads carry
  // Meta-World's contact parameters (claw: solref 0.02, solimp 0.8 0.9; pad: friction 2 0.1 0.002, solref 0.01,
  // solimp 0.95 0.99); both with condim 4 and a 1 mm margin.
  std::string DefaultXml() const override {
    return R"(
    <default class="sawyer">
      <joint type="hinge" axis="0 0 1" damping="10" armature="0.001" limited="true"/>
      <geom contype="0" conaffinity="0" group="1" rgba="0.5 0.1 0.1 1"/>
      <default class="sawyer_dark"><geom rgba="0.2 0.2 0.2 1"/></default>
      <default class="sawyer_palm">
        <geom contype="2" conaffinity="1" condim="4" margin="0.001" solref="0.02 1" solimp="0.8 0.9 0.01" group="0"
              rgba="0.15 0.15 0.15 1"/>
      </default>
      <default class="sawyer_claw">
        <geom type="box" size="0.045 0.003 0.015" contype="2" conaffinity="1" condim="4" margin="0.001"
              solref="0.02 1" solimp="0.8 0.9 0.01" group="0"/>
      </default>
      <default class="sawyer_pad">
        <geom type="box" size="0.045 0.003 0.015" contype="2" conaffinity="1" condim="4" margin="0.001"
              friction="2 0.1 0.002" solref="0.01 1" solimp="0.95 0.99 0.01" group="0"/>
      </default>
    </default>
)";
  }

  std::string BodyXml(const Eigen::Vector3d& base_pos_w) const override {
    return fmt::format(kArmXml, fmt::arg("x", base_pos_w.x()), fmt::arg("y", base_pos_w.y()),
                       fmt::arg("z", base_pos_w.z()), fmt::arg("hand", kHandXml));
  }

  // Meta-World's finger servos (kp 400, ctrlrange [-1, 1], force kp (ctrl - q) on its unshifted joints) written as
  // affine servos on the shifted joints: the constant bias term restores the force for the same claw position.
  std::string ActuatorXml() const override {
    return R"(    <general name="sawyer_left_finger_act" joint="sawyer_left_finger_joint" ctrlrange="-1 1" gainprm="400" biastype="affine" biasprm="12 -400 0"/>
    <general name="sawyer_right_finger_act" joint="sawyer_right_finger_joint" ctrlrange="-1 1" gainprm="400" biastype="affine" biasprm="-16 -400 0"/>
)";
  }

  // The weld holds the hand at the mocap body's pose (identity relative pose, solref 0.02 as Meta-World's).
  std::string EqualityXml() const override {
    return R"(    <weld name="sawyer_mocap_weld" body1="sawyer_mocap" body2="sawyer_hand" relpose="0 0 0 1 0 0 0" solref="0.02 1"/>
)";
  }

 private:
  RobotSpec spec_ = SawyerSpec();
};

}  // namespace

std::unique_ptr<Robot> MakeSawyerRobot() { return std::make_unique<SawyerRobot>(); }

}  // namespace envs
