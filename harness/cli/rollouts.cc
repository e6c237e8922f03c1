// `psl-harness rollouts GRID [--db DB] --out DIR [--episode K] [--camera C] [--width W --height H]
// [--strip-frames N] [--image png|jpg] [--mp4]`: first frames per method and task of a grid, as PNG strips and a Markdown page that
// embeds them (harness/report/rollouts.h).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <memory>
#include <optional>

#include "harness/cli/cli.h"
#include "harness/grid/grid.h"
#include "harness/report/paper.h"
#include "harness/report/rollouts.h"

namespace harness::cli {
namespace {

struct RolloutArgs {
  std::string grid;
  std::string db = "results/psl.db";
  std::optional<std::string> budget;
  RolloutOptions options;
};

void RunRollouts(RolloutArgs args) {
  const Grid grid = LoadGrid(args.grid, args.budget);
  const ResultTable table = TableFromStore(grid, args.db, {}, DefaultPaperDir());
  args.options.db_path = args.db;
  const std::vector<Rollout> rollouts = WriteRollouts(table, args.options);
  int failed = 0;
  for (const Rollout& r : rollouts) {
    if (r.error.empty()) {
      fmt::print("{} on {}: {}\n", r.row_label, r.column, r.summary);
    } else {
      ++failed;
      fmt::print(stderr, "{} on {} (cell {}): the replay failed: {}\n", r.row_label, r.column, r.cell_id.substr(0, 10),
                 r.error);
    }
  }
  fmt::print("rollouts: wrote {}/rollouts.md with {} strip(s) of {} finished (row, {}) entries\n",
             args.options.out_dir, rollouts.size() - failed, rollouts.size(), table.column_key);
  if (failed > 0) throw CommandExit{1};
}

}  // namespace

void AddRolloutsCommand(CLI::App& app) {
  auto args = std::make_shared<RolloutArgs>();
  CLI::App* cmd = app.add_subcommand(
      "rollouts", "first frames per method and task of GRID: one evaluation episode of the first finished seed of "
                  "each, replayed, as PNG strips and a Markdown page");
  cmd->add_option("grid", args->grid, "grid file, e.g. experiments/table1.yaml")->required();
  cmd->add_option("--db", args->db, "SQLite store")->capture_default_str();
  cmd->add_option("--budget", args->budget, "the budget the grid ran at (default: the grid's own)");
  cmd->add_option("--out", args->options.out_dir, "output folder (rollouts.md and the PNGs)")->required();
  cmd->add_option("--episode", args->options.episode, "evaluation episode index within the last evaluation point")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--camera", args->options.camera,
                  "camera to film (default: frontview, else agentview, else the task's first camera)");
  cmd->add_option("--width", args->options.width, "frame width, px")->check(CLI::Range(16, 2048))->capture_default_str();
  cmd->add_option("--height", args->options.height, "frame height, px")->check(CLI::Range(16, 2048))->capture_default_str();
  cmd->add_option("--strip-frames", args->options.strip_frames, "frames per strip, evenly spaced")
      ->check(CLI::Range(1, 32))
      ->capture_default_str();
  cmd->add_option("--image", args->options.image, "strip format: png | jpg (smaller, for committed pages)")
      ->check(CLI::IsMember({"png", "jpg"}))
      ->capture_default_str();
  cmd->add_flag("--mp4", args->options.mp4, "also write each episode as an MP4 beside its strip");
  cmd->callback([args] { RunRollouts(*args); });
}

}  // namespace harness::cli
