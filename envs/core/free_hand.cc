#include "envs/core/free_hand.h"

#include <fmt/format.h>

namespace envs {
namespace {

using namespace free_hand;

constexpr const char* kJointNames[kArmDof] = {"hand0_x",   "hand0_y",     "hand0_z",
                                              "hand0_yaw", "hand0_pitch", "hand0_roll"};

// The hand (frame: z from the palm to the fingertips, origin at the grip site): a palm, the wrist camera, two
// sliding fingers with pads whose inner faces sit at the finger joint values. Finger and pad geometry copy the
// Panda gripper (panda.cc), with the pad centres at the grip site.
constexpr const char* kHandXml = R"(
<body name="hand0_hand" quat="0 1 0 0">
  <joint name="hand0_roll" axis="1 0 0" range="{tilt_lo} {tilt_hi}"/>
  <inertial pos="0 0 -0.06" mass="0.5" diaginertia="0.002 0.002 0.002"/>
  <geom name="hand0_palm_collision" class="free_hand_dark" type="box" size="0.025 0.06 0.02" pos="0 0 -0.0646"/>
  <camera name="eye_in_hand" mode="fixed" pos="0.05 0 -0.065" quat="0 0.707108 0.707108 0" fovy="75"/>
  <site name="hand0_grip_site" pos="0 0 0" size="0.005" rgba="1 0 0 0" group="3"/>
  <body name="hand0_left_finger" pos="0 0 -0.0446">
    <inertial pos="0 0.01 0.025" mass="0.1" diaginertia="0.001 0.001 0.001"/>
    <joint name="hand0_left_finger_joint" type="slide" axis="0 1 0" range="0 0.04" damping="100" armature="1"
           frictionloss="1"/>
    <geom name="hand0_left_finger_collision" type="box" size="0.01 0.006 0.0263" pos="0 0.014 0.0263"/>
    <geom name="hand0_left_pad_collision" class="free_hand_pad" pos="0 0.004 0.0446"/>
  </body>
  <body name="hand0_right_finger" pos="0 0 -0.0446">
    <inertial pos="0 -0.01 0.025" mass="0.1" diaginertia="0.001 0.001 0.001"/>
    <joint name="hand0_right_finger_joint" type="slide" axis="0 1 0" range="-0.04 0" damping="100" armature="1"
           frictionloss="1"/>
    <geom name="hand0_right_finger_collision" type="box" size="0.01 0.006 0.0263" pos="0 -0.014 0.0263"/>
    <geom name="hand0_right_pad_collision" class="free_hand_pad" pos="0 -0.004 0.0446"/>
  </body>
</body>)";

// Base, three slide links and two hinge links (light, geom-free), then the hand: the joint chain is
// x, y, z, yaw (world z), pitch (y), roll (x, in the hand), all meeting at the grip site.
constexpr const char* kChainXml = R"(
    <body name="hand0_base" pos="{x} {y} {z}" childclass="free_hand">
      <body name="hand0_x_link">
        <inertial pos="0 0 0" mass="0.01" diaginertia="1e-5 1e-5 1e-5"/>
        <joint name="hand0_x" type="slide" axis="1 0 0" range="{x_lo} {x_hi}"/>
        <body name="hand0_y_link">
          <inertial pos="0 0 0" mass="0.01" diaginertia="1e-5 1e-5 1e-5"/>
          <joint name="hand0_y" type="slide" axis="0 1 0" range="{y_lo} {y_hi}"/>
          <body name="hand0_z_link">
            <inertial pos="0 0 0" mass="0.01" diaginertia="1e-5 1e-5 1e-5"/>
            <joint name="hand0_z" type="slide" axis="0 0 1" range="{z_lo} {z_hi}"/>
            <body name="hand0_yaw_link">
              <inertial pos="0 0 0" mass="0.01" diaginertia="1e-5 1e-5 1e-5"/>
              <joint name="hand0_yaw" axis="0 0 1" range="{yaw_lo} {yaw_hi}"/>
              <body name="hand0_pitch_link">
                <inertial pos="0 0 0" mass="0.01" diaginertia="1e-5 1e-5 1e-5"/>
                <joint name="hand0_pitch" axis="0 1 0" range="{tilt_lo} {tilt_hi}"/>
                {hand}
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="hand0_mocap" mocap="true" pos="{x} {y} {z}" quat="0 1 0 0"/>
)";

