// `psl-harness bench all --quick --no-peer --json` runs every bench subcommand (env, learn, plan, pose, seq) as a child
// process and collects their JSON: each must exit 0 and report the figures `bench all` summarises. No timing is
// asserted (speed depends on the machine); this checks that every bench runs and says what it measured.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace {

TEST(BenchAll, EveryBenchRunsAndReportsItsFigures) {
  const std::string command = std::string(PSL_HARNESS_BIN) + " bench all --quick --no-peer --json 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr) << command;
  std::string out;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  ASSERT_EQ(pclose(pipe), 0) << command << "\n" << out;
  const nlohmann::json j = nlohmann::json::parse(out);
  const nlohmann::json& runs = j.at("runs");
  for (const char* name : {"learn_state", "learn_pixel", "env_RS-Lift", "env_RS-Can", "env_RS-NutAssembly", "plan_RS-Can",
                           "pose_RS-Can", "seq"}) {
    ASSERT_TRUE(runs.contains(name)) << name;
    EXPECT_EQ(runs[name]["exit_code"], 0) << name << ": " << runs[name]["error"];
    EXPECT_TRUE(runs[name]["result"].is_object()) << name;
  }
  EXPECT_GT(runs["learn_state"]["result"]["variants"][0]["by_batch"][0]["updates_per_s"].get<double>(), 0);
  EXPECT_GT(runs["learn_pixel"]["result"]["variants"][0]["by_batch"][0]["updates_per_s"].get<double>(), 0);
  for (const char* env : {"env_RS-Lift", "env_RS-Can", "env_RS-NutAssembly"}) {
    EXPECT_GT(runs[env]["result"]["raw_mj_steps_per_s"].get<double>(), 0) << env;
    EXPECT_GT(runs[env]["result"]["env_steps_per_s"].get<double>(), 0) << env;
  }
  const double solved = runs["plan_RS-Can"]["result"]["solved_fraction"].get<double>();
  EXPECT_GE(solved, 0);
  EXPECT_LE(solved, 1);
  EXPECT_EQ(runs["pose_RS-Can"]["result"]["objects"].size(), 5u);  // the can and the bin's four compartments
  // bench seq: the 4-stage task's parts, and its stage moves reached their targets (not all asserted: timing).
  const nlohmann::json& canbread = runs["seq"]["result"]["tasks"]["RS-CanBread"];
  EXPECT_EQ(canbread["full"]["stages"], 4);
  for (const char* part : {"render", "estimate", "checker", "plan", "exec", "condition", "total"})
    EXPECT_GE(canbread["full"]["parts"][part]["mean_s"].get<double>(), 0) << part;
  EXPECT_GT(canbread["full"]["parts"]["plan"]["mean_s"].get<double>(), 0);
  EXPECT_GT(canbread["full"]["reached_fraction"].get<double>(), 0.0);
  EXPECT_EQ(j["quick"], true);
}

}  // namespace
