// The setting lines of the table legend (harness/report/setting.h): per method, from the cells' recorded
// configs, beside the paper's; rows the paper does not report are marked; Markdown, CSV and LaTeX carry them.
#include "harness/report/setting.h"

#include <gtest/gtest.h>

#include "harness/grid/grid.h"
#include "harness/report/format.h"
#include "harness/report/paper.h"
#include "harness/report/table.h"

namespace harness {
namespace {

constexpr char kBudgets[] =
    "quick:\n  doc: test\n  train_episodes: 4000\n  eval_every: 200\n  eval_episodes: 10\n  seeds: 3\n"
    "  cell_timeout_s: 0\n";
// The committed learner setting of the CPU runs (state observations, oracle poses, no motion planning,
// teleport), a short exploration schedule, and the scripted reference row.
constexpr char kGrid[] =
    "name: g\nbudget: quick\ngrid:\n  method: [psl, scripted]\n  task: [RS-Can]\n  seed: [0, 1, 2]\n"
    "exclude:\n  - {method: scripted, seed: [1, 2]}\n"
    "methods:\n  psl: {psl.obs: state_local, seq.pose: oracle, seq.exec: teleport, seq.motion_plan: false,\n"
    "        rl.stddev_schedule: \"linear(1.0,0.1,50000)\"}\n";

constexpr char kPslFields[] =
    "observation state_local (state vector); poses oracle (sim state); motion planning none (jumps to the IK goal); "
    "execution teleport (joints set); learner DrQ-v2: hidden 256, batch 256, lr 0.0001, 1 update per 2 agent steps, "
    "LayerNorm Q heads, action repeat 1, device auto; budget quick: 4000 training episodes, 10 evaluation episodes every 200; "
    "exploration std linear(1.0,0.1,50000) over agent steps, after 2000 uniform-random steps; seeds 3 (0, 1, 2)";
constexpr char kScriptedFields[] =
    "observation — (no learner); poses —; motion planning —; execution —; learner — (no learner); budget quick: 10 "
    "evaluation episodes, no training; exploration —; seeds 1 (0)";

Grid LoadTestGrid(const std::string& text) {
  return LoadGridText(text, "g.yaml", ParseBudgets(kBudgets, "budgets.yaml"), RegistrySchema());
}

std::vector<nlohmann::json> Configs(const Grid& grid) {
  std::vector<nlohmann::json> out;
  for (const Cell& c : grid.cells) out.push_back(c.config);
  return out;
}

TEST(Setting, EachMethodFromItsConfigsAndTheNonPaperRowMarked) {
  std::vector<MethodSetting> s = DescribeSettings(Configs(LoadTestGrid(kGrid)));
  ASSERT_EQ(s.size(), 2u);
  // The paper's methods are those its number files name: psl is one, scripted is not.
  const std::set<std::string> paper = PaperMethods(DefaultPaperDir());
  EXPECT_EQ(paper, (std::set<std::string>{"e2e", "psl", "raps", "saycan", "tamp"}));
  MarkPaperMethods(paper, &s);
  EXPECT_EQ(SettingLine(s[0]), std::string("setting of psl: ") + kPslFields);
  EXPECT_TRUE(s[0].in_paper);
  EXPECT_EQ(SettingLine(s[1]),
            std::string("setting of scripted (not in the paper: a reference row of ours): ") + kScriptedFields);
  EXPECT_FALSE(s[1].in_paper);
}

TEST(Setting, TheBudgetSaysWhenEpisodesAreNotPslsHorizon) {
  const std::vector<MethodSetting> s = DescribeSettings(Configs(LoadTestGrid(
      "name: g\nbudget: quick\ngrid:\n  method: [e2e, scripted, psl]\n  task: [RS-Can]\n  seed: [0]\n"
      "methods:\n  scripted: {scripted.horizon_scale: 4}\n")));
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].budget, "quick: 4000 training episodes, 10 evaluation episodes every 200, episodes of 500 env steps");
  EXPECT_EQ(s[1].budget, "quick: 10 evaluation episodes, no training, episodes of 4x PSL's horizon");
  EXPECT_EQ(s[2].budget, "quick: 4000 training episodes, 10 evaluation episodes every 200");  // PSL's own horizon
}

TEST(Setting, TheFullSequencingModuleAndASweptValueListEachValueOnce) {
  const Grid grid = LoadTestGrid(
      "name: g\nbudget: quick\ngrid:\n  method: [psl]\n  task: [RS-Can]\n  seed: [0]\n"
      "  seq.pose_noise_sigma: [0, 0.1]\n"
      "fixed: {psl.obs: wrist, seq.pose: vision, seq.motion_plan: true, seq.exec: track, seq.collision: pointcloud}\n");
  const std::vector<MethodSetting> s = DescribeSettings(Configs(grid));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].observation, "wrist (84x84 pixels, 3 frames)");
  EXPECT_EQ(s[0].poses, "vision (RGB-D + segmentation) | vision (RGB-D + segmentation), noise sigma 0.1 m");
  EXPECT_EQ(s[0].motion_planning, "AIT* 1 s, collision pointcloud");
  EXPECT_EQ(s[0].execution, "track (joint controller)");
  EXPECT_EQ(s[0].seeds, "1 (0)");
}