RobotSpec FreeHandSpec() {
  RobotSpec s;
  s.name = kRobotName;
  s.root_body = kRootBody;
  s.hand_body = kHandBody;
  s.ee_site = kGripSite;
  s.wrist_camera = "eye_in_hand";
  s.arm_joints.assign(std::begin(kJointNames), std::end(kJointNames));
  s.mocap_body = kMocapBody;
  s.init_qpos.assign(kArmDof, 0.0);
  s.init_noise_sigma = 0.005;  // m and rad
  s.gripper.left_joint = "hand0_left_finger_joint";
  s.gripper.right_joint = "hand0_right_finger_joint";
  s.gripper.left_actuator = "hand0_left_finger_act";
  s.gripper.right_actuator = "hand0_right_finger_act";
  s.gripper.left_pad = "hand0_left_pad_collision";
  s.gripper.right_pad = "hand0_right_pad_collision";
  s.gripper.left_open = 0.04;
  s.gripper.right_open = -0.04;
  s.controllers = {ControllerKind::kMocapPose, ControllerKind::kMocapPosition};
  // The OSC's step sizes, so that one script drives either robot; the mocap stays inside the slides' travel.
  s.mocap.workspace_lo = Eigen::Vector3d(kSlideLo[0], kSlideLo[1], kSlideLo[2]);
  s.mocap.workspace_hi = Eigen::Vector3d(kSlideHi[0], kSlideHi[1], kSlideHi[2]);
  return s;
}

class FreeHandRobot final : public Robot {
 public:
  const RobotSpec& spec() const override { return spec_; }

  std::string DefaultXml() const override {
    return R"(
    <default class="free_hand">
      <joint type="hinge" damping="1" limited="true"/>
      <geom contype="2" conaffinity="1" condim="3" friction="1 0.005 0.0001" rgba="0.95 0.95 0.95 1"/>
      <default class="free_hand_dark"><geom rgba="0.2 0.2 0.22 1"/></default>
      <default class="free_hand_pad">
        <geom type="box" size="0.008 0.004 0.008" condim="4" friction="2 0.05 0.0001" solref="0.01 1"
              solimp="0.95 0.99 0.001" priority="1" rgba="0.1 0.1 0.1 1"/>
      </default>
    </default>
)";
  }

  std::string BodyXml(const Eigen::Vector3d& base_pos_w) const override {
    const std::string hand = fmt::format(kHandXml, fmt::arg("tilt_lo", -kTiltRange), fmt::arg("tilt_hi", kTiltRange));
    return fmt::format(kChainXml, fmt::arg("x", base_pos_w.x()), fmt::arg("y", base_pos_w.y()),
                       fmt::arg("z", base_pos_w.z()), fmt::arg("x_lo", kSlideLo[0]), fmt::arg("x_hi", kSlideHi[0]),
                       fmt::arg("y_lo", kSlideLo[1]), fmt::arg("y_hi", kSlideHi[1]), fmt::arg("z_lo", kSlideLo[2]),
                       fmt::arg("z_hi", kSlideHi[2]), fmt::arg("yaw_lo", -kYawRange), fmt::arg("yaw_hi", kYawRange),
                       fmt::arg("tilt_lo", -kTiltRange), fmt::arg("tilt_hi", kTiltRange), fmt::arg("hand", hand));
  }

  std::string ActuatorXml() const override {
    return R"(    <position name="hand0_left_finger_act" joint="hand0_left_finger_joint" kp="1000" ctrlrange="0 0.04" forcerange="-20 20"/>
    <position name="hand0_right_finger_act" joint="hand0_right_finger_joint" kp="1000" ctrlrange="-0.04 0" forcerange="-20 20"/>
)";
  }

  // The weld holds the hand at the mocap body's pose (identity relative pose: both frames agree at zero joints).
  std::string EqualityXml() const override {
    return R"(    <weld name="hand0_mocap_weld" body1="hand0_mocap" body2="hand0_hand" relpose="0 0 0 1 0 0 0" solref="0.02 1"/>
)";
  }

 private:
  RobotSpec spec_ = FreeHandSpec();
};

}  // namespace

std::unique_ptr<Robot> MakeFreeHandRobot() { return std::make_unique<FreeHandRobot>(); }

}  // namespace envs
