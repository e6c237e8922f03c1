#include "harness/report/setting.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "harness/grid/grid.h"
#include "methods/method.h"

namespace harness {
namespace {

using Json = nlohmann::json;

constexpr char kNone[] = "—";

// params[key] as text ("0.1", "25", "true", "linear(1.0,0.1,500000)"); nullopt when the method lacks the key.
std::optional<std::string> Param(const Json& config, const std::string& key) {
  if (!config.contains("params") || !config["params"].is_object() || !config["params"].contains(key))
    return std::nullopt;
  const Json& v = config["params"][key];
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<int64_t>());
  if (v.is_number()) return fmt::format("{}", v.get<double>());
  return v.dump();
}

std::string ParamOr(const Json& config, const std::string& key, const std::string& otherwise) {
  return Param(config, key).value_or(otherwise);
}

// The learner's input is the method's own `<method>.obs` key (psl.obs, e2e.obs).
std::optional<std::string> ObservationKey(const Json& c) {
  const std::string key = c.value("method", "") + ".obs";
  return Param(c, key) ? std::optional<std::string>(key) : std::nullopt;
}

std::string Observation(const Json& c) {
  const std::optional<std::string> key = ObservationKey(c);
  if (!key) return fmt::format("{} (no learner)", kNone);
  const std::string obs = *Param(c, *key);
  if (obs.rfind("state", 0) == 0) return obs + " (state vector)";
  const std::string size = ParamOr(c, "rl.image_size", "?");
  return fmt::format("{} ({}x{} pixels, {} frames)", obs, size, size, ParamOr(c, "rl.frame_stack", "?"));
}

std::string Poses(const Json& c) {
  const std::optional<std::string> pose = Param(c, "seq.pose");
  if (!pose) return kNone;
  std::string out = *pose == "oracle" ? "oracle (sim state)"
                    : *pose == "vision" ? "vision (RGB-D + segmentation)"
                                        : *pose;
  const std::string sigma = ParamOr(c, "seq.pose_noise_sigma", "0");
  if (sigma != "0") out += fmt::format(", noise sigma {} m", sigma);
  return out;
}

std::string PlannerName(const std::string& planner) {
  if (planner == "aitstar") return "AIT*";
  if (planner == "rrtconnect") return "RRT-Connect";
  return planner;
}

std::string MotionPlanning(const Json& c) {
  if (const std::optional<std::string> on = Param(c, "seq.motion_plan")) {
    if (*on == "false") return "none (jumps to the IK goal)";
    return fmt::format("{} {} s, collision {}", PlannerName(ParamOr(c, "seq.planner", "?")),
                       ParamOr(c, "seq.plan_time", "?"), ParamOr(c, "seq.collision", "?"));
  }
  if (const std::optional<std::string> planner = Param(c, "tamp.planner"))
    return fmt::format("{} {} s, collision sim", PlannerName(*planner), ParamOr(c, "tamp.motion_time_s", "?"));
  return kNone;
}

std::string Execution(const Json& c) {
  if (const std::optional<std::string> exec = Param(c, "seq.exec")) {
    std::string place = Param(c, "seq.place") == "held" ? ", place pre-pose from the held object" : "";
    if (const std::string dz = ParamOr(c, "seq.place_dz", "0"); dz != "0")
      place += fmt::format(", place pre-pose height {}{} m", dz[0] == '-' ? "" : "+", dz);
    if (*exec == "teleport") return "teleport (joints set)" + place;
    if (*exec == "track") return "track (joint controller)" + place;
    return *exec + place;
  }
  if (const std::optional<std::string> step = Param(c, "tamp.track_step_rad"))
    return fmt::format("track (joint targets, {} rad per step)", *step);
  return kNone;
}

// The method's own action repeat key (psl.action_repeat, e2e.action_repeat); 1 when it has none.
std::string ActionRepeat(const Json& c) {
  const std::string method = c.value("method", "");
  return ParamOr(c, method + ".action_repeat", "1");
}

// What the learner changes from DrQ-v2 as published: "" or ", LayerNorm Q heads, actor every 2 updates".
std::string LearnerChanges(const Json& c) {
  std::string out;
  if (ParamOr(c, "rl.critic_layernorm", "false") == "true") out += ", LayerNorm Q heads";
  if (const std::string every = ParamOr(c, "rl.actor_update_every", "1"); every != "1")
    out += fmt::format(", actor every {} updates", every);
  if (const std::string reg = ParamOr(c, "rl.actor_preact_reg", "0"); reg != "0")
    out += fmt::format(", actor pre-activation penalty {}", reg);
  return out;
}

// "DrQ-v2", or for raps its raps.learner, said to differ from the paper's RAPS learner (DreamerV2).
std::string LearnerName(const Json& c) {
  const std::optional<std::string> raps = Param(c, "raps.learner");
  if (!raps) return "DrQ-v2";
  return fmt::format("{} over the flat RAPS action (raps.learner {}; the paper's RAPS learner is DreamerV2, not "
                     "this)", *raps == "drqv2" ? "DrQ-v2" : *raps, *raps);
}

std::string Learner(const Json& c) {
  if (!Param(c, "rl.hidden_dim")) return fmt::format("{} (no learner)", kNone);
  return fmt::format("{}: hidden {}, batch {}, lr {}, 1 update per {} agent steps{}, action repeat {}, device {}",
                     LearnerName(c), ParamOr(c, "rl.hidden_dim", "?"), ParamOr(c, "rl.batch_size", "?"), ParamOr(c, "rl.lr", "?"),
                     ParamOr(c, "rl.update_every_steps", "?"), LearnerChanges(c), ActionRepeat(c),
                     ParamOr(c, "rl.device", "?"));
}

// The episode length when a method does not run PSL's horizon: its `<method>.horizon` (e2e's benchmark horizon;
// 0 = PSL's) or `<method>.horizon_scale` (scripted, saycan; 1 = PSL's).
std::string EpisodeLength(const Json& c) {
  const std::string method = c.value("method", "");
  if (const std::optional<std::string> h = Param(c, method + ".horizon"); h && *h != "0")
    return fmt::format(", episodes of {} env steps", *h);
  if (const std::optional<std::string> x = Param(c, method + ".horizon_scale"); x && *x != "1")
    return fmt::format(", episodes of {}x PSL's horizon", *x);
  return "";
}

std::string Budget(const Json& c, bool learns) {
  if (!c.contains("budget") || !c["budget"].is_object()) return "?";
  const Json& b = c["budget"];
  auto number = [&](const char* key) { return b.contains(key) ? b[key].dump() : std::string("?"); };
  const std::string name = b.value("name", "?");
  if (!learns)
    return fmt::format("{}: {} evaluation episodes, no training{}", name, number("eval_episodes"), EpisodeLength(c));
  return fmt::format("{}: {} training episodes, {} evaluation episodes every {}{}", name, number("train_episodes"),
                     number("eval_episodes"), number("eval_every"), EpisodeLength(c));
}

std::string Exploration(const Json& c) {
  const std::optional<std::string> schedule = Param(c, "rl.stddev_schedule");
  if (!schedule) return kNone;
  std::string out = fmt::format("std {} over agent steps, after {} uniform-random steps", *schedule,
                                ParamOr(c, "rl.num_expl_steps", "?"));
  if (const std::optional<std::string> p = Param(c, "raps.expl_prob"))
    out += fmt::format("; RAPS: a uniformly random primitive with probability {}, args noise std {}", *p,
                       ParamOr(c, "raps.expl_noise", "?"));
  return out;
}

// The values of one field over a method's cells, each once, in order.
struct Values {
  std::vector<std::string> seen;
  void Add(const std::string& v) {
    if (std::find(seen.begin(), seen.end(), v) == seen.end()) seen.push_back(v);
  }
  std::string Text() const { return fmt::format("{}", fmt::join(seen, " | ")); }
};

struct Collected {
  std::string method;
  Values observation, poses, motion_planning, execution, learner, budget, exploration;
  std::set<uint64_t> seeds;
};

MethodSetting Finish(const Collected& c) {
  MethodSetting s;
  s.method = c.method;
  s.observation = c.observation.Text();
  s.poses = c.poses.Text();
  s.motion_planning = c.motion_planning.Text();
  s.execution = c.execution.Text();
  s.learner = c.learner.Text();
  s.budget = c.budget.Text();
  s.exploration = c.exploration.Text();
  s.seeds = fmt::format("{} ({})", c.seeds.size(), fmt::join(c.seeds, ", "));
  return s;
}

}  // namespace

