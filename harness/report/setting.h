// What each method of a table ran with, read from its cells' recorded configs, and the paper's setting in the
// same terms: the setting lines of the legend of `psl-harness table` (harness/README.md, "The table legend").
// Pure: it reads nothing itself. Owner: results.
#pragma once

#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace harness {

// One method's setting, each field a short text ("—": the method has no such part). A field whose value
// differs between the method's cells lists each value once, in the cells' order, joined by " | ".
struct MethodSetting {
  std::string method;            // "psl"; for the paper, "paper (PSL)"
  bool in_paper = true;          // false: a row of ours the paper reports no numbers for (MarkPaperMethods)
  std::string observation;       // learner input: "state_local (state vector)", "wrist (84x84 pixels, 3 frames)"
  std::string poses;             // where stage targets come from: "oracle (sim state)", "vision (RGB-D + ...)"
  std::string motion_planning;   // "AIT* 1 s, collision pointcloud", "none (jumps to the IK goal)"
  std::string execution;         // how a path is followed: "teleport (joints set)", "track (joint controller)"
  std::string learner;           // "DrQ-v2: hidden 256, batch 256, ..."; "none (evaluates only)"
  std::string budget;            // "quick: 4000 training episodes, 10 evaluation episodes every 200"
  std::string exploration;       // "std linear(1.0,0.1,500000) over agent steps after 2000 uniform-random steps"
  std::string seeds;             // "3 (0, 1, 2)"
};

// One entry per method, in the order the methods first appear in `configs` (canonical cell configs: schema,
// method, task, seed, params, budget). Configs that are not objects with a method (a cell stored without
// one) are skipped.
std::vector<MethodSetting> DescribeSettings(const std::vector<nlohmann::json>& configs);

// Sets `in_paper` of each setting: whether its method is one of `paper_methods` (report/paper.h, PaperMethods:
// the methods results/paper/*.csv gives numbers for; scripted and random are not).
void MarkPaperMethods(const std::set<std::string>& paper_methods, std::vector<MethodSetting>* settings);

// The setting of the paper's PSL numbers (Sec. 4 and App. D of the paper, and the official code's defaults
// where the paper gives none; sources in harness/README.md, "The table legend").
const MethodSetting& PaperSetting();

// "observation X; poses X; motion planning X; execution X; learner X; budget X; exploration X; seeds X".
std::string SettingFields(const MethodSetting& setting);
// The legend line: "setting of psl: <fields>", or for a row the paper does not report
// "setting of scripted (not in the paper: a reference row of ours): <fields>"; the paper's own line is
// "setting of the paper (PSL): <fields>".
std::string SettingLine(const MethodSetting& setting);

}  // namespace harness
