// `psl-harness bench env --task T [--steps N] [--frames F] [--seed S] [--profile] [--json]`: env steps/s without
// rendering (uniform random actions, Step calls only), raw mj_step/s on the same model replaying the env's own
// states and controls (the physics limit: 25 mj_step per env step), their ratio, and render frames/s for 84x84
// wrist RGB and 128x128 agentview RGB-D. --profile replays the states once more with MuJoCo's timers on and
// prints the cost per mj_step by pipeline stage, contacts per step by geom-type pair and solver iterations.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <chrono>
#include <map>
#include <nlohmann/json.hpp>
#include <random>

#include "envs/core/mujoco_env.h"
#include "envs/core/table_cube_task.h"
#include "harness/api/errors.h"
#include "harness/bench/bench.h"

namespace harness::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct EnvBenchOptions {
  std::string task;
  int steps = 1000;
  int frames = 200;
  uint64_t seed = 0;
  bool json = false;
  bool profile = false;
};

// The physics state at the start of one env step, to replay with raw mj_step: joints, controls, applied forces
// (the Sawyer's gravity compensation) and mocap poses (its hand weld's target).
struct Snapshot {
  std::vector<double> qpos, qvel, ctrl, warmstart, qfrc_applied, mocap_pos, mocap_quat;
};

Snapshot Take(const mjModel* m, const mjData* d) {
  return {{d->qpos, d->qpos + m->nq},
          {d->qvel, d->qvel + m->nv},
          {d->ctrl, d->ctrl + m->nu},
          {d->qacc_warmstart, d->qacc_warmstart + m->nv},
          {d->qfrc_applied, d->qfrc_applied + m->nv},
          {d->mocap_pos, d->mocap_pos + 3 * m->nmocap},
          {d->mocap_quat, d->mocap_quat + 4 * m->nmocap}};
}

// Env steps with random actions; resets at the horizon (reset time excluded). Records each step's start state.
double TimeEnvSteps(envs::Env* env, const EnvBenchOptions& o, std::vector<Snapshot>* snapshots, int* warnings) {
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd a(env->task().action_dim);
  const int horizon = env->task().horizon > 0 ? env->task().horizon : 50;
  double seconds = 0;
  env->Reset(o.seed);
  for (int t = 0; t < o.steps; ++t) {
    if (t > 0 && t % horizon == 0) {
      *warnings += env->sim_warnings();
      env->Reset(o.seed + t);
    }
    for (int i = 0; i < a.size(); ++i) a[i] = u(rng);
    snapshots->push_back(Take(env->model(), env->data()));
    const auto t0 = Clock::now();
    const envs::StepResult r = env->Step(a);
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    // The mocap target is set once at the start of a step (Meta-World's Sawyer): replay with the one it used.
    const mjData* d = env->data();
    std::copy(d->mocap_pos, d->mocap_pos + 3 * env->model()->nmocap, snapshots->back().mocap_pos.begin());
    std::copy(d->mocap_quat, d->mocap_quat + 4 * env->model()->nmocap, snapshots->back().mocap_quat.begin());
    if (r.terminated) throw std::runtime_error(fmt::format("bench env: episode terminated: {}", r.error));
  }
  *warnings += env->sim_warnings();
  return seconds;
}

void Restore(const mjModel* m, const Snapshot& s, mjData* d) {
  mj_resetData(m, d);
  std::copy(s.qpos.begin(), s.qpos.end(), d->qpos);
  std::copy(s.qvel.begin(), s.qvel.end(), d->qvel);
  std::copy(s.ctrl.begin(), s.ctrl.end(), d->ctrl);
  std::copy(s.warmstart.begin(), s.warmstart.end(), d->qacc_warmstart);
  std::copy(s.qfrc_applied.begin(), s.qfrc_applied.end(), d->qfrc_applied);
  std::copy(s.mocap_pos.begin(), s.mocap_pos.end(), d->mocap_pos);
  std::copy(s.mocap_quat.begin(), s.mocap_quat.end(), d->mocap_quat);
}

