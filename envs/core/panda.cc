#include "envs/core/panda.h"

#include <fmt/format.h>

namespace envs::panda {

std::string ArmJointName(int i) { return fmt::format("robot0_joint{}", i + 1); }
std::string ArmActuatorName(int i) { return fmt::format("robot0_torq_j{}", i + 1); }

std::string RobotDefaultXml() {
  // Arm joints: damping from panda_robot.py; frictionloss 0.1. Armature (5/(i+1)) is set per joint below.
  // Collision geoms: contype 2 / conaffinity 1 so robot parts never collide with each other.
  return R"(
    <default class="panda">
      <joint type="hinge" axis="0 0 1" frictionloss="0.1" limited="true"/>
      <geom contype="2" conaffinity="1" condim="3" friction="1 0.005 0.0001" rgba="0.95 0.95 0.95 1"/>
      <default class="panda_dark"><geom rgba="0.2 0.2 0.22 1"/></default>
      <default class="panda_pad">
        <geom type="box" size="0.008 0.004 0.008" condim="4" friction="2 0.05 0.0001" solref="0.01 1"
              solimp="0.95 0.99 0.001" priority="1" rgba="0.1 0.1 0.1 1"/>
      </default>
    </default>
)";
}

namespace {

// Arm links 1..7: body offsets of robosuite's Panda (envs/robosuite/README.md) with capsule shells of the real
// link sizes.
constexpr const char* kArmXml = R"(
      <body name="robot0_link0" pos="0 0 0" childclass="panda">
        <inertial pos="-0.03 0 0.07" mass="4" diaginertia="0.4 0.4 0.4"/>
        <geom name="robot0_link0_collision" type="cylinder" size="0.07 0.07" pos="-0.02 0 0.07"/>
        <body name="robot0_link1" pos="0 0 0.333">
          <inertial pos="0 0 -0.07" mass="3" diaginertia="0.3 0.3 0.3"/>
          <joint name="robot0_joint1" range="-2.8973 2.8973" damping="0.1" armature="5.0"/>
          <geom name="robot0_link1_collision" type="capsule" size="0.06" fromto="0 0 -0.2 0 0 -0.05"/>
          <body name="robot0_link2" pos="0 0 0" quat="0.7071068 -0.7071068 0 0">
            <inertial pos="0 -0.1 0" mass="3" diaginertia="0.3 0.3 0.3"/>
            <joint name="robot0_joint2" range="-1.7628 1.7628" damping="0.1" armature="2.5"/>
            <geom name="robot0_link2_collision0" type="capsule" size="0.06" fromto="0 0 -0.06 0 0 0.06"/>
            <geom name="robot0_link2_collision1" type="capsule" size="0.06" fromto="0 0 0 0 -0.2 0"/>
            <body name="robot0_link3" pos="0 -0.316 0" quat="0.7071068 0.7071068 0 0">
              <inertial pos="0.04 0 -0.05" mass="2" diaginertia="0.2 0.2 0.2"/>
              <joint name="robot0_joint3" range="-2.8973 2.8973" damping="0.1" armature="1.667"/>
              <geom name="robot0_link3_collision0" type="capsule" size="0.06" fromto="0 0 -0.15 0 0 -0.02"/>
              <geom name="robot0_link3_collision1" type="capsule" size="0.055" fromto="0 0 0 0.0825 0 0"/>
              <body name="robot0_link4" pos="0.0825 0 0" quat="0.7071068 0.7071068 0 0">
                <inertial pos="-0.04 0.05 0" mass="2" diaginertia="0.2 0.2 0.2"/>
                <joint name="robot0_joint4" range="-3.0718 -0.0698" damping="0.1" armature="1.25"/>
                <geom name="robot0_link4_collision0" type="capsule" size="0.055" fromto="0 0 -0.055 0 0 0.055"/>
                <geom name="robot0_link4_collision1" type="capsule" size="0.055" fromto="0 0 0 -0.0825 0.08 0"/>
                <body name="robot0_link5" pos="-0.0825 0.384 0" quat="0.7071068 -0.7071068 0 0">
                  <inertial pos="0 0 -0.15" mass="2" diaginertia="0.2 0.2 0.2"/>
                  <joint name="robot0_joint5" range="-2.8973 2.8973" damping="0.1" armature="1.0"/>
                  <geom name="robot0_link5_collision0" type="capsule" size="0.05" fromto="0 0 -0.30 0 0 -0.06"/>
                  <geom name="robot0_link5_collision1" type="capsule" size="0.04" fromto="0 0.07 -0.24 0 0.07 -0.09"/>
                  <body name="robot0_link6" pos="0 0 0" quat="0.7071068 0.7071068 0 0">
                    <inertial pos="0.06 0 0" mass="1.5" diaginertia="0.1 0.1 0.1"/>
                    <joint name="robot0_joint6" range="-0.0175 3.7525" damping="0.01" armature="0.833"/>
                    <geom name="robot0_link6_collision0" type="capsule" size="0.05" fromto="0 0 -0.05 0 0 0.03"/>
                    <geom name="robot0_link6_collision1" type="capsule" size="0.045" fromto="0 0 0 0.088 0 0"/>
                    <body name="robot0_link7" pos="0.088 0 0" quat="0.7071068 0.7071068 0 0">
                      <inertial pos="0 0 0.08" mass="0.5" diaginertia="0.05 0.05 0.05"/>
                      <joint name="robot0_joint7" range="-2.8973 2.8973" damping="0.01" armature="0.714"/>
                      <geom name="robot0_link7_collision" type="capsule" size="0.045" fromto="0 0 -0.04 0 0 0.085"/>
                      %HAND%
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
)";

