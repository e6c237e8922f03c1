// `psl-harness bench learn`: DrQ-v2 speed on this machine. Updates/s for the state and pixel variants at each
// batch size, acting steps/s, and the share of an update spent outside the network's forward/backward/Adam
// (replay sampling with stacking and augmentation, tensor building). Synthetic replay data; no env involved.
// With --peer: our update and the PyTorch one (methods/rl/bench/drqv2_peer.py) in alternating rounds.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "harness/api/errors.h"
#include "harness/bench/bench.h"
#include "harness/run/child_process.h"
#include "methods/rl/drqv2.h"
#include "methods/rl/replay.h"

namespace harness::cli {
namespace {

namespace rl = methods::rl;
using Clock = std::chrono::steady_clock;

struct LearnBenchOptions {
  bool json = false;
  int threads = 1;
  int hidden = rl::DrQV2Config{}.hidden_dim;
  int state_dim = 30;
  int action_dim = 7;
  int image = 84;
  int state_updates = 200;
  int pixel_updates = 2;
  bool skip_pixel = false;
  bool skip_state = false;
  bool critic_layernorm = rl::DrQV2Config{}.critic_layernorm;  // rl.critic_layernorm (both sides with --peer)
  std::string batches = "256,128";
  bool peer = false;         // alternate rounds with the PyTorch peer
  int peer_rounds = 3;       // rounds per side
  double peer_seconds = 5;   // timed seconds per round and side (state; pixel rounds time >= 2 updates too)
};

// A replay of random data shaped like `spec` (frames of random bytes, random-walk states).
void FillReplay(const rl::ObsSpec& spec, int action_dim, int steps, rl::ReplayBuffer* rb) {
  rl::Rng rng(1);
  std::normal_distribution<float> n;
  rl::Observation o{std::vector<float>(spec.state_dim), std::vector<uint8_t>(spec.frame_bytes())};
  for (int t = 0; t < steps; ++t) {
    for (auto& v : o.state) v = n(rng);
    for (auto& v : o.frame) v = static_cast<uint8_t>(rng());
    if (t % 50 == 0) {
      rb->AddFirst(o);
      continue;
    }
    std::vector<float> a(action_dim);
    for (auto& v : a) v = std::tanh(n(rng));
    rb->Add(a, n(rng), false, t % 50 == 49, o);
  }
}

// Times sample+update rounds after one warm-up round: at least `updates` of them and at least `seconds`.
nlohmann::json TimeUpdates(rl::DrQV2* agent, const rl::ReplayBuffer& rb, int batch, int pad, int updates,
                           double seconds = 0) {
  rl::Rng rng(2);
  rl::Batch b;
  double sample_s = 0, prep_s = 0, nn_s = 0;
  int i = 0;
  for (; i <= updates || sample_s + prep_s + nn_s < seconds; ++i) {
    const auto t0 = Clock::now();
    rb.Sample(batch, 3, 0.99, pad, &rng, &b);
    const auto t1 = Clock::now();
    const rl::Metrics m = agent->Update(b, 100000 + i);
    if (i == 0) continue;  // warm-up (allocator, oneDNN kernels, workspace)
    sample_s += std::chrono::duration<double>(t1 - t0).count();
    prep_s += m.at("time.update_prep_s");
    nn_s += m.at("time.update_nn_s");
  }
  updates = i - 1;
  const double total = sample_s + prep_s + nn_s;
  return {{"batch", batch},
          {"updates", updates},
          {"updates_per_s", updates / total},
          {"ms_per_update", 1e3 * total / updates},
          {"ms_sample_augment", 1e3 * sample_s / updates},
          {"ms_tensor_prep", 1e3 * prep_s / updates},
          {"ms_network", 1e3 * nn_s / updates},
          {"outside_network_share", (sample_s + prep_s) / total}};
}

double ActingStepsPerSecond(rl::DrQV2* agent, const rl::ObsSpec& spec, int iters) {
  std::vector<float> s(spec.state_dim, 0.1f);
  std::vector<uint8_t> px(spec.frame_bytes() * spec.frame_stack, 100);
  agent->Act(s.data(), px.data(), 100000, false);
  const auto t0 = Clock::now();
  for (int i = 0; i < iters; ++i) agent->Act(s.data(), px.data(), 100000 + i, false);
  return iters / std::chrono::duration<double>(Clock::now() - t0).count();
}

std::vector<int> ParseBatches(const std::string& text) {
  std::vector<int> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      out.push_back(std::stoi(item));
    } catch (const std::exception&) {
      throw UsageError(fmt::format("bench learn: --batches '{}': '{}' is not an integer", text, item));
    }
    if (out.back() < 1) throw UsageError(fmt::format("bench learn: --batches '{}': sizes must be >= 1", text));
  }
  return out;
}

