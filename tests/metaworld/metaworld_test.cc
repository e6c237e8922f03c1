// The Meta-World suite (envs/metaworld/README.md): reward pieces against hand-computed values, the 50 fixed goals,
// success tests at hand-set states, every task through the Env (timing, action space, determinism, hand bounds)
// and bad input.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <set>

#include "envs/core/model_builder.h"
#include "envs/core/mujoco_env.h"
#include "envs/core/mujoco_util.h"
#include "envs/core/robot.h"
#include "envs/metaworld/metaworld_tasks.h"
#include "envs/registry.h"

namespace envs::metaworld {
namespace {

TEST(MetaWorldRewardPieces, ToleranceLongTailMatchesHandComputedValues) {
  EXPECT_DOUBLE_EQ(Tolerance(0.5, 0.0, 1.0, 0.2), 1.0);
  EXPECT_DOUBLE_EQ(Tolerance(1.0, 0.0, 1.0, 0.2), 1.0);                 // bounds are inclusive
  EXPECT_NEAR(Tolerance(1.2, 0.0, 1.0, 0.2), 0.1, 1e-12);               // one margin out: 1 / (9 + 1)
  EXPECT_NEAR(Tolerance(1.1, 0.0, 1.0, 0.2), 1.0 / 3.25, 1e-12);        // half a margin: 1 / (1.5^2 + 1)
  EXPECT_NEAR(Tolerance(-0.1, 0.0, 1.0, 0.1), 0.1, 1e-12);              // below the lower bound
  EXPECT_DOUBLE_EQ(Tolerance(1.01, 0.0, 1.0, 0.0), 0.0);                // margin 0: hard
  EXPECT_DOUBLE_EQ(Tolerance(0.02, 0.015, 0.02, 0.0), 1.0);
}

TEST(MetaWorldRewardPieces, HamacherAndQuatReward) {
  EXPECT_DOUBLE_EQ(Hamacher(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(Hamacher(1, 0.3), 0.3);
  EXPECT_NEAR(Hamacher(0.5, 0.5), 1.0 / 3.0, 1e-12);  // 0.25 / 0.75
  EXPECT_DOUBLE_EQ(Hamacher(0.4, 0), 0.0);
  const Eigen::Vector4d ideal(1, 0, 0, 0);
  EXPECT_DOUBLE_EQ(QuatReward(ideal, ideal), 1.0);
  EXPECT_NEAR(QuatReward(Eigen::Vector4d(0.8, 0, 0, 0), ideal), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(QuatReward(Eigen::Vector4d(0.5, 0, 0, 0), ideal), 0.0);
}

TEST(MetaWorldRewardPieces, SnapXToHandOnlyWithinTheHalfLength) {
  const Eigen::Vector3d hand(0.1, 0.5, 0.2);
  EXPECT_DOUBLE_EQ(SnapXToHand({0.105, 0.6, 0.0}, hand, 0.01).x(), 0.1);
  EXPECT_DOUBLE_EQ(SnapXToHand({0.115, 0.6, 0.0}, hand, 0.01).x(), 0.115);
}

TEST(MetaWorldGoals, SeedIsFnv1aOfTheName) {
  EXPECT_EQ(GoalSeed(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(GoalSeed("a"), 0xaf63dc4c8601ec8cull);
}

TEST(MetaWorldGoals, FiftyDistinctGoalsInsideTheBoxSameEveryTime) {
  for (const std::string& name : MetaWorldTaskNames()) {
    auto a = MakeMetaWorldTask(name);
    auto b = MakeMetaWorldTask(name);
    const auto& ga = dynamic_cast<MetaWorldTask&>(*a).goals();
    const auto& gb = dynamic_cast<MetaWorldTask&>(*b).goals();
    const MetaWorldSpec& spec = dynamic_cast<MetaWorldTask&>(*a).spec();
    ASSERT_EQ(ga.size(), 50u) << name;
    std::set<std::vector<double>> distinct;
    for (size_t i = 0; i < ga.size(); ++i) {
      EXPECT_TRUE(ga[i] == gb[i]) << name << " goal " << i;
      const Eigen::VectorXd lo = spec.goals.lo.cwiseMin(spec.goals.hi), hi = spec.goals.lo.cwiseMax(spec.goals.hi);
      EXPECT_TRUE((ga[i].array() >= lo.array()).all() && (ga[i].array() <= hi.array()).all()) << name << " " << i;
      distinct.insert(std::vector<double>(ga[i].data(), ga[i].data() + ga[i].size()));
    }
    EXPECT_EQ(distinct.size(), 50u) << name;
  }
}

TEST(MetaWorldGoals, WrenchAndPegAtLeastTenCentimetresApart) {
  for (const char* name : {"MW-Assembly", "MW-Disassemble"}) {
    auto task = MakeMetaWorldTask(name);
    for (const auto& g : dynamic_cast<MetaWorldTask&>(*task).goals())
      EXPECT_GE(std::hypot(g[0] - g[3], g[1] - g[4]), 0.1) << name;
  }
}

// A Meta-World task with the Sawyer, compiled and driven without the Env, for hand-set states.
class MwScene {
 public:
  MwScene(const std::string& name, int goal) : task_(MakeMetaWorldTask(name, goal)) {
    const std::unique_ptr<Robot> robot = MakeRobot("sawyer");
    model_ = CompileMjcf(AssembleMjcf(*task_, *robot, name), name);
    data_ = DataPtr(mj_makeData(model_.get()));
    info_ = task_->Info();
    task_->Bind(model_.get(), &info_);
    const RobotSpec& spec = robot->spec();
    mj_resetData(model_.get(), data_.get());
    for (size_t k = 0; k < spec.arm_joints.size(); ++k)
      data_->qpos[model_->jnt_qposadr[RequireId(model_.get(), mjOBJ_JOINT, spec.arm_joints[k])]] = spec.init_qpos[k];
    Rng rng(7);
    task_->InitializeEpisode(model_.get(), data_.get(), &rng);
    mj_forward(model_.get(), data_.get());
  }
  void SetFree(const char* joint, const Eigen::Vector3d& pos, const Eigen::Vector4d& quat) {
    SetFreeJoint(model_.get(), data_.get(), RequireId(model_.get(), mjOBJ_JOINT, joint), pos, quat);
    mj_forward(model_.get(), data_.get());
  }
  void SetJoint(const char* joint, double q) {
    data_->qpos[model_->jnt_qposadr[RequireId(model_.get(), mjOBJ_JOINT, joint)]] = q;
    mj_forward(model_.get(), data_.get());
  }
  Eigen::Vector3d Pos(int type, const char* name) const {
    const int id = RequireId(model_.get(), type, name);
    return Eigen::Map<const Eigen::Vector3d>((type == mjOBJ_SITE ? data_->site_xpos : data_->xpos) + 3 * id);
  }
  Eigen::Vector3d PegTop() const { return Pos(mjOBJ_SITE, "peg_top"); }
  bool Success() const { return task_->Success(model_.get(), data_.get()); }
  double Reward() const { return task_->Reward(model_.get(), data_.get()); }
  const MetaWorldTask& task() const { return dynamic_cast<const MetaWorldTask&>(*task_); }

 private:
  std::unique_ptr<Task> task_;
  ModelPtr model_;
  DataPtr data_;
  TaskInfo info_;
};

const Eigen::Vector4d kWrenchQuat(1, 0, 0, 1);

TEST(MetaWorldSuccess, AssemblyNeedsTheRingWithinTwoCentimetresOfThePegAndBelowItsTop) {
  MwScene s("MW-Assembly", 3);
  const Eigen::Vector3d top = s.PegTop();
  EXPECT_NEAR((top - s.task().goal_vector().tail<3>()).norm(), 0, 1e-9);
  s.SetFree("wrench_joint", top + Eigen::Vector3d(0.019, 0, -0.01), kWrenchQuat);
  EXPECT_TRUE(s.Success());
  EXPECT_DOUBLE_EQ(s.Reward(), 10.0);
  s.SetFree("wrench_joint", top + Eigen::Vector3d(0.021, 0, -0.01), kWrenchQuat);
  EXPECT_FALSE(s.Success());
  s.SetFree("wrench_joint", top + Eigen::Vector3d(0, 0, 0.01), kWrenchQuat);
  EXPECT_FALSE(s.Success());
  EXPECT_LT(s.Reward(), 10.0);
}

TEST(MetaWorldSuccess, DisassembleNeedsTheHandleFifteenCentimetresUp) {
  MwScene s("MW-Disassemble", 5);
  const Eigen::Vector3d start = s.task().goal_vector().head<3>();
  EXPECT_FALSE(s.Success());
  s.SetFree("wrench_joint", start + Eigen::Vector3d(0, 0, 0.149), kWrenchQuat);
  EXPECT_FALSE(s.Success());
  s.SetFree("wrench_joint", start + Eigen::Vector3d(0, 0, 0.151), kWrenchQuat);
  EXPECT_TRUE(s.Success());
  EXPECT_DOUBLE_EQ(s.Reward(), 10.0);
}

TEST(MetaWorldSuccess, HammerNeedsTheNailNineCentimetresInAndTenOnlyAboveFive) {
  MwScene s("MW-Hammer", 0);
  s.SetJoint("nail_slide", 0.089);
  EXPECT_FALSE(s.Success());
  s.SetJoint("nail_slide", 0.091);
  EXPECT_TRUE(s.Success());
  // The hammer still on the table far from the nail: the shaped reward stays below 5, so no 10.
  EXPECT_LT(s.Reward(), 5.0);
}

TEST(MetaWorldSuccess, BinPickNeedsTheCubeWithinFiveCentimetresOfTheBlueBinOrigin) {
  MwScene s("MW-BinPick", 11);
  EXPECT_FALSE(s.Success());
  s.SetFree("cube_joint", {0.12, 0.7, 0.03}, {1, 0, 0, 0});
  EXPECT_TRUE(s.Success());
  EXPECT_DOUBLE_EQ(s.Reward(), 10.0);
  s.SetFree("cube_joint", {0.165, 0.7, 0.03}, {1, 0, 0, 0});  // 5.4 cm away
  EXPECT_FALSE(s.Success());
}

TEST(MetaWorldSuccess, ResetSettlesTheHandAtItsStartWithTheFingersDown) {
  for (const std::string& name : MetaWorldTaskNames()) {
    MwScene s(name, 0);
    EXPECT_LT((s.Pos(mjOBJ_BODY, "sawyer_hand") - s.task().spec().hand_init).norm(), 0.01) << name;
    const Eigen::Vector3d tip = s.Pos(mjOBJ_SITE, "sawyer_grip_site");
    EXPECT_NEAR(tip.z(), s.task().spec().hand_init.z() - 0.045, 0.01) << name;
  }
}

class MetaWorldEnv : public ::testing::TestWithParam<std::string> {};

TEST_P(MetaWorldEnv, TimingActionSpaceAndRobot) {
  auto env = MakeEnv(GetParam());
  const TaskInfo& t = env->task();
  EXPECT_EQ(t.suite, "metaworld");
  EXPECT_EQ(t.horizon, 200);
  EXPECT_EQ(t.action_dim, 4);
  EXPECT_EQ(t.action_repeat, 2);
  EXPECT_EQ(t.physics_substeps, 5);
  EXPECT_DOUBLE_EQ(t.physics_timestep_s, 0.0025);
  EXPECT_DOUBLE_EQ(env->model()->opt.timestep, 0.0025);
  EXPECT_EQ(env->robot().name, "sawyer");
  EXPECT_EQ(env->robot().controller, "mocap_xyz");
  EXPECT_EQ(env->robot().arm_dof(), 7);
  EXPECT_GE(env->robot().mocap_body_id, 0);
  for (const char* cam : {"agentview", "eye_in_hand", "gripperPOVpos", "gripperPOVneg", "topview"})
    EXPECT_GE(mj_name2id(env->model(), mjOBJ_CAMERA, cam), 0) << cam;
}

TEST_P(MetaWorldEnv, SameSeedSameGoalAndTrajectory) {
  auto a = MakeEnv(GetParam());
  auto b = MakeEnv(GetParam());
  a->Reset(42);
  b->Reset(42);
  Rng rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int t = 0; t < 10; ++t) {
    Eigen::VectorXd act(4);
    for (int k = 0; k < 4; ++k) act[k] = u(rng);
    const StepResult ra = a->Step(act), rb = b->Step(act);
    EXPECT_EQ(ra.obs.ee_pos_w, rb.obs.ee_pos_w);
    EXPECT_EQ(ra.reward, rb.reward);
  }
  for (size_t o = 0; o < a->GetState().objects.size(); ++o)
    EXPECT_EQ(a->GetState().objects[o].pos_w, b->GetState().objects[o].pos_w);
}

TEST_P(MetaWorldEnv, HandStopsAtTheTasksLowerBoundAndMovesOneCentimetrePerStep) {
  auto env = MakeEnv(GetParam());
  env->Reset(3);
  const int mocap = env->model()->body_mocapid[env->robot().mocap_body_id];
  const auto mocap_z = [&] { return env->data()->mocap_pos[3 * mocap + 2]; };
  const double z0 = mocap_z();
  Eigen::VectorXd up(4);
  up << 0, 0, 1, -1;
  env->Step(up);
  EXPECT_NEAR(mocap_z() - z0, 0.01, 1e-12);  // the mocap moves 1 cm per unit action; the hand follows it
  Eigen::VectorXd hold(4);
  hold << 0, 0, 0, -1;
  for (int t = 0; t < 10; ++t) env->Step(hold);
  EXPECT_NEAR(env->data()->xpos[3 * env->robot().hand_body_id + 2], mocap_z(), 0.003);
  Eigen::VectorXd down(4);
  down << 0, 0, -1, -1;
  Obs obs;
  for (int t = 0; t < 40; ++t) obs = env->Step(down).obs;
  const double low = GetParam() == "MW-BinPick" ? 0.07 : 0.05;  // hand body z; the tips are 4.5 cm lower
  EXPECT_GT(obs.ee_pos_w.z(), low - 0.045 - 0.006);
  EXPECT_EQ(env->sim_warnings(), 0);
}

// The wrist cameras look over the table with the image upright (world up = image up) and see the fingertips
// centred left-right: gripperPOVneg (12 cm above gripperPOVpos) below the image centre, the other two (1.5 cm
// below the tips) above it.
TEST_P(MetaWorldEnv, WristCamerasAreUprightAndSeeTheFingertips) {
  auto env = MakeEnv(GetParam());
  env->Reset(5);
  const int grip = env->robot().ee_site_id;
  const Eigen::Vector3d tip = Eigen::Map<const Eigen::Vector3d>(env->data()->site_xpos + 3 * grip);
  for (const std::string camera : {"eye_in_hand", "gripperPOVpos", "gripperPOVneg"}) {
    SCOPED_TRACE(camera);
    const Frame f = env->Render({camera, 64, 48, /*rgb=*/true});
    const Eigen::Matrix3d R = f.T_world_cam.rotation();  // columns: image right, image down, forward (world)
    EXPECT_LT(R.col(1).z(), -0.9);  // image down is world down
    EXPECT_GT(R.col(2).y(), 0.9);   // looking along +y, over the table
    EXPECT_GT(R.col(0).x(), 0.99);  // image right is world +x
    const Eigen::Vector3d p_cam = f.T_world_cam.inverse() * tip;
    ASSERT_GT(p_cam.z(), 0);
    const Eigen::Vector3d uv = f.K * (p_cam / p_cam.z());
    EXPECT_NEAR(uv.x(), 32, 3);
    if (camera == "gripperPOVneg") {
      EXPECT_GT(uv.y(), 24);
      EXPECT_LT(uv.y(), 48);
    } else {
      EXPECT_GT(uv.y(), 0);
      EXPECT_LT(uv.y(), 24);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllTasks, MetaWorldEnv, ::testing::ValuesIn(MetaWorldTaskNames()), [](const auto& info) {
  std::string name = info.param;
  name.erase(std::remove(name.begin(), name.end(), '-'), name.end());
  return name;
});

TEST(MetaWorldBadInput, GoalIndexOutsideZeroToFortyNine) {
  for (int goal : {50, -2, 1000}) {
    try {
      MakeMetaWorldTask("MW-Hammer", goal);
      ADD_FAILURE() << "goal " << goal << " accepted";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("MW-Hammer"), std::string::npos) << what;
      EXPECT_NE(what.find("outside 0-49"), std::string::npos) << what;
    }
  }
  EXPECT_NO_THROW(MakeMetaWorldTask("MW-Hammer", 0));
  EXPECT_NO_THROW(MakeMetaWorldTask("MW-Hammer", 49));
}

// The registry's task option "@goal=N" builds the task with that fixed goal: every episode, whatever its seed.
TEST(MetaWorldBadInput, GoalOptionFixesTheGoalAndOutOfRangeThrows) {
  const auto fixed = envs::MakeEnv("MW-Hammer@goal=7");
  const auto direct = envs::MakeMujocoEnv(MakeMetaWorldTask("MW-Hammer", 7));
  for (uint64_t seed : {3, 11}) {
    fixed->Reset(seed);
    direct->Reset(seed + 1);
    EXPECT_EQ(fixed->GetState().objects[0].pos_w, direct->GetState().objects[0].pos_w) << seed;
  }
  EXPECT_TRUE(envs::HasTask("MW-Hammer@goal=49"));
  EXPECT_FALSE(envs::HasTask("MW-Hammer@goal=50"));
  for (const char* bad : {"MW-Hammer@goal=50", "MW-Hammer@goal=", "MW-Hammer@goals=1", "RS-Lift@goal=1"}) {
    try {
      envs::MakeEnvFactory(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

TEST(MetaWorldBadInput, UnknownTaskNamesTheValidOnes) {
  try {
    MakeMetaWorldTask("MW-Basketball");
    ADD_FAILURE() << "unknown task accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("MW-Basketball"), std::string::npos) << what;
    EXPECT_NE(what.find("MW-Assembly, MW-BinPick, MW-Disassemble, MW-Hammer"), std::string::npos) << what;
  }
  try {
    MakeEnv("MW-Asembly");
    ADD_FAILURE() << "unknown task accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'MW-Assembly'"), std::string::npos) << e.what();
  }
}

TEST(MetaWorldRegistry, FourTasksRegisteredNextToRobosuite) {
  for (const std::string& name : MetaWorldTaskNames()) EXPECT_TRUE(HasTask(name)) << name;
  EXPECT_EQ(MetaWorldTaskNames().size(), 4u);
}

}  // namespace
}  // namespace envs::metaworld