std::vector<MethodSetting> DescribeSettings(const std::vector<nlohmann::json>& configs) {
  std::vector<Collected> by_method;
  for (const Json& stored : configs) {
    if (!stored.is_object() || !stored.contains("method") || !stored["method"].is_string()) continue;
    const std::string method = stored["method"].get<std::string>();
    auto it = std::find_if(by_method.begin(), by_method.end(), [&](const Collected& m) { return m.method == method; });
    if (it == by_method.end()) it = by_method.insert(by_method.end(), Collected{method});
    const methods::MethodInfo* info = methods::FindMethod(method);
    // A stored config leaves the keys added later out at their default: read every value the cell ran with.
    Json c = stored;
    if (info && c.contains("params")) c["params"] = CompleteParams(c["params"], info->params);
    it->observation.Add(Observation(c));
    it->poses.Add(Poses(c));
    it->motion_planning.Add(MotionPlanning(c));
    it->execution.Add(Execution(c));
    it->learner.Add(Learner(c));
    it->budget.Add(Budget(c, info == nullptr || info->learns));
    it->exploration.Add(Exploration(c));
    if (c.contains("seed") && c["seed"].is_number_integer() && c["seed"].get<int64_t>() >= 0)
      it->seeds.insert(c["seed"].get<uint64_t>());
  }
  std::vector<MethodSetting> out;
  for (const Collected& c : by_method) out.push_back(Finish(c));
  return out;
}