rl::DrQV2Config BenchConfig(const LearnBenchOptions& o) {
  rl::DrQV2Config cfg;
  cfg.hidden_dim = o.hidden;
  cfg.threads = o.threads;
  cfg.num_expl_steps = 0;
  cfg.critic_layernorm = o.critic_layernorm;
  return cfg;
}

nlohmann::json BenchVariant(const LearnBenchOptions& o, const rl::ObsSpec& spec, int updates, int act_iters) {
  const rl::DrQV2Config cfg = BenchConfig(o);
  rl::DrQV2 agent(cfg, spec, o.action_dim, 0);
  rl::ReplayBuffer rb(spec, o.action_dim, 4000);
  FillReplay(spec, o.action_dim, spec.pixels() ? 300 : 4000, &rb);
  nlohmann::json v = {{"obs", spec.ToString()},
                      {"parameters", agent.parameter_count()},
                      {"device", agent.device_name()},
                      {"act_steps_per_s", ActingStepsPerSecond(&agent, spec, act_iters)},
                      {"by_batch", nlohmann::json::array()}};
  for (int batch : ParseBatches(o.batches))
    v["by_batch"].push_back(TimeUpdates(&agent, rb, batch, spec.pixels() ? cfg.augment_pad : 0, updates));
  return v;
}

// ---- --peer: the PyTorch update in alternating rounds ----

std::string PeerScript() { return std::string(PSL_SOURCE_DIR) + "/methods/rl/bench/drqv2_peer.py"; }

// Fails with the fix when the interpreter cannot import torch (Debian: python3-torch).
void CheckPeerAvailable() {
  std::string out;
  const int rc = RunChild({PythonInterpreter(), "-c", "import torch; print(torch.__version__)"}, {}, &out);
  if (rc != 0)
    throw UsageError(fmt::format(
        "bench learn --peer: {} cannot import torch; install it with `apt-get install -y python3-torch` "
        "(`make bench-peer` does), or point PSL_PYTHON at an interpreter that has it",
        PythonInterpreter()));
}