// Hand (flange at 0.1065, turned -45 deg), gripper base, TCP site 0.097 below it, two sliding fingers with pads
// whose inner faces sit at the finger joint positions (so opening = q1 - q2).
constexpr const char* kHandXml = R"(
<body name="robot0_right_hand" pos="0 0 0.1065" quat="0.924 0 0 -0.383">
  <inertial pos="0 0 0.03" mass="0.5" diaginertia="0.01 0.01 0.01"/>
  <geom name="robot0_hand_collision" class="panda_dark" type="box" size="0.03 0.1 0.027" pos="0 0 0.027"/>
  <camera name="eye_in_hand" mode="fixed" pos="0.05 0 0" quat="0 0.707108 0.707108 0" fovy="75"/>
  <body name="gripper0_right_gripper" pos="0 0 0" quat="0.7071068 0 0 -0.7071068">
    <site name="gripper0_grip_site" pos="0 0 0.097" size="0.005" rgba="1 0 0 0" group="3"/>
    <body name="gripper0_leftfinger" pos="0 0 0.0524" quat="0.7071068 0 0 0.7071068">
      <inertial pos="0 0.01 0.025" mass="0.1" diaginertia="0.001 0.001 0.001"/>
      <joint name="gripper0_finger_joint1" type="slide" axis="0 1 0" range="0 0.04" damping="100" armature="1"
             frictionloss="1"/>
      <geom name="gripper0_finger1_collision" type="box" size="0.01 0.006 0.0263" pos="0 0.014 0.0263"/>
      <geom name="gripper0_finger1_pad_collision" class="panda_pad" pos="0 0.004 0.0446"/>
    </body>
    <body name="gripper0_rightfinger" pos="0 0 0.0524" quat="0.7071068 0 0 0.7071068">
      <inertial pos="0 -0.01 0.025" mass="0.1" diaginertia="0.001 0.001 0.001"/>
      <joint name="gripper0_finger_joint2" type="slide" axis="0 1 0" range="-0.04 0" damping="100" armature="1"
             frictionloss="1"/>
      <geom name="gripper0_finger2_collision" type="box" size="0.01 0.006 0.0263" pos="0 -0.014 0.0263"/>
      <geom name="gripper0_finger2_pad_collision" class="panda_pad" pos="0 -0.004 0.0446"/>
    </body>
  </body>