// The env step's raw mj_steps (robosuite: 25) per snapshot with the snapshot's controls held (the last substep's torques of the previous
// step) and its solver warm start: the same model, states and contacts as the env run.
double TimeRawPhysics(const mjModel* m, const std::vector<Snapshot>& snapshots, int substeps) {
  mjData* d = mj_makeData(m);
  double seconds = 0;
  for (const Snapshot& s : snapshots) {
    Restore(m, s, d);
    const auto t0 = Clock::now();
    for (int k = 0; k < substeps; ++k) mj_step(m, d);
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  mj_deleteData(d);
  return seconds;
}

std::string GeomTypeName(int type) {
  static const char* names[] = {"plane", "hfield", "sphere", "capsule", "ellipsoid", "cylinder", "box", "mesh"};
  return type >= 0 && type < 8 ? names[type] : std::to_string(type);
}

std::string BodyName(const mjModel* m, int body) {
  const char* name = mj_id2name(m, mjOBJ_BODY, body);
  return name ? name : fmt::format("body{}", body);
}

double MicrosecondsNow() { return std::chrono::duration<double, std::micro>(Clock::now().time_since_epoch()).count(); }

// Sums over profiled mj_steps: MuJoCo stage timers (us) and contact / constraint counts.
struct PhysicsProfile {
  std::vector<double> timer_us = std::vector<double>(mjNTIMER, 0.0);
  std::map<std::string, double> contacts_by_types, contacts_by_bodies;  // "box-plane", "world-square_nut"
  double contacts = 0, rows = 0, iterations = 0, steps = 0;

  void CountStep(const mjModel* m, const mjData* d) {
    contacts += d->ncon;
    rows += d->nefc;
    iterations += d->solver_iter;
    steps += 1;
    for (int c = 0; c < d->ncon; ++c) {
      const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
      contacts_by_types[GeomTypeName(m->geom_type[g1]) + "-" + GeomTypeName(m->geom_type[g2])] += 1;
      contacts_by_bodies[BodyName(m, m->geom_bodyid[g1]) + "-" + BodyName(m, m->geom_bodyid[g2])] += 1;
    }
  }

  nlohmann::json PerStep() const {
    nlohmann::json out = {{"contacts_per_step", contacts / steps}, {"constraint_rows_per_step", rows / steps},
                          {"solver_iterations_per_step", iterations / steps}};
    const std::pair<const char*, int> stages[] = {
        {"step", mjTIMER_STEP},
        {"position", mjTIMER_POSITION},
        {"kinematics", mjTIMER_POS_KINEMATICS},
        {"inertia", mjTIMER_POS_INERTIA},
        {"collision", mjTIMER_POS_COLLISION},
        {"make_constraints", mjTIMER_POS_MAKE},
        {"project_constraints", mjTIMER_POS_PROJECT},
        {"velocity", mjTIMER_VELOCITY},
        {"actuation", mjTIMER_ACTUATION},
        {"acceleration", mjTIMER_ACCELERATION},
        {"constraint_solver", mjTIMER_CONSTRAINT}};
    for (const auto& [name, id] : stages) out["us_per_step"][name] = timer_us[id] / steps;
    for (const auto& [k, v] : contacts_by_types) out["contacts_per_step_by_geom_types"][k] = v / steps;
    for (const auto& [k, v] : contacts_by_bodies) out["contacts_per_step_by_bodies"][k] = v / steps;
    return out;
  }
};

// The raw replay once more with mjcb_time set, so that mjData.timer accumulates per stage (us); means per mj_step.
nlohmann::json ProfileRawPhysics(const mjModel* m, const std::vector<Snapshot>& snapshots, int substeps) {
  const mjfTime previous = mjcb_time;
  mjcb_time = MicrosecondsNow;
  mjData* d = mj_makeData(m);
  PhysicsProfile profile;
  for (const Snapshot& s : snapshots) {
    Restore(m, s, d);  // mj_resetData also zeroes the timers
    for (int k = 0; k < substeps; ++k) {
      mj_step(m, d);
      profile.CountStep(m, d);
    }
    for (int i = 0; i < mjNTIMER; ++i) profile.timer_us[i] += d->timer[i].duration;
  }
  mj_deleteData(d);
  mjcb_time = previous;
  return profile.PerStep();
}

double FramesPerSecond(envs::Env* env, const envs::CameraRequest& request, int frames) {
  env->Render(request);  // warm-up: GL context and shader compilation
  const auto t0 = Clock::now();
  for (int i = 0; i < frames; ++i) env->Render(request);
  return frames / std::chrono::duration<double>(Clock::now() - t0).count();
}

void PrintProfile(const nlohmann::json& p) {
  fmt::print("  profile per mj_step (MuJoCo timers, us; stages nest: position = kinematics + inertia + collision + "
             "make + project)\n");
  for (const auto& [stage, us] : p["us_per_step"].items()) fmt::print("    {:<22} {:8.2f}\n", stage, us.get<double>());
  fmt::print("    contacts {:.2f}, constraint rows {:.1f}, solver iterations {:.2f} per step\n",
             p["contacts_per_step"].get<double>(), p["constraint_rows_per_step"].get<double>(),
             p["solver_iterations_per_step"].get<double>());
  for (const char* key : {"contacts_per_step_by_geom_types", "contacts_per_step_by_bodies"}) {
    if (!p.contains(key)) continue;
    fmt::print("    {}:\n", key);
    for (const auto& [pair, n] : p[key].items()) fmt::print("      {:<40} {:8.2f}\n", pair, n.get<double>());
  }
}

void RunEnvBench(const EnvBenchOptions& o) {
  std::unique_ptr<envs::Env> env;
  try {
    env = envs::MakeEnvOrCoreTask(o.task);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  std::vector<Snapshot> snapshots;
  snapshots.reserve(o.steps);
  int warnings = 0;
  const double env_s = TimeEnvSteps(env.get(), o, &snapshots, &warnings);
  const int substeps = env->task().physics_substeps;
  const double raw_s = TimeRawPhysics(env->model(), snapshots, substeps);
  const double wrist_fps = FramesPerSecond(env.get(), {"eye_in_hand", 84, 84, true, false, false}, o.frames);
  const double rgbd_fps = FramesPerSecond(env.get(), {"agentview", 128, 128, true, true, false}, o.frames);
  const double raw_steps_per_s = o.steps * substeps / raw_s;
  nlohmann::json out = {{"task", o.task},
                        {"env_steps", o.steps},
                        {"substeps_per_env_step", substeps},
                        {"env_steps_per_s", o.steps / env_s},
                        {"raw_mj_steps_per_s", raw_steps_per_s},
                        {"raw_env_equivalent_steps_per_s", raw_steps_per_s / substeps},
                        {"env_over_raw_cost_ratio", env_s / raw_s},
                        {"sim_warnings", warnings},
                        {"render_fps_wrist_rgb_84", wrist_fps},
                        {"render_fps_agentview_rgbd_128", rgbd_fps}};
  if (o.profile) out["profile"] = ProfileRawPhysics(env->model(), snapshots, substeps);
  if (o.json) {
    fmt::print("{}\n", out.dump(2));
    return;
  }
  fmt::print("task {}: {} env steps (random actions, no rendering), {} substeps of {} s each\n", o.task, o.steps,
             substeps, env->task().physics_timestep_s);
  fmt::print("  env steps/s                 {:10.1f}\n", o.steps / env_s);
  fmt::print("  raw mj_step/s (same states) {:10.1f}  (= {:.1f} env steps/s of physics alone)\n", raw_steps_per_s,
             raw_steps_per_s / substeps);
  fmt::print("  env / raw cost per env step {:10.3f}\n", env_s / raw_s);
  fmt::print("  MuJoCo warnings in the run  {:10d}\n", warnings);
  fmt::print("  render fps, 84x84 eye_in_hand RGB      {:8.1f}\n", wrist_fps);
  fmt::print("  render fps, 128x128 agentview RGB-D    {:8.1f}\n", rgbd_fps);
  if (o.profile) PrintProfile(out["profile"]);
}

}  // namespace

void AddBenchEnvCommand(CLI::App& bench) {
  auto opts = std::make_shared<EnvBenchOptions>();
  CLI::App* cmd = bench.add_subcommand("env", "env steps/s vs raw mj_step/s, and render frames/s");
  cmd->add_option("--task", opts->task, "task name (psl-harness list tasks, or Core-TableCube, Core-TableCube-FreeHand)")
      ->required();
  cmd->add_option("--steps", opts->steps, "env steps to time")->check(CLI::PositiveNumber);
  cmd->add_option("--frames", opts->frames, "frames per render benchmark")->check(CLI::PositiveNumber);
  cmd->add_option("--seed", opts->seed, "seed for resets and random actions");
  cmd->add_flag("--profile", opts->profile,
                "replay once more with MuJoCo's timers: cost per stage, contacts by geom pair, solver iterations");
  cmd->add_flag("--json", opts->json, "print JSON");
  cmd->callback([opts] { RunEnvBench(*opts); });
}

}  // namespace harness::cli