// One timed round of the peer with the same sizes; its JSON line (updates_per_s, ...).
nlohmann::json PeerRound(const LearnBenchOptions& o, const rl::ObsSpec& spec, int batch, double seconds) {
  std::vector<std::string> argv = {PythonInterpreter(), PeerScript(), "--json",
                                   "--mode", spec.pixels() ? "pixel" : "state",
                                   "--hidden", std::to_string(o.hidden), "--batch", std::to_string(batch),
                                   "--threads", std::to_string(o.threads), "--seconds", fmt::format("{}", seconds),
                                   "--action-dim", std::to_string(o.action_dim), "--min-updates",
                                   spec.pixels() ? "2" : "3"};
  if (o.critic_layernorm) argv.push_back("--critic-layernorm");
  if (spec.pixels()) {
    for (const auto& [k, v] : {std::pair{"--image", spec.height}, {"--channels", spec.channels},
                               {"--frame-stack", spec.frame_stack}}) {
      argv.push_back(k);
      argv.push_back(std::to_string(v));
    }
  } else {
    argv.push_back("--state-dim");
    argv.push_back(std::to_string(spec.state_dim));
  }
  std::string out;
  const int rc = RunChild(argv, {}, &out);
  if (rc != 0) throw std::runtime_error(fmt::format("bench learn --peer: {} exited with status {}", PeerScript(), rc));
  try {
    return nlohmann::json::parse(out.substr(out.rfind('{')));
  } catch (const std::exception&) {
    throw std::runtime_error(fmt::format("bench learn --peer: {} printed no JSON: '{}'", PeerScript(), out));
  }
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Our sample+update and the peer's update, alternating `peer_rounds` times each, for one variant and batch.
nlohmann::json PeerCompare(const LearnBenchOptions& o, const rl::ObsSpec& spec, int batch) {
  const rl::DrQV2Config cfg = BenchConfig(o);
  rl::DrQV2 agent(cfg, spec, o.action_dim, 0);
  rl::ReplayBuffer rb(spec, o.action_dim, 4000);
  FillReplay(spec, o.action_dim, spec.pixels() ? 300 : 4000, &rb);
  const int pad = spec.pixels() ? cfg.augment_pad : 0, min_updates = spec.pixels() ? 2 : 3;
  nlohmann::json rounds = nlohmann::json::array();
  std::vector<double> ours, theirs, ratios;
  for (int r = 0; r < o.peer_rounds; ++r) {
    const nlohmann::json a = TimeUpdates(&agent, rb, batch, pad, min_updates, o.peer_seconds);
    const nlohmann::json p = PeerRound(o, spec, batch, o.peer_seconds);
    ours.push_back(a["updates_per_s"].get<double>());
    theirs.push_back(p["updates_per_s"].get<double>());
    ratios.push_back(ours.back() / theirs.back());
    rounds.push_back({{"ours", a}, {"pytorch", p}, {"ratio", ratios.back()}});
  }
  return {{"obs", spec.ToString()}, {"batch", batch}, {"rounds", rounds},
          {"ours_median_updates_per_s", Median(ours)}, {"pytorch_median_updates_per_s", Median(theirs)},
          {"ratio_of_medians", Median(ours) / Median(theirs)},
          {"ratio_min", *std::min_element(ratios.begin(), ratios.end())},
          {"ratio_max", *std::max_element(ratios.begin(), ratios.end())},
          {"pytorch_version", rounds[0]["pytorch"].value("torch", "?")}};
}

void PrintPeerText(const nlohmann::json& r) {
  fmt::print("bench learn --peer: DrQ-v2 update, psl-harness (C++, MLP GEMM {}) vs PyTorch ({}), hidden {}{}, "
             "{} thread(s), {} alternating rounds each, OPENBLAS_CORETYPE={}\n",
             r["gemm"].get<std::string>(), r["peer_script"].get<std::string>(), r["hidden_dim"].get<int>(),
             r["critic_layernorm"].get<bool>() ? ", LayerNorm Q heads" : "", r["threads"].get<int>(),
             r["rounds"].get<int>(), r["openblas_coretype"].get<std::string>());
  fmt::print("{:<28} {:>6} {:>6} {:>12} {:>12} {:>7}\n", "variant", "batch", "round", "ours upd/s", "torch upd/s",
             "ratio");
  for (const auto& v : r["peer"]) {
    int i = 0;
    for (const auto& rd : v["rounds"])
      fmt::print("{:<28} {:>6} {:>6} {:>12.2f} {:>12.2f} {:>7.2f}\n", v["obs"].get<std::string>(),
                 v["batch"].get<int>(), ++i, rd["ours"]["updates_per_s"].get<double>(),
                 rd["pytorch"]["updates_per_s"].get<double>(), rd["ratio"].get<double>());
    fmt::print("{:<28} {:>6} {:>6} {:>12.2f} {:>12.2f} {:>7.2f}   (ratio of medians; rounds {:.2f}-{:.2f}, "
               "PyTorch {})\n",
               v["obs"].get<std::string>(), v["batch"].get<int>(), "median",
               v["ours_median_updates_per_s"].get<double>(), v["pytorch_median_updates_per_s"].get<double>(),
               v["ratio_of_medians"].get<double>(), v["ratio_min"].get<double>(), v["ratio_max"].get<double>(),
               v["pytorch_version"].get<std::string>());
  }
  fmt::print("ours: replay sampling (+ augmentation for pixels) and the update; PyTorch: the update (+ its "
             "grid_sample augmentation for pixels) on one fixed batch\n");
}

void RunPeer(const LearnBenchOptions& o) {
  CheckPeerAvailable();
  const char* coretype = std::getenv("OPENBLAS_CORETYPE");
  nlohmann::json r = {{"hidden_dim", o.hidden}, {"threads", o.threads}, {"action_dim", o.action_dim},
                      {"critic_layernorm", o.critic_layernorm}, {"rounds", o.peer_rounds}, {"seconds_per_round", o.peer_seconds},
                      {"peer_script", "methods/rl/bench/drqv2_peer.py"},
                      {"openblas_coretype", coretype ? coretype : "(unset)"}, {"gemm", rl::DrQV2::GemmBackend()},
                      {"peer", nlohmann::json::array()}};
  std::vector<rl::ObsSpec> specs;
  if (!o.skip_state) specs.push_back(rl::ObsSpec{o.state_dim, 0, 0, 0, 1});
  if (!o.skip_pixel) specs.push_back(rl::ObsSpec{0, o.image, o.image, 3, 3});
  for (const rl::ObsSpec& spec : specs)
    for (int batch : ParseBatches(o.batches)) r["peer"].push_back(PeerCompare(o, spec, batch));
  if (o.json) fmt::print("{}\n", r.dump(1));
  else PrintPeerText(r);
}

void PrintText(const nlohmann::json& r) {
  fmt::print("bench learn: DrQ-v2, hidden {}, {} thread(s), action dim {}, MLP GEMM {}\n", r["hidden_dim"].get<int>(),
             r["threads"].get<int>(), r["action_dim"].get<int>(), r["gemm"].get<std::string>());
  fmt::print("{:<28} {:>6} {:>10} {:>9} {:>10} {:>9} {:>9} {:>8} {:>10}\n", "variant", "batch", "updates/s", "ms/upd",
             "sample+aug", "prep", "network", "outside", "act/s");
  for (const auto& v : r["variants"])
    for (const auto& b : v["by_batch"])
      fmt::print("{:<28} {:>6} {:>10.2f} {:>9.1f} {:>10.1f} {:>9.1f} {:>9.1f} {:>7.1f}% {:>10.0f}\n",
                 v["obs"].get<std::string>(), b["batch"].get<int>(), b["updates_per_s"].get<double>(),
                 b["ms_per_update"].get<double>(), b["ms_sample_augment"].get<double>(),
                 b["ms_tensor_prep"].get<double>(), b["ms_network"].get<double>(),
                 100 * b["outside_network_share"].get<double>(), v["act_steps_per_s"].get<double>());
}

}  // namespace