// A place rule other than the official one is named with the execution (MW-Assembly's lowered held arm).
TEST(Setting, APlaceRuleOtherThanTheOfficialOneIsNamed) {
  const Grid grid = LoadTestGrid(
      "name: g\nbudget: quick\ngrid:\n  method: [psl]\n  task: [MW-Assembly]\n  seed: [0]\n"
      "zip:\n  seq.place: [fixed, held]\n  seq.place_dz: [0.0, -0.02]\n");
  const std::vector<MethodSetting> s = DescribeSettings(Configs(grid));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].execution,
            "teleport (joints set) | teleport (joints set), place pre-pose from the held object, place pre-pose "
            "height -0.02 m");
}

// raps's legend says its learner is DrQ-v2 over the flat primitive action, not the paper's DreamerV2, and adds RAPS's
// exploration.
TEST(Setting, RapsSaysItsLearnerIsNotThePapers) {
  const std::vector<MethodSetting> s =
      DescribeSettings(Configs(LoadTestGrid("name: g\nbudget: quick\nfixed: {method: raps, task: RS-Lift, seed: 0}\n")));
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].observation, "state_global (state vector)");
  EXPECT_EQ(s[0].learner.rfind("DrQ-v2 over the flat RAPS action (raps.learner drqv2; the paper's RAPS learner is "
                               "DreamerV2, not this): hidden 256,", 0),
            0u)
      << s[0].learner;
  EXPECT_NE(s[0].exploration.find("; RAPS: a uniformly random primitive with probability 0.3, args noise std 0.3"),
            std::string::npos)
      << s[0].exploration;
}

TEST(Setting, ThePapersSetting) {
  EXPECT_EQ(SettingLine(PaperSetting()),
            "setting of the paper (PSL): observation wrist (84x84 pixels, 3 frames); poses vision (SAM segmentation + "
            "depth); motion planning AIT*; execution the planned path (the official code teleports while training); "
            "learner DrQ-v2: hidden 1024, batch 256, lr 0.0001, 1 update per 2 agent steps, action repeat 1; budget "
            "10K training episodes, 10 evaluation episodes per point; exploration std linear(1.0,0.1,500000) over "
            "agent steps, after 2000 uniform-random steps; seeds 7");
}

// The legend reads the stored config, not the grid's: a cell stored with another config than the grid
// expands to (here an edited observation) shows what it ran with.
TEST(Setting, TheTableLegendReadsTheStoredConfigs) {
  const Grid grid = LoadTestGrid(kGrid);
  std::vector<StoredCell> stored;
  for (const Cell& c : grid.cells) {
    StoredCell s;
    s.id = c.id;
    s.method = c.method;
    s.task = c.task;
    s.seed = c.seed;
    s.status = "done";
    s.budget = "quick";
    s.config = c.config;
    s.curve = {{4000, 0.5}};
    stored.push_back(s);
  }
  stored[0].config["params"]["psl.obs"] = "state_global";
  ResultTable t = BuildTable(grid, stored, {});
  MarkPaperMethods({"psl"}, &t.settings);
  ASSERT_EQ(t.settings.size(), 2u);
  EXPECT_EQ(t.settings[0].observation, "state_global (state vector) | state_local (state vector)");

  const std::string md = RenderTable(t, TableFormat::kMarkdown, {});
  EXPECT_NE(md.find("\n### Setting\n\n| method | observation | poses | motion planning | execution | learner | "
                    "budget | exploration | seeds |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| the paper (PSL) | wrist (84x84 pixels, 3 frames) | vision (SAM segmentation + depth) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| psl | state_global (state vector) \\| state_local (state vector) | oracle (sim state) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| scripted (not in the paper: a reference row of ours) | — (no learner) |"), std::string::npos)
      << md;

  const std::string csv = RenderTable(t, TableFormat::kCsv, {});
  EXPECT_NE(csv.find("\n# setting of the paper (PSL): observation wrist"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n# setting of scripted (not in the paper: a reference row of ours): " +
                     std::string(kScriptedFields) + "\n"),
            std::string::npos)
      << csv;

  const std::string tex = RenderTable(t, TableFormat::kLatex, {});
  EXPECT_NE(tex.find("\\caption{g: ours: final success rate"), std::string::npos) << tex;
  EXPECT_NE(tex.find("setting of psl: observation state\\_global (state vector) \\textbar{} state\\_local"),
            std::string::npos)
      << tex;
  EXPECT_NE(tex.find("setting of scripted (not in the paper: a reference row of ours): observation --- (no "
                     "learner)"),
            std::string::npos)
      << tex;
  EXPECT_NE(tex.find("\\end{table}\n"), std::string::npos) << tex;
}

}  // namespace
}  // namespace harness