</body>)";

}  // namespace

std::string RobotBodyXml(const Eigen::Vector3d& base_pos_w) {
  std::string arm = kArmXml;
  arm.replace(arm.find("%HAND%"), 6, kHandXml);
  // Rethink mount (pedestal + controller box) relative to the robot base; static, part of the robot subtree.
  return fmt::format(R"(
    <body name="robot0_base" pos="{} {} {}" childclass="panda">
      <geom name="mount0_pedestal" class="panda_dark" type="cylinder" size="0.18 0.31" pos="-0.02 0 -0.29"/>
      <geom name="mount0_controller_box" class="panda_dark" type="box" size="0.11 0.2 0.265" pos="-0.325 0 -0.38"/>
      {}
    </body>
)",
                     base_pos_w.x(), base_pos_w.y(), base_pos_w.z(), arm);
}

std::string RobotActuatorXml() {
  std::string xml;
  for (int i = 0; i < kArmDof; ++i) {
    const double limit = i < 5 ? 80.0 : 12.0;  // N·m (j1-j5 / j6-j7)
    xml += fmt::format(R"(    <motor name="{}" joint="{}" ctrlrange="{} {}"/>
)",
                       ArmActuatorName(i), ArmJointName(i), -limit, limit);
  }
  xml += R"(    <position name="gripper0_finger1_act" joint="gripper0_finger_joint1" kp="1000" ctrlrange="0 0.04" forcerange="-20 20"/>
    <position name="gripper0_finger2_act" joint="gripper0_finger_joint2" kp="1000" ctrlrange="-0.04 0" forcerange="-20 20"/>
)";
  return xml;
}

}  // namespace envs::panda

namespace envs {
namespace {

RobotSpec PandaSpec() {
  RobotSpec s;
  s.name = panda::kRobotName;
  s.root_body = panda::kRootBody;
  s.hand_body = panda::kHandBody;
  s.ee_site = panda::kGripSite;
  s.wrist_camera = panda::kWristCamera;
  for (int i = 0; i < panda::kArmDof; ++i) {
    s.arm_joints.push_back(panda::ArmJointName(i));
    s.arm_motors.push_back(panda::ArmActuatorName(i));
  }
  s.init_qpos.assign(panda::kInitQpos.begin(), panda::kInitQpos.end());
  s.init_noise_sigma = panda::kInitNoiseSigma;
  s.gripper.left_joint = panda::kLeftFingerJoint;
  s.gripper.right_joint = panda::kRightFingerJoint;
  s.gripper.left_actuator = panda::kLeftFingerActuator;
  s.gripper.right_actuator = panda::kRightFingerActuator;
  s.gripper.left_pad = panda::kLeftPadGeom;
  s.gripper.right_pad = panda::kRightPadGeom;
  s.gripper.left_open = panda::kFingerOpen;
  s.gripper.right_open = -panda::kFingerOpen;
  s.controllers = {ControllerKind::kOscPose, ControllerKind::kJointTarget};
  return s;
}

class PandaRobot final : public Robot {
 public:
  const RobotSpec& spec() const override { return spec_; }
  std::string DefaultXml() const override { return panda::RobotDefaultXml(); }
  std::string BodyXml(const Eigen::Vector3d& base_pos_w) const override { return panda::RobotBodyXml(base_pos_w); }
  std::string ActuatorXml() const override { return panda::RobotActuatorXml(); }

 private:
  RobotSpec spec_ = PandaSpec();
};

}  // namespace

std::unique_ptr<Robot> MakePandaRobot() { return std::make_unique<PandaRobot>(); }

}  // namespace envs