void MarkPaperMethods(const std::set<std::string>& paper_methods, std::vector<MethodSetting>* settings) {
  for (MethodSetting& s : *settings) s.in_paper = paper_methods.count(s.method) > 0;
}

const MethodSetting& PaperSetting() {
  static const MethodSetting paper = [] {
    MethodSetting s;
    s.method = "the paper (PSL)";
    s.observation = "wrist (84x84 pixels, 3 frames)";
    s.poses = "vision (SAM segmentation + depth)";
    s.motion_planning = "AIT*";
    s.execution = "the planned path (the official code teleports while training)";
    s.learner = "DrQ-v2: hidden 1024, batch 256, lr 0.0001, 1 update per 2 agent steps, action repeat 1";
    s.budget = "10K training episodes, 10 evaluation episodes per point";
    s.exploration = "std linear(1.0,0.1,500000) over agent steps, after 2000 uniform-random steps";
    s.seeds = "7";
    return s;
  }();
  return paper;
}

std::string SettingFields(const MethodSetting& s) {
  return fmt::format("observation {}; poses {}; motion planning {}; execution {}; learner {}; budget {}; "
                     "exploration {}; seeds {}",
                     s.observation, s.poses, s.motion_planning, s.execution, s.learner, s.budget, s.exploration,
                     s.seeds);
}

std::string SettingLine(const MethodSetting& s) {
  if (!s.in_paper)
    return fmt::format("setting of {} (not in the paper: a reference row of ours): {}", s.method, SettingFields(s));
  return fmt::format("setting of {}: {}", s.method, SettingFields(s));
}

}  // namespace harness
