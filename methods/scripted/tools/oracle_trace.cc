// Diagnostic driver for the scripted oracle: runs the eval episodes of one task (the shared protocol's seeds,
// EvalEpisodeSeed(0, i)) and prints per-episode outcomes, optionally a per-step trace.
// Usage: oracle_trace TASK SCALE [first last] [--trace i] [--contacts]
// --contacts: with --trace, also print at each traced step the arm's reach (shoulder to wrist), the actuator
// controls (arm torques, clipped to 80 / 12 N m, then the fingers) and the robot's contacts (geom pairs).
// Each episode line ends with the largest joint 4 and its phase (an elbow past -0.47 rad is over-straightened).
#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

#include "envs/registry.h"
#include "methods/evaluation.h"
#include "methods/scripted/oracle_policy.h"
#include "methods/scripted/pick_place_script.h"

namespace {

// Reach, actuator controls and the contacts that involve a robot geom (bodies robot0_* / gripper0_*).
void PrintArmDetail(const mjModel* m, const mjData* d) {
  const auto name = [&](int g) {
    const char* n = mj_id2name(m, mjOBJ_GEOM, g);
    return n ? std::string(n) : fmt::format("{}#{}", mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]), g);
  };
  const auto robot = [&](int g) {
    const std::string body = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
    return body.rfind("robot0_", 0) == 0 || body.rfind("gripper0_", 0) == 0;
  };
  std::string out;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if (robot(c.geom1) || robot(c.geom2)) out += fmt::format(" [{} | {} {:.4f}]", name(c.geom1), name(c.geom2), c.dist);
  }
  std::string ctrl;
  for (int i = 0; i < m->nu; ++i) ctrl += fmt::format(" {:.1f}", d->ctrl[i]);
  // Shoulder (link2 origin) to wrist (link6 origin): the arm's reach in use (0.719 m at most, elbow straight).
  const auto pos = [&](const char* body) {
    const int b = mj_name2id(m, mjOBJ_BODY, body);
    return Eigen::Vector3d(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
  };
  const Eigen::Vector3d wrist = pos("robot0_link6");
  fmt::print("      reach={:.3f} wrist=({:.3f},{:.3f},{:.3f}) ctrl=[{}] contacts:{}\n", (wrist - pos("robot0_link2")).norm(),
             wrist.x(), wrist.y(), wrist.z(), ctrl, out.empty() ? " none" : out);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    fmt::print(stderr, "usage: oracle_trace TASK SCALE [first last] [--trace i] [--contacts]\n");
    return 2;
  }
  const std::string task = argv[1];
  const double scale = std::atof(argv[2]);
  int first = 0, last = 49, trace = -1;
  bool contacts = false;
  int a = 3;
  if (argc >= 5 && std::string(argv[3]) != "--trace") {
    first = std::atoi(argv[3]);
    last = std::atoi(argv[4]);
    a = 5;
  }
  for (; a < argc; ++a) {
    if (std::string(argv[a]) == "--trace" && a + 1 < argc) trace = std::atoi(argv[++a]);
    else if (std::string(argv[a]) == "--contacts") contacts = true;
  }
  auto env = envs::MakeEnv(task);
  int ok = 0, n = 0;
  for (int i = first; i <= last; ++i) {
    const uint64_t seed = methods::EvalEpisodeSeed(0, i);
    envs::Obs obs = env->Reset(seed);
    auto policy = methods::scripted::MakeOraclePolicy(*env, obs);
    auto* pp = dynamic_cast<methods::scripted::PickPlaceScript*>(policy.get());
    const int steps = static_cast<int>(std::ceil(env->task().horizon * scale));
    bool success = false;
    int first_success = -1;
    std::string last_phase;
    double max_elbow = -10;  // largest joint 4 over the episode (limit -0.0698; straight elbow near -0.47)
    std::string max_elbow_phase;
    for (int t = 0; t < steps; ++t) {
      const Eigen::VectorXd act = policy->Act(*env, obs);
      const envs::StepResult r = env->Step(act);
      obs = r.obs;
      if (r.success && first_success < 0) first_success = t;
      success = success || r.success;
      const std::string ph = pp ? pp->phase_name() : "";
      if (i == trace) {
        const envs::State s = env->GetState();
        std::string objs;
        for (size_t k = 0; k < s.objects.size(); ++k)
        {
          const Eigen::Matrix3d R = s.objects[k].quat_w.toRotationMatrix();
          objs += fmt::format(" o{}=({:.3f},{:.3f},{:.3f} y{:.2f} t{:.2f})", k, s.objects[k].pos_w.x(), s.objects[k].pos_w.y(),
                              s.objects[k].pos_w.z(), std::atan2(R(1, 0), R(0, 0)), std::acos(std::clamp(R(2, 2), -1.0, 1.0)));
        }
        std::string q;
        for (int j = 0; j < 7; ++j) q += fmt::format(" {:.2f}", obs.joint_pos[j]);
        std::string g;
        for (size_t k = 0; k < s.objects.size(); ++k) g += env->IsGrasped(static_cast<int>(k)) ? "G" : "-";
        std::string a;
        for (int k = 0; k < act.size(); ++k) a += fmt::format("{}{:.2f}", k ? " " : "", act[k]);
        fmt::print("t{:3d} {:8s} ee=({:.3f},{:.3f},{:.3f}) open={:.3f} {} {}{} q=[{}] a=[{}] r={:.3f} s={}\n", t, ph,
                   obs.ee_pos_w.x(), obs.ee_pos_w.y(), obs.ee_pos_w.z(), obs.gripper_opening, g, objs, "", q, a,
                   r.reward, r.success ? 1 : 0);
        if (contacts) PrintArmDetail(env->model(), env->data());
      }
      last_phase = ph;
      if (obs.joint_pos[3] > max_elbow) {
        max_elbow = obs.joint_pos[3];
        max_elbow_phase = ph;
      }
      if (r.terminated) {
        fmt::print("  terminated: {}\n", r.error);
        break;
      }
    }
    const envs::State s = env->GetState();
    std::string objs;
    for (size_t k = 0; k < s.objects.size(); ++k)
      objs += fmt::format(" o{}=({:.3f},{:.3f},{:.3f})", k, s.objects[k].pos_w.x(), s.objects[k].pos_w.y(), s.objects[k].pos_w.z());
    fmt::print("ep {:2d} seed {:20d} {} first@{} stages {} end {} {} final_success={} max_q4={:.2f}@{}\n", i, seed,
               success ? "OK  " : "FAIL", first_success, policy->stages_completed(), last_phase, objs, env->Success() ? 1 : 0,
               max_elbow, max_elbow_phase);
    ok += success ? 1 : 0;
    ++n;
  }
  fmt::print("{}: {}/{} at scale {}\n", task, ok, n, scale);
  return 0;
}