void AddBenchLearnCommand(CLI::App& bench) {
  auto opt = std::make_shared<LearnBenchOptions>();
  CLI::App* cmd = bench.add_subcommand("learn", "DrQ-v2 updates/s (state, pixel), acting steps/s, update overhead");
  cmd->add_flag("--json", opt->json, "print one JSON object");
  cmd->add_option("--threads", opt->threads, "torch threads (workers use rl.threads, default 1)")->check(CLI::Range(1, 256));
  cmd->add_option("--hidden", opt->hidden, "actor/critic hidden units (paper 1024)")->check(CLI::Range(1, 8192));
  cmd->add_option("--state-dim", opt->state_dim, "state observation size")->check(CLI::Range(1, 100000));
  cmd->add_option("--image", opt->image, "pixel frame size (square)")->check(CLI::Range(16, 512));
  cmd->add_option("--state-updates", opt->state_updates, "timed updates per state batch size")->check(CLI::Range(1, 1000000));
  cmd->add_option("--pixel-updates", opt->pixel_updates, "timed updates per pixel batch size")->check(CLI::Range(1, 10000));
  cmd->add_option("--batches", opt->batches, "comma-separated batch sizes");
  cmd->add_flag("--no-pixel", opt->skip_pixel, "skip the pixel variant (about 10 s per batch size at 256)");
  cmd->add_flag("--no-state", opt->skip_state, "skip the state variant");
  cmd->add_option("--critic-layernorm", opt->critic_layernorm,
                  "true|false: LayerNorm after each hidden layer of the Q heads (rl.critic_layernorm, default as "
                  "the learner's; the PyTorch peer too)")
      ->capture_default_str();
  cmd->add_flag("--peer", opt->peer,
                "alternate rounds with the PyTorch update (methods/rl/bench/drqv2_peer.py, /usr/bin/python3 with "
                "python3-torch) and print both rates and their ratio");
  cmd->add_option("--peer-rounds", opt->peer_rounds, "--peer: rounds per side")->check(CLI::Range(1, 100));
  cmd->add_option("--peer-seconds", opt->peer_seconds, "--peer: timed seconds per round and side")
      ->check(CLI::Range(0.1, 3600.0));
  cmd->callback([opt] {
    if (opt->peer) return RunPeer(*opt);
    nlohmann::json r = {{"hidden_dim", opt->hidden}, {"threads", opt->threads}, {"action_dim", opt->action_dim},
                        {"gemm", rl::DrQV2::GemmBackend()}, {"variants", nlohmann::json::array()}};
    if (!opt->skip_state)
      r["variants"].push_back(BenchVariant(*opt, rl::ObsSpec{opt->state_dim, 0, 0, 0, 1}, opt->state_updates, 2000));
    if (!opt->skip_pixel)
      r["variants"].push_back(BenchVariant(*opt, rl::ObsSpec{0, opt->image, opt->image, 3, 3}, opt->pixel_updates, 50));
    if (opt->json) fmt::print("{}\n", r.dump(1));
    else PrintText(r);
  });
}

}  // namespace harness::cli
